# fig7_1.yaml with a 180 degree fiducial view (Zhang 2012, 7.1: "180-degree FOV, 4 m"): every
# robot carries a rig of three 60 degree 320x240 cameras at yaw -60, 0 and +60 degrees (world
# config/worlds/navigation_clusters_rig180.yaml, robot configs *_rig180.yaml), 27 cameras in all
# instead of 9. Three followers without localisation (r1, r2, r3), six GPS leaders (r4..r9) in
# three clusters; each follower is assigned goto-global to a goal given a priori (F_G(goal)) and
# must form a coalition with a leader it sees. As in fig7_1.yaml the goals are 2.5-4 m ahead of
# each cluster (not across the arena). Results: docs/results/execution/fiducial_rig180.md.
name: fig7_1_rig180
world: ../worlds/navigation_clusters_rig180.yaml
lcm_port: 7775
timeout_s: 90
robots:
  - id: r1
    config: ../robots/follower_rig180.yaml
    task: {id: t_r1, ms_class: goto-global, goal: [-2.0, -3.0]}
  - id: r2
    config: ../robots/follower_rig180.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [0.5, 0.0]}
  - id: r3
    config: ../robots/follower_rig180.yaml
    task: {id: t_r3, ms_class: goto-global, goal: [3.5, -3.0]}
  - {id: r4, config: ../robots/leader_rig180.yaml, start_yaw_deg: 0}
  - {id: r5, config: ../robots/leader_rig180.yaml, start_yaw_deg: 0}
  - {id: r6, config: ../robots/leader_rig180.yaml, start_yaw_deg: -90}
  - {id: r7, config: ../robots/leader_rig180.yaml, start_yaw_deg: -90}
  - {id: r8, config: ../robots/leader_rig180.yaml, start_yaw_deg: 180}
  - {id: r9, config: ../robots/leader_rig180.yaml, start_yaw_deg: 180}

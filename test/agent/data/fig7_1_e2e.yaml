# End-to-end test copy of config/scenarios/fig7_1.yaml on its own LCM port.
# Like Fig. 7.1 / Table 7.4 of Zhang 2012: three followers without localisation (r1, r2, r3) and
# six GPS leaders (r4..r9) in three clusters (world config/worlds/navigation_clusters.yaml). Each
# follower is assigned goto-global to a goal given a priori (F_G(goal)); it must form a coalition
# with a leader it sees. Differences from the dissertation: the fiducial camera covers 60 degrees
# (not 180), and the goals are 2.5-4 m ahead of each cluster (not across the arena), so that the
# run takes well under two minutes on 2 cores and the helpers, held ahead by MS-delta, stay clear
# of the walls and of the other clusters.
name: fig7_1_e2e
world: ../../../config/worlds/navigation_clusters.yaml
lcm_port: 7747
timeout_s: 90
robots:
  - id: r1
    config: ../../../config/robots/follower.yaml
    task: {id: t_r1, ms_class: goto-global, goal: [-2.0, -3.0]}
  - id: r2
    config: ../../../config/robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [0.5, 0.0]}
  - id: r3
    config: ../../../config/robots/follower.yaml
    task: {id: t_r3, ms_class: goto-global, goal: [3.5, -3.0]}
  - {id: r4, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - {id: r5, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - {id: r6, config: ../../../config/robots/leader.yaml, start_yaw_deg: -90}
  - {id: r7, config: ../../../config/robots/leader.yaml, start_yaw_deg: -90}
  - {id: r8, config: ../../../config/robots/leader.yaml, start_yaw_deg: 180}
  - {id: r9, config: ../../../config/robots/leader.yaml, start_yaw_deg: 180}

# Table 7.4 / Fig. 7.1 of Zhang 2012 (Sec. 7.1.1): "The FOVs of the fiducial sensors are restricted
# to be 180-degree facing forward with a maximum range of 4 meters". Three followers without
# localisation (r1 'R', r2 'G', r3 'Y') and six GPS leaders (r4..r9, robots 1..6) in three
# clusters laid out as Fig. 7.1(a) (world config/worlds/table7_4.yaml: who sees whom is described
# there). Each follower is assigned goto-global to a goal given a priori and must form a coalition
# with a leader it can use. `iq_table7_4 config/scenarios/table7_4.yaml` counts the possible and
# executable two-robot coalitions and their costs from this geometry (the test
# agent_core.iq_table7_4_counts pins them); `iq_run` runs it with real processes
# (docs/results/execution/table7_4.md).
name: table7_4
world: ../worlds/table7_4.yaml
lcm_port: 7860
timeout_s: 90
robots:
  - id: r1
    config: ../robots/follower_rig180.yaml
    task: {id: t_r1, ms_class: goto-global, goal: [-3.0, -3.0]}
  - id: r2
    config: ../robots/follower_rig180.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [0.0, 0.8]}
  - id: r3
    config: ../robots/follower_rig180.yaml
    task: {id: t_r3, ms_class: goto-global, goal: [3.0, -3.0]}
  - {id: r4, config: ../robots/leader_rig180.yaml, start_yaw_deg: 0}
  - {id: r5, config: ../robots/leader_rig180.yaml, start_yaw_deg: 0}
  - {id: r6, config: ../robots/leader_rig180.yaml, start_yaw_deg: -90}
  - {id: r7, config: ../robots/leader_rig180.yaml, start_yaw_deg: -90}
  - {id: r8, config: ../robots/leader_rig180.yaml, start_yaw_deg: 180}
  - {id: r9, config: ../robots/leader_rig180.yaml, start_yaw_deg: 180}

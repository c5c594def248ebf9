# Fig. 7.13 of Zhang 2012 (world config/worlds/fig7_13_corridor.yaml): all three robots are
# assigned goto-global to the same goal (5.0, 0.0) beyond a narrowing of the corridor. r1
# localises with GPS; r2 and r3 must form coalitions. What is measured: the coalitions each
# follower sets up and when (report.json), relaxations, where the robots stop.
name: fig7_13_corridor
world: ../worlds/fig7_13_corridor.yaml
lcm_port: 7819
timeout_s: 60
robots:
  - id: r1
    config: ../robots/leader.yaml
    start_yaw_deg: 0
    task: {id: t_r1, ms_class: goto-global, goal: [5.0, 0.0]}
  - id: r2
    config: ../robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [5.0, 0.0]}
  - id: r3
    config: ../robots/follower.yaml
    task: {id: t_r3, ms_class: goto-global, goal: [5.0, 0.0]}

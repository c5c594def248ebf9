# Fig. 7.13 of Zhang 2012 (world config/worlds/fig7_13_corridor.yaml): all three robots are
# assigned goto-global to the same goal (5.0, 0.0) beyond a narrowing of the corridor. r1
# localises with GPS; r2 and r3 must form coalitions. The team's common goal F_G(goal) is (5, 0);
# each follower's destination is its place in the line there (goal_offset, map axes): r2 1.2 m
# and r3 2.4 m behind the goal. What is measured: the coalitions each follower sets up and when
# (report.json), relaxations, where the robots stop.
name: fig7_13_corridor
world: ../worlds/fig7_13_corridor.yaml
lcm_port: 7819
timeout_s: 70
robots:
  - id: r1
    config: ../robots/leader.yaml
    start_yaw_deg: 0
    task: {id: t_r1, ms_class: goto-global, goal: [5.0, 0.0]}
  - id: r2
    config: ../robots/follower_wide_713.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [5.0, 0.0], goal_offset: [-1.2, 0.0]}
  - id: r3
    config: ../robots/follower_wide_713.yaml
    task: {id: t_r3, ms_class: goto-global, goal: [5.0, 0.0], goal_offset: [-2.4, 0.0]}

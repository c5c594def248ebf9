# Fig. 7.7 of Zhang 2012: the robot that localises (r1, GPS) stands in front of the one that cannot
# (r2) and r2 sees r1's back. Both are assigned goto-global to the same goal (Sec. 7.1.3); r1 is
# self-sufficient and starts at once, r2 forms {r2, r1}: F_G(r1) + r2's sighting F_R(r1, local).
# r1's place at the goal is 1.5 m beyond it, so that r2 can reach the goal point behind it.
name: fig7_7_front
world: worlds/localiser_front.yaml
lcm_port: 7850
timeout_s: 90
robots:
  - id: r1
    config: ../robots/leader.yaml
    start_yaw_deg: 0
    task: {id: t_r1, ms_class: goto-global, goal: [2.0, 0.0], goal_offset: [1.5, 0.0]}
  - id: r2
    config: ../robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [2.0, 0.0]}

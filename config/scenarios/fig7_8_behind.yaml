# Fig. 7.8 of Zhang 2012: the robot that localises (r1, GPS) stands behind the one that cannot (r2)
# and sees r2's back; r2 sees nobody. Both are assigned goto-global to the same goal (Sec. 7.1.3).
# r2 forms {r2, r1} with the leaves F_G(r1) and F_R(r2, r1) (what r1 sees of r2): F_G(r2) by
# RPS 1 of Table 3.1 (Fig. 7.6). r1 keeps r2 in view on its way (KeepProvidedViews); its place at
# the goal is 1.5 m short of it.
name: fig7_8_behind
world: worlds/localiser_behind.yaml
lcm_port: 7851
timeout_s: 90
robots:
  - id: r1
    config: ../robots/leader.yaml
    start_yaw_deg: 0
    task: {id: t_r1, ms_class: goto-global, goal: [2.0, 0.0], goal_offset: [-1.5, 0.0]}
  - id: r2
    config: ../robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [2.0, 0.0]}

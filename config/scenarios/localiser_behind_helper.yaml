# The configuration of Fig. 7.8 with a localiser that has no task of its own: r1 (GPS) behind r2
# sees r2's back and only helps. r2 forms {r2, r1} (F_G(r1) + F_R(r2, r1) => F_G(r2)); r1 runs
# MS^Delta (Alg. 3), holding its place in r2's frame and keeping r2 in view.
name: localiser_behind_helper
world: worlds/localiser_behind.yaml
lcm_port: 7852
timeout_s: 90
robots:
  - {id: r1, config: ../robots/leader.yaml, start_yaw_deg: 0}
  - id: r2
    config: ../robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [1.0, 0.0]}

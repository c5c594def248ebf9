# Smallest coalition (end-to-end test): r2 cannot localise, sees r1 (GPS) ahead and goes to a goal.
name: pair
world: worlds/pair.yaml
lcm_port: 7761
timeout_s: 90
robots:
  - {id: r1, config: ../robots/leader.yaml, start_yaw_deg: 0}
  - id: r2
    config: ../robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [2.5, 1.0]}

# End-to-end test scenario (own LCM port): r2 without localisation must form {r1, r2} and reach its goal.
name: pair_e2e
world: ../../../config/scenarios/worlds/pair.yaml
lcm_port: 7741
timeout_s: 50
robots:
  - {id: r1, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - id: r2
    config: ../../../config/robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [2.5, 1.0]}

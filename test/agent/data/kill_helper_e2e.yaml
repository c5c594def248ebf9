# End-to-end test scenario (own LCM port): r2 forms a coalition with one of the two leaders it
# sees; that helper's agent is killed at t = 8 s (SIGKILL; its body stops). r2 must notice
# (heartbeats, stale information), relax, form a coalition with the other leader and reach its goal.
name: kill_helper_e2e
world: ../../../config/worlds/pair_spare.yaml
lcm_port: 7743
timeout_s: 55
robots:
  - {id: r1, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - {id: r3, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - id: r2
    config: ../../../config/robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [1.0, 0.6]}
events:
  - {at_s: 8, action: kill, helper_of: t_r2}

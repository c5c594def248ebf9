# End-to-end test scenario (own LCM port): r2's camera stops at t = 8 s (sim_ode fault). r2 then
# has no F_R(helper, local) and no other way to its goal: Alg. 7 must relax, and r2 must stop
# rather than drive on without the information, and must not report the task done.
name: camera_fault_e2e
world: ../../../config/worlds/pair_spare.yaml
lcm_port: 7745
timeout_s: 25
robots:
  - {id: r1, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - {id: r3, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - id: r2
    config: ../../../config/robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [1.0, 0.6]}
events:
  - {at_s: 8, action: fault, robot: r2, sensor: camera, mode: stop}

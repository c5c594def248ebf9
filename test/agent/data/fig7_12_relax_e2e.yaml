# End-to-end test scenario (own LCM port): the diamond of Fig. 7.12 with the 190 degree fiducial rig
# (config/worlds/fig7_12_diamond_rig.yaml, config/robots/follower_rig190.yaml), shortened: r2's
# camera rig stops at t = 9 s. r2's coalition was {r2} (its own sighting of r1); it must relax to
# {r2, r4}, r4 sending F_R(r1, r4) and F_R(r2, r4), and keep its place.
# r1's goal is not reached in the 24 s, so the run ends at the timeout.
name: fig7_12_relax_e2e
world: ../../../config/worlds/fig7_12_diamond_rig.yaml
lcm_port: 7844
timeout_s: 24
robots:
  - id: r1
    config: ../../../config/robots/leader.yaml
    start_yaw_deg: 0
    v_max: 0.15
    task: {id: t_r1, ms_class: goto-global, goal: [0.0, 0.0]}
  - id: r2
    config: ../../../config/robots/follower_rig190.yaml
    task: {id: t_r2, ms_class: maintain-formation, reference: r1, offset: [-1.1, 0.65]}
  - id: r3
    config: ../../../config/robots/follower_rig190.yaml
    task: {id: t_r3, ms_class: maintain-formation, reference: r1, offset: [-1.1, -0.65]}
  - id: r4
    config: ../../../config/robots/follower_rig190.yaml
    task: {id: t_r4, ms_class: maintain-formation, reference: r1, offset: [-1.9, 0.0]}
events:
  - {at_s: 9, action: fault, robot: r2, sensor: camera, mode: stop}

# End-to-end test scenario (own LCM port): the follower r2 cannot localise and sees nobody; the
# only localiser, r1, stands 1.5 m to its left facing it. r2 must form {r1, r2} on r1's sighting
# of it (F_G(r1) + F_R(r2, r1) => F_G(r2)), r1 must follow with MS^Delta keeping r2 in view, and
# r2 must reach its goal 3 m ahead.
name: localiser_left_e2e
world: localiser_left_e2e_world.yaml
lcm_port: 7742
timeout_s: 60
robots:
  - {id: r1, config: ../../../config/robots/leader.yaml, start_yaw_deg: -90}
  - id: r2
    config: ../../../config/robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [0.0, 0.0]}

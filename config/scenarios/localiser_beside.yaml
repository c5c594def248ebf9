# A localiser beside the follower at 90 degrees: r1 (GPS) stands 1.5 m to the right of r2 and faces
# it, so it sees r2's right side; r2 sees nobody. r2 goes 3.5 m ahead. r2 forms {r2, r1}
# (F_G(r1) + F_R(r2, r1) => F_G(r2)); r1, with no task of its own, runs MS^Delta (Alg. 3): it holds
# its place in r2's frame while keeping r2 in its view.
name: localiser_beside
world: worlds/localiser_beside.yaml
lcm_port: 7853
timeout_s: 90
robots:
  - {id: r1, config: ../robots/leader.yaml, start_yaw_deg: 90}
  - id: r2
    config: ../robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [0.5, 0.0]}

# Variant of the any-solution scenarios, written after the shipped ones were tuned: The localiser r1 2.2 m ahead of r2 and a little to the side, r2 turned 10 degrees towards it.
name: front_far
world: worlds/front_far.yaml
lcm_port: 7905
timeout_s: 90
robots:
  - id: r1
    config: ../../robots/leader.yaml
    start_yaw_deg: 0
    task: {id: t_r1, ms_class: goto-global, goal: [2.5, 0.5], goal_offset: [1.5, 0.0]}
  - id: r2
    config: ../../robots/follower.yaml
    start_yaw_deg: 10
    task: {id: t_r2, ms_class: goto-global, goal: [2.5, 0.5]}

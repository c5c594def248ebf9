# Variant of the any-solution scenarios, written after the shipped ones were tuned: The localiser r1 1.5 m to the left of r2 (north of it) facing it: r1 sees r2's left side; goal south-east. r1 has no task.
name: beside_left
world: worlds/beside_left.yaml
lcm_port: 7904
timeout_s: 90
robots:
  - id: r1
    config: ../../robots/leader.yaml
    start_yaw_deg: -90
  - id: r2
    config: ../../robots/follower.yaml
    start_yaw_deg: 0
    task: {id: t_r2, ms_class: goto-global, goal: [1.0, -1.0]}

# Variant of the any-solution scenarios, written after the shipped ones were tuned: Fig. 7.8 turned by 90 degrees: the localiser r1 1.5 m behind r2, both heading north; r1 sees r2's back.
name: behind_north
world: worlds/behind_north.yaml
lcm_port: 7901
timeout_s: 90
robots:
  - id: r1
    config: ../../robots/leader.yaml
    start_yaw_deg: 90
    task: {id: t_r1, ms_class: goto-global, goal: [0.0, 2.0], goal_offset: [0.0, -1.5]}
  - id: r2
    config: ../../robots/follower.yaml
    start_yaw_deg: 90
    task: {id: t_r2, ms_class: goto-global, goal: [0.0, 2.0]}

# Variant of the any-solution scenarios, written after the shipped ones were tuned: Fig. 7.8 with the roles swapped: r2 localises and stands 1.5 m behind r1, which cannot; off the centre line.
name: behind_swapped
world: worlds/behind_swapped.yaml
lcm_port: 7902
timeout_s: 90
robots:
  - id: r1
    config: ../../robots/follower.yaml
    start_yaw_deg: 0
    task: {id: t_r1, ms_class: goto-global, goal: [2.5, 1.0]}
  - id: r2
    config: ../../robots/leader.yaml
    start_yaw_deg: 0
    task: {id: t_r2, ms_class: goto-global, goal: [2.5, 1.0], goal_offset: [-1.5, 0.0]}

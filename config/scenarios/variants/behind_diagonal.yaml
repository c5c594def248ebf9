# Variant of the any-solution scenarios, written after the shipped ones were tuned: Fig. 7.8 at 30 degrees: the localiser r1 1.5 m behind r2 along a 30 degree heading, goal ahead of them.
name: behind_diagonal
world: worlds/behind_diagonal.yaml
lcm_port: 7903
timeout_s: 90
robots:
  - id: r1
    config: ../../robots/leader.yaml
    start_yaw_deg: 30
    task: {id: t_r1, ms_class: goto-global, goal: [1.26, 0.75], goal_offset: [-1.3, -0.75]}
  - id: r2
    config: ../../robots/follower.yaml
    start_yaw_deg: 30
    task: {id: t_r2, ms_class: goto-global, goal: [1.26, 0.75]}

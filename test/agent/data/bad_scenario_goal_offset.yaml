# A goto task whose goal_offset is not [x, y]: iq_run --check must name this file and the line.
name: bad_goal_offset
world: ../../../config/worlds/pair_spare.yaml
lcm_port: 7858
robots:
  - id: r1
    config: ../../../config/robots/leader.yaml
    task: {id: t_r1, ms_class: goto-global, goal: [3.0, 0.0],
           goal_offset: [-1.2]}

# push-box-to-goal to a goal marker the world does not contain: iq_run --check names the line.
name: bad_goal_missing
world: bad_box_world.yaml
lcm_port: 7943
robots:
  - id: r1
    config: ../../../config/robots/pusher.yaml
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-1.6, 0.0],
           goal_entity: goal_far}

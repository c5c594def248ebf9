# push-box-to-goal of a box that carries no AprilTag: iq_run --check names the task's line.
name: bad_box_no_tag
world: bad_box_world.yaml
lcm_port: 7942
robots:
  - id: r1
    config: ../../../config/robots/pusher.yaml
    task: {id: t_push, ms_class: push-box-to-goal, box: box2, goal: [-1.6, 0.0]}

# End-to-end test scenario (own LCM port): config/scenarios/fig7_9_a.yaml. The pusher r1 must push
# box1 from (0, 0) to 0.6 m short of the goal marker at (-1.6, 0), i.e. to (-1.0, 0), on its own
# sensors: the camera (the goal marker over the box, the box's tags), the box EPS (laser scan
# matching) and the bumper.
name: fig7_9_a_e2e
world: ../../../config/scenarios/worlds/fig7_9_a.yaml
lcm_port: 7744  # the test runs it on its own port (--lcm-port)
timeout_s: 60
robots:
  - id: r1
    config: ../../../config/robots/pusher.yaml
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-1.6, 0.0], goal_clearance: 0.6}

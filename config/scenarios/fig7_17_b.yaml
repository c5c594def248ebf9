# Fig. 7.17 (b) of Zhang 2012: the goal's global position is not known and must be observed, and
# the pusher cannot localise. The world of Fig. 7.9 (a) (the goal marker in view). r1
# (pusher_global_first: camera, laser, bumper; no GPS, no F_G(goal) a priori; the global
# implementation first). Select-one requires F_G(local), F_G(box1) and F_G(goal): no robot can
# provide F_G(local), so its search finds no solution. The MinIIS requires F_R(goal, local),
# which the camera gives. The box is to stop 0.6 m short of the marker: at (-1.0, 0).
name: fig7_17_b
world: worlds/fig7_9_a.yaml
lcm_port: 8024
ros_port: 12024
timeout_s: 90
robots:
  - id: r1
    config: ../robots/pusher_global_first.yaml
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-1.6, 0.0], goal_clearance: 0.6}

# Fig. 7.9 (a) of Zhang 2012, box pushing with the goal marker visible: r1 is assigned
# push-box-to-goal for box1. Its implementation {F_R(box, local), F_R(goal, local), F_B(box,
# local)} is satisfied by its own sensors: the camera sees the goal marker (and first the box's
# tags), the box EPS keeps F_R(box1, local) by laser scan matching once the box is too close for
# the camera, the bumper gives F_B(box1, local). The box is to stop 0.6 m short of the marker
# (the marker is a body), on the line from the box: at (-1.0, 0).
name: fig7_9_a
world: worlds/fig7_9_a.yaml
lcm_port: 7940
ros_port: 11440
timeout_s: 90
robots:
  - id: r1
    config: ../robots/pusher.yaml
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-1.6, 0.0], goal_clearance: 0.6}

# Fig. 7.9 (a) of Zhang 2012 with both pushers: R (r1) and L (r2), each assigned push-box-to-goal
# for box3 on its own sensors (camera: the box and the goal marker; the box EPS; the bumper), each
# at its own place on the box's face (push_offset, metres left of the line of pushing through the
# box's centre: the line runs along -x, so left is -y). The box is to stop 0.6 m short of the
# marker at (-2.2, 0), at (-1.6, 0).
name: fig7_9_a_pair
world: worlds/fig7_9_a_pair.yaml
lcm_port: 8046
ros_port: 12046
timeout_s: 90
robots:
  - id: r1
    config: ../robots/pusher.yaml
    task: {id: t_push_r, ms_class: push-box-to-goal, box: box3, goal: [-2.2, 0.0], goal_clearance: 0.6,
           push_offset: -0.35}
  - id: r2
    config: ../robots/pusher.yaml
    task: {id: t_push_l, ms_class: push-box-to-goal, box: box3, goal: [-2.2, 0.0], goal_clearance: 0.6,
           push_offset: 0.35}

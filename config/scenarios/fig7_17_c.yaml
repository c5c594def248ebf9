# Fig. 7.17 (c) of Zhang 2012: the view of the goal from the pusher is blocked; an intermediate
# robot (Int., r3) sees the goal and cannot localise, nor can the pusher r1 (pusher_global_first:
# no GPS, the goal not known a priori, the global implementation first). Select-one requires
# F_G(local), F_G(box1), F_G(goal): nobody can provide F_G of anything, its search finds no
# solution. The MinIIS requires F_R(goal, local): the 3rd RPS of Table 3.1 from F_R(goal, Int.)
# and F_R(local, Int.) (Fig. 7.18 c). The box is to stop 3.0 m short of the marker: at (-1.0, 0).
name: fig7_17_c
world: worlds/fig7_17_c.yaml
lcm_port: 8025
ros_port: 12025
timeout_s: 90
robots:
  - id: r1
    config: ../robots/pusher_global_first.yaml
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-4.0, 0.0], goal_entity: goal_r,
           goal_clearance: 3.0}
  - {id: r3, config: ../robots/box_helper.yaml}

# Fig. 7.17 (a) of Zhang 2012: the global position of the goal is known and the robots localise.
# r1 (pusher_gps_goal_known: GPS, camera, laser, bumper; F_G(goal) a priori) cannot see the goal
# marker (a view blocker); r2 (GPS, no task) sees the box from the side. Select-one (iq_run
# --strategy select-one) requires {F_G(local), F_G(box1), F_G(goal), ...}: GPS, F_G(r2) +
# F_R(box1, r2) (the solution space binds the variable of F_G(Q) + F_R(box1, Q) to teammates
# only: a lone pusher has no F_G(box1)), a priori. The MinIIS (the default) requires F_R(goal,
# local): from F_G(local) and F_G(goal) by the 4th RPS of Table 3.1. Both are to succeed. The
# box is to stop 3.0 m short of the marker: at (-1.0, 0).
# GPS robots: start_yaw_deg is their heading prior (robot_agent --start-yaw-deg), refined
# from the GPS track; a robot that stands still keeps it.
name: fig7_17_a
world: worlds/fig7_17_a.yaml
lcm_port: 8023
ros_port: 12023
timeout_s: 90
robots:
  - id: r1
    config: ../robots/pusher_gps_goal_known.yaml
    start_yaw_deg: 180
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-4.0, 0.0], goal_entity: goal_r,
           goal_clearance: 3.0}
  - {id: r2, config: ../robots/box_helper_gps.yaml, start_yaw_deg: -90}

# Fig. 7.9 (c) of Zhang 2012, one pusher: the pusher R (r1) and robot L (r2) are both blocked from
# the goal marker; the intermediate robot I (r3, GPS) sees it. The goal is not known a priori (the
# dissertation's physical runs): R's F_R(goal, local) comes through I (Fig. 7.10 c: I provides
# the goal). L has no task (the dissertation's L pushes too). The box is to stop at (-1.0, 0).
# GPS robots: start_yaw_deg is their heading prior (robot_agent --start-yaw-deg), refined
# from the GPS track; a robot that stands still keeps it.
name: fig7_9_c
world: worlds/fig7_9_c.yaml
lcm_port: 8021
ros_port: 12021
timeout_s: 90
robots:
  - id: r1
    config: ../robots/pusher_gps.yaml
    start_yaw_deg: 180
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-4.0, 0.0], goal_entity: goal_r,
           goal_clearance: 3.0}
  - {id: r2, config: ../robots/box_helper_gps.yaml, start_yaw_deg: 180}
  - {id: r3, config: ../robots/box_helper_gps.yaml, start_yaw_deg: -139}

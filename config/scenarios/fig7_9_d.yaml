# Fig. 7.9 (d) of Zhang 2012, one pusher: as (c), but the intermediate robot I (r3) cannot
# localise: it sees the goal marker, and robot L (r2, GPS) sees I. R (r1) needs the goal through
# I, and I must itself be helped (Fig. 7.10 d: L helps I localise, I provides the goal). The box
# is to stop at (-1.0, 0).
# GPS robots: start_yaw_deg is their heading prior (robot_agent --start-yaw-deg), refined
# from the GPS track; a robot that stands still keeps it.
name: fig7_9_d
world: worlds/fig7_9_d.yaml
lcm_port: 8022
ros_port: 12022
timeout_s: 90
robots:
  - id: r1
    config: ../robots/pusher_gps.yaml
    start_yaw_deg: 180
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-4.0, 0.0], goal_entity: goal_r,
           goal_clearance: 3.0}
  - {id: r2, config: ../robots/box_helper_gps.yaml, start_yaw_deg: 150}
  - {id: r3, config: ../robots/box_helper.yaml}

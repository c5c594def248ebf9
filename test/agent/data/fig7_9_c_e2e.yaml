# End-to-end test scenario: config/scenarios/fig7_9_c.yaml (run on the test's own ports, LCM 8030
# and ROS 12030, of the blocked-views range). The pusher r1 and robot L (r2) cannot see the goal
# marker; the intermediate robot I (r3, GPS) sees it. r1 must push box1 from (0, 0) to 3.0 m short
# of the marker at (-4.0, 0), i.e. to (-1.0, 0), with the goal provided through the coalition.
# GPS robots: start_yaw_deg is their heading prior (robot_agent --start-yaw-deg), refined
# from the GPS track; a robot that stands still keeps it.
name: fig7_9_c_e2e
world: ../../../config/scenarios/worlds/fig7_9_c.yaml
lcm_port: 8030
ros_port: 12030
timeout_s: 90
robots:
  - id: r1
    config: ../../../config/robots/pusher_gps.yaml
    start_yaw_deg: 180
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-4.0, 0.0], goal_entity: goal_r,
           goal_clearance: 3.0}
  - {id: r2, config: ../../../config/robots/box_helper_gps.yaml, start_yaw_deg: 180}
  - {id: r3, config: ../../../config/robots/box_helper_gps.yaml, start_yaw_deg: -139}

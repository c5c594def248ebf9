# End-to-end test scenario (e2e_fig7_15_turned, LCM 8045, ROS 12045): push-box-in-line of Fig.
# 7.15 with one bumper, in a turned and moved geometry (fig7_15_turned_world.yaml): r1 has a
# bumper, r2 approximates its contact by the third RPS of Table 7.6. Both push box1 4 m along +y.
name: fig7_15_turned_e2e
world: fig7_15_turned_world.yaml
lcm_port: 8045
ros_port: 12045
timeout_s: 120
robots:
  - id: r1
    config: ../../../config/robots/pusher_inline.yaml
    start_yaw_deg: 90
    task: {id: t_line_r1, ms_class: push-box-in-line, box: box1, push_heading_deg: 90, push_distance: 4.0}
  - id: r2
    config: ../../../config/robots/pusher_inline_no_bumper.yaml
    start_yaw_deg: 90
    task: {id: t_line_r2, ms_class: push-box-in-line, box: box1, push_heading_deg: 90, push_distance: 4.0}

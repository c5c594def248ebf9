# End-to-end test scenario (own LCM and ROS ports): config/scenarios/fig7_2_monitoring.yaml, the
# dynamic monitoring task of Fig. 7.2: 8 robots explore, two targets enter, r1's and r2's monitor
# tasks get the targets' global positions through coalitions with r4 (the only one localising).
name: fig7_2_monitoring_e2e
world: ../../../config/scenarios/worlds/fig7_2_monitoring.yaml
lcm_port: 7963
timeout_s: 60
robots:
  - id: r1
    config: ../../../config/robots/monitor_rig360.yaml
    task: {id: t_monitor_target1, ms_class: monitor, target: target1}
  - id: r2
    config: ../../../config/robots/monitor_rig360.yaml
    task: {id: t_monitor_target2, ms_class: monitor, target: target2}
  - id: r3
    config: ../../../config/robots/monitor_cam.yaml
    task: {id: t_explore_r3, ms_class: explore}
  - id: r4
    config: ../../../config/robots/monitor_gps.yaml
    start_yaw_deg: 90   # the operator's start heading of the GPS robot (as placed in the world)
    task: {id: t_explore_r4, ms_class: explore}
  - id: r5
    config: ../../../config/robots/monitor_cam.yaml
    task: {id: t_explore_r5, ms_class: explore}
  - id: r6
    config: ../../../config/robots/monitor_cam.yaml
    task: {id: t_explore_r6, ms_class: explore}
  - id: r7
    config: ../../../config/robots/monitor_cam.yaml
    task: {id: t_explore_r7, ms_class: explore}
  - id: r8
    config: ../../../config/robots/monitor_cam.yaml
    task: {id: t_explore_r8, ms_class: explore}

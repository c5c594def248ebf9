# Fig. 7.2 of Zhang 2012, the dynamic monitoring task (Sec. 7.1): 8 heterogeneous robots explore
# while keeping a connected sensor network (the `explore` MS class: their own sensing only); r1
# and r2 have 360 degree fiducial rigs of range 5 m, only r4 localises (GPS). Two targets enter
# (6 s and 9 s). r1's `monitor` task needs F_G(target1) and r2's F_G(target2): each explores
# and, once a target is in sight of the team, forms a coalition (Alg. 1/5) that chains sightings
# (F_R) to r4's F_G; r4 (and others) may serve in both. docs/results/monitoring.md.
# This variant: r6 localises instead of r4 (r4 gets monitor_cam.yaml, r6 monitor_gps.yaml, and
# the world moves the GPS), a configuration the scenario was not tuned on.
name: fig7_2_monitoring_r6_localises
world: worlds/fig7_2_monitoring_r6_localises.yaml
lcm_port: 7963
ros_port: 11463
timeout_s: 60
robots:
  - id: r1
    config: ../robots/monitor_rig360.yaml
    task: {id: t_monitor_target1, ms_class: monitor, target: target1}
  - id: r2
    config: ../robots/monitor_rig360.yaml
    task: {id: t_monitor_target2, ms_class: monitor, target: target2}
  - id: r3
    config: ../robots/monitor_cam.yaml
    task: {id: t_explore_r3, ms_class: explore}
  - id: r4
    config: ../robots/monitor_cam.yaml
    task: {id: t_explore_r4, ms_class: explore}
  - id: r5
    config: ../robots/monitor_cam.yaml
    task: {id: t_explore_r5, ms_class: explore}
  - id: r6
    config: ../robots/monitor_gps.yaml
    start_yaw_deg: 0   # the operator's start heading of the GPS robot (as placed in the world)
    task: {id: t_explore_r6, ms_class: explore}
  - id: r7
    config: ../robots/monitor_cam.yaml
    task: {id: t_explore_r7, ms_class: explore}
  - id: r8
    config: ../robots/monitor_cam.yaml
    task: {id: t_explore_r8, ms_class: explore}

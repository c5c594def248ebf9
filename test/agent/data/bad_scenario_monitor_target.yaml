# A monitor task whose target is not a target of the world: iq_run --check refuses it with the
# file and line of the key.
name: bad_scenario_monitor_target
world: ../../../config/scenarios/worlds/fig7_2_monitoring.yaml
lcm_port: 7964
timeout_s: 10
robots:
  - id: r1
    config: ../../../config/robots/monitor_rig360.yaml
    task: {id: t_monitor, ms_class: monitor, target: target9}
  - id: r4
    config: ../../../config/robots/monitor_gps.yaml
    task: {id: t_explore_r4, ms_class: explore}

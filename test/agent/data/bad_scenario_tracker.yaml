# A track task whose tracker is not registered: iq_run --check names the key's line.
name: bad_tracker
world: ../../../config/scenarios/worlds/table7_7_config1.yaml
lcm_port: 7951
robots:
  - id: r1
    config: ../../../config/robots/tracker.yaml
    task: {id: t_track, ms_class: track, target: target1,
           tracker: potential-fields}

# A track task in a world whose target's path leaves the floor: iq_run --check names the world's line.
name: bad_target_off_floor
world: ../../sim/data/bad_target_off_floor.yaml
lcm_port: 7952
robots:
  - id: r1
    config: ../../../config/robots/tracker.yaml
    task: {id: t_track, ms_class: track, target: target1}

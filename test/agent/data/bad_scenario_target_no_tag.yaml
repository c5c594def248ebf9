# A track task in a world whose target carries no tag: iq_run --check names the world's line.
name: bad_target_no_tag
world: ../../sim/data/bad_target_no_tag.yaml
lcm_port: 7953
robots:
  - id: r1
    config: ../../../config/robots/tracker.yaml
    task: {id: t_track, ms_class: track, target: target1}

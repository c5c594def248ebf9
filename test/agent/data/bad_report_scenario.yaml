# iq_replay --scenario with this file: its world does not parse, and the error names the world file and line.
name: bad_report
world: bad_report_world.yaml
lcm_port: 7998
robots:
  - {id: r1, config: ../../../config/robots/leader.yaml}

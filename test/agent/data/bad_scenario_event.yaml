# An event whose action is not kill or fault: iq_run --check must name this file and the line.
name: bad_event
world: ../../../config/worlds/pair_spare.yaml
lcm_port: 7881
robots:
  - id: r1
    config: ../../../config/robots/leader.yaml
events:
  - {at_s: 5, action: explode, robot: r1}

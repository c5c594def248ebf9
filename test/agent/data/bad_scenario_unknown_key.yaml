# A scenario with a misspelt key: iq_run --check must name this file, the line and the key.
name: bad
world: ../../../config/worlds/pair_spare.yaml
lcm_port: 7750
robts:
  - {id: r1, config: ../../../config/robots/leader.yaml}

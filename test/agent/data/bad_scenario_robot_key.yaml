# A robot entry with a misspelt key: iq_feasible must name this file and the line.
name: bad_robot_key
world: ../../../config/worlds/pair_spare.yaml
lcm_port: 7883
robots:
  - id: r1
    config: ../../../config/robots/leader.yaml
  - id: r2
    confg: ../../../config/robots/follower.yaml

# A maintain-formation task whose offset is not [x, y]: iq_formation_summary and iq_run --check
# must name this file and the line.
name: bad_formation_offset
world: ../../../config/worlds/pair_spare.yaml
lcm_port: 7882
robots:
  - id: r1
    config: ../../../config/robots/leader.yaml
  - id: r2
    config: ../../../config/robots/follower.yaml
    task: {id: t_r2, ms_class: maintain-formation, reference: r1,
           offset: [-1.0]}

# End-to-end test scenario (own LCM and ROS ports): config/scenarios/table7_7_config1.yaml, the
# IQ tracker (Algorithm 4) on r1 tracking target1 with its 60 degree camera and laser.
name: table7_7_config1_e2e
world: ../../../config/scenarios/worlds/table7_7_config1.yaml
lcm_port: 7950
timeout_s: 48
robots:
  - id: r1
    config: ../../../config/robots/tracker.yaml
    task: {id: t_track, ms_class: track, target: target1}

# A scenario whose task names an MS class with no registered controller: iq_run --check must say
# which class and name this file and the robot's line, and exit 2 (test/agent/CMakeLists.txt).
name: bad_scenario_unknown_ms
world: ../../../config/scenarios/worlds/pair.yaml
lcm_port: 7743
timeout_s: 10
robots:
  - {id: r1, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - id: r2
    config: ../../../config/robots/follower.yaml
    task: {id: t_r2, ms_class: fly-to-the-moon, goal: [2.5, 1.0]}

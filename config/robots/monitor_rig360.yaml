# Robot kind of the monitoring task (Fig. 7.2, config/scenarios/fig7_2_monitoring.yaml): "the
# fiducial sensors on robots 1 and 2 have longer ranges with 360-degree FOVs". A rig of five 72
# degree cameras above the body (their union: 360 degrees, range 5 m), a laser, no localisation.
# MS classes: explore (the robot's own sensing only) and monitor (explore, and provide the
# target's global position F_G(target) through a coalition; 'target' is replaced by the task's
# target, robot_agent --target).
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [goal, box, target1, target2]
tag_map: ../tags/default.yaml
markers: markers.yaml
robot:
  id: monitor_rig360
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
  rules_file: ../rules/table3_1.rules
  a_priori: ["F_M"]
  ms_classes:
    - name: explore
      implementations:
        - {name: explore-local, requires: ["F_A(local)"]}
    - name: monitor
      implementations:
        - {name: monitor-global, requires: ["F_G(target)", "F_A(local)"]}
hardware:
  camera:
    range: 5.0
    rig:
      - {mount: [0.0, 0.0, 0.45], yaw_deg: -144, fov_deg: 72}
      - {mount: [0.0, 0.0, 0.45], yaw_deg: -72, fov_deg: 72}
      - {mount: [0.0, 0.0, 0.45], yaw_deg: 0, fov_deg: 72}
      - {mount: [0.0, 0.0, 0.45], yaw_deg: 72, fov_deg: 72}
      - {mount: [0.0, 0.0, 0.45], yaw_deg: 144, fov_deg: 72}
  laser: {mount: [0.15, 0.0, 0.12], max_range: 8.0}
agent: {t_g: 0.0, t_c: 0.0, search_time_s: 0.5, info_ttl_s: 2.0, heartbeat_period_s: 0.5,
        helper_timeout_s: 2.0, request_expiry_s: 5.0}
execution:
  rho1: 0.3
  rho2: 0.02
  v_max: 0.2
  helper_v_max: 0.3
  quality_filter_s: 0.4
  omega_max: 0.8
  goal_tolerance: 0.4
  uncertainty_samples: 10
  seed: 11

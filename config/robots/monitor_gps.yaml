# Robot kind of the monitoring task (Fig. 7.2, config/scenarios/fig7_2_monitoring.yaml): a robot
# that localises (GPS, "only robot 4 can localize") with one 60 degree camera (range 3.5 m) and a
# laser.
# MS classes as config/robots/monitor_rig360.yaml.
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [goal, box, target1, target2]
tag_map: ../tags/default.yaml
markers: markers.yaml
robot:
  id: monitor_gps
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
    - {name: gps, yields: ["F_G(local)"]}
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
  camera: {mount: [0.2, 0.0, 0.3], range: 3.5, fov_deg: 60}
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

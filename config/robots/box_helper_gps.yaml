# Robot kind: a helper of the box-pushing worlds (Fig. 7.9 b-d, Fig. 7.17): GPS, a fiducial
# camera (6 m, like the pusher's) and a laser; no task of its own (MS^Delta, Alg. 3, when a
# coalition needs it). Robots L and I of Fig. 7.9 when they localise.
# One file per kind; robot_agent --id names the robot. Paths are relative to this file.
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [goal, goal_r, box, box1]
tag_map: ../tags/default.yaml
markers: markers_box_pushing.yaml
robot:
  id: box_helper_gps
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
    - {name: gps, yields: ["F_G(local)"]}
  rules_file: ../rules/table3_1.rules
  a_priori: ["F_M"]
  ms_classes:
    - name: goto-global
      implementations:
        - {name: goto-global-gps, requires: ["F_G(local)", "F_G(goal)", "F_A(local)"]}
hardware:
  camera: {mount: [0.2, 0.0, 0.42], range: 6.0, fov_deg: 60}
  laser: {mount: [0.15, 0.0, 0.12], max_range: 8.0}
agent: {t_g: 0.0, t_c: 0.0, search_time_s: 0.3, info_ttl_s: 1.0, heartbeat_period_s: 0.5,
        helper_timeout_s: 2.0, request_expiry_s: 5.0}
execution:
  rho1: 0.3
  rho2: 0.05
  v_max: 0.3
  helper_v_max: 0.55
  quality_filter_s: 0.4
  omega_max: 1.0
  goal_tolerance: 0.4
  uncertainty_samples: 20
  seed: 11

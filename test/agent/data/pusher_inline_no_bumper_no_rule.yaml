# Test robot config (scenario_check_rejects_in_line_without_contact): a push-box-in-line pusher
# with no bumper and no rule approximating one.
types: ../../../config/types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [box, box1]
tag_map: ../../../config/tags/default.yaml
markers: ../../../config/robots/markers_box_in_line.yaml
robot:
  id: pusher_inline_no_bumper
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
    - {name: gps, yields: ["F_G(local)"]}
  # Table 3.1 and the two torque RPSs of Table 7.6, not the third: no way to approximate a contact.
  rules:
    - "F_G(X) + F_R(Y, X) => F_G(Y)"
    - "F_R(Y, X) => F_R(X, Y)"
    - "F_R(X, Z) + F_R(Y, Z) => F_R(X, Y)"
    - "F_G(X) + F_G(Y) => F_R(Y, X)"
    - "F_T(Z, local) + F_T(Z, Y) => F_I(Z)"
    - "F_G(local) + F_G(Y) + F_B(Z, local) + F_B(Z, Y) => F_I(Z)"
  a_priori: ["F_M", "F_O(box1)", "F_O(local)"]
  ms_classes:
    - name: push-box-in-line
      implementations:
        - {name: push-in-line-torque, requires: ["F_T(box, local)", "F_T(box, X)", "F_B(box, local)", "F_B(box, X)", "F_G(local)", "F_G(box)"]}
        - {name: push-in-line-position, requires: ["F_G(local)", "F_G(X)", "F_G(box)", "F_B(box, local)", "F_B(box, X)"]}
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
  goal_tolerance: 0.15
  uncertainty_samples: 20
  seed: 11

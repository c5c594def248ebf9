# Robot kind: a push-box-in-line pusher without a bumper (Fig. 7.15, the cases with one bumper and
# with none): as pusher_inline.yaml, but F_B(box, local) is approximated by the third RPS of Table
# 7.6 from F_R(box, local) (the box EPS: camera-seeded laser scan matching) and the geometries.
# Both implementations of Sec. 7.2.1: the torque protocol (F_T of both robots; nothing senses force
# here) and the position protocol (both positions and contacts: the quasi-static torque). Alg. 5
# with the first two RPSs of Table 7.6 gives the MinIIS {F_I(box), F_B(box, local), F_B(box, X)}
# and what both share: F_G(local) (the robot's lane) and the box's pose (its angle error). The
# third RPS approximates a contact from positions and geometries (F_O a priori, from the marker
# file). 'box' is replaced by the task's box (MsTask::box).
# One file per kind; robot_agent --id names the robot. Paths are relative to this file.
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [box, box1]
tag_map: ../tags/default.yaml
markers: markers_box_in_line.yaml
robot:
  id: pusher_inline_no_bumper
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
    - {name: gps, yields: ["F_G(local)"]}
  rules_file: ../rules/table3_1_table7_6_all.rules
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

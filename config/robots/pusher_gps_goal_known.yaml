# Robot kind: a box pusher of Fig. 7.17 (a) (Sec. 7.2.2): it localises (GPS) and knows the goal's global
# position a priori (F_G(goal), from the task); fiducial camera, laser, bumper. The global
# implementation is first: Select-one (iq_run --strategy select-one) considers only it,
# {F_G(local), F_G(box), F_G(goal)}; the MinIIS (Alg. 5) gets F_R(goal, local) from the global
# positions by the 4th RPS of Table 3.1.
# One file per kind; robot_agent --id names the robot. Paths are relative to this file.
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [goal, goal_r, box, box1]
tag_map: ../tags/default.yaml
markers: markers_box_pushing.yaml
robot:
  id: pusher_gps_goal_known
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
    - {name: bumper, yields: ["F_B(X, local)"]}
    - {name: gps, yields: ["F_G(local)"]}
  rules_file: ../rules/table3_1.rules
  a_priori: ["F_G(goal)", "F_M"]
  # 'box' is replaced by the task's box (MsTask::box).
  ms_classes:
    - name: push-box-to-goal
      implementations:
        - {name: push-box-global, requires: ["F_G(local)", "F_G(box)", "F_G(goal)", "F_B(box, local)", "F_A(local)"]}
        - {name: push-box-relative, requires: ["F_R(box, local)", "F_R(goal, local)", "F_B(box, local)", "F_A(local)"]}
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

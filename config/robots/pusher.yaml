# Robot kind: a box pusher (Sec. 7.1.2, Fig. 7.9): fiducial camera, laser and bumper, no
# localisation. The box it pushes is seen by the camera (its AprilTags) and tracked by laser scan
# matching against its geometry from the marker file (the box EPS, exec/push_box.hpp): the
# fiducial EPS's F_R(box, local), kept by the laser where the camera cannot see the box (a pusher
# at the box sees over it). The bumper yields F_B(box, local).
# One file per kind; robot_agent --id names the robot. Paths are relative to this file.
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [goal, box, box1, box3]
tag_map: ../tags/default.yaml
markers: markers_box_pushing.yaml
robot:
  id: pusher
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
    - {name: bumper, yields: ["F_B(X, local)"]}
  rules_file: ../rules/table3_1.rules
  a_priori: ["F_G(goal)", "F_M"]
  # 'box' is replaced by the task's box (MsTask::box).
  ms_classes:
    - name: push-box-to-goal
      implementations:
        - {name: push-box-relative, requires: ["F_R(box, local)", "F_R(goal, local)", "F_B(box, local)", "F_A(local)"]}
        - {name: push-box-global, requires: ["F_G(local)", "F_G(box)", "F_G(goal)", "F_B(box, local)", "F_A(local)"]}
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

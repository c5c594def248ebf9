# Robot kind: a tracker (Sec. 7.2.2, Table 7.7): a 60 degree fiducial camera and a laser, no
# localisation. Its `track` MS keeps a moving target (AprilTags) in view: F_R(target, local)
# from the camera, F_A(local) from the laser. 'target' is replaced by the task's target
# (robot_agent --target). The tracker (iq: Algorithm 4; vfh: the baseline) is robot_agent
# --tracker (iq_run --tracker). While the target is out of view the last seen position, carried
# by odometry, stands for it (TargetMemory, exec/track.hpp).
# One file per kind; robot_agent --id names the robot. Paths are relative to this file.
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [goal, target, target1]
tag_map: ../tags/default.yaml
markers: markers_tracking.yaml
robot:
  id: tracker
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
  rules_file: ../rules/table3_1.rules
  a_priori: ["F_M"]
  ms_classes:
    - name: track
      implementations:
        - {name: track-fiducial, requires: ["F_R(target, local)", "F_A(local)"]}
hardware:
  camera: {mount: [0.2, 0.0, 0.42], range: 5.0, fov_deg: 60}
  laser: {mount: [0.15, 0.0, 0.12], max_range: 8.0}
agent: {t_g: 0.0, t_c: 0.0, search_time_s: 0.3, info_ttl_s: 1.0, heartbeat_period_s: 0.5,
        helper_timeout_s: 2.0, request_expiry_s: 5.0}
execution:
  # One robot, nobody to relax to: a low measure is improved (the track MS is Algorithm 4
  # itself), never relaxed; a lost target is gone after (robot_agent --target-memory).
  rho1: 0.3
  rho2: 0.0
  v_max: 0.4
  omega_max: 1.2
  quality_filter_s: 0.4
  goal_tolerance: 0.5
  uncertainty_samples: 10
  seed: 11

# Robot kind: a robot without localisation (type 1 of Table 7.3), with a fiducial camera and a laser.
# The rig variant for Fig. 7.12 (config/scenarios/fig7_12_rig.yaml): a 190 degree fiducial view
# from three 70 degree cameras (the dissertation's fiducial had 180 degrees and 4 m) and, as in
# follower_wide.yaml, a stiffer formation gain,
# everything else as in follower.yaml.
# One file per kind; robot_agent --id names the robot. Paths are relative to this file.
types: ../types/navigation.yaml
costs: {rps: 0.5, es_eps: 1.0, cs: 2.0, ms: 4.0}
objects: [goal, box, goal_r, goal_g, goal_y, target1, target2]
tag_map: ../tags/default.yaml
markers: markers.yaml
robot:
  id: follower_rig190
  sensors:
    - {name: fiducial, yields: ["F_R(X, local)"]}
    - {name: laser, yields: ["F_A(local)"]}
  rules_file: ../rules/table3_1.rules
  # F_G(goal) is the task's goal, given a priori (Sec. 7.1.1, Table 7.2); its value comes from
  # the task (CoalitionAgent::SetAPrioriValue).
  a_priori: ["F_G(goal)", "F_M"]
  ms_classes:
    - name: goto-global
      implementations:
        - {name: goto-global-gps, requires: ["F_G(local)", "F_G(goal)", "F_A(local)"]}
    - name: goto-relative
      implementations:
        - {name: goto-relative-global, requires: ["F_G(local)", "F_G(goal)", "F_A(local)"]}
        - {name: goto-relative-overhead, requires: ["F_R(X, local)", "F_R(X, goal)", "F_A(local)"]}
    # 'leader' is replaced by the task's reference robot.
    - name: maintain-formation
      implementations:
        - {name: formation-relative, requires: ["F_R(leader, local)", "F_A(local)"]}
        - {name: formation-global, requires: ["F_G(local)", "F_G(leader)", "F_A(local)"]}
hardware:
  # The fiducial sensor is a rig of three 70 degree cameras (world: sensors.cameras) overlapping
  # by 10 degrees at each seam; their union, 190 degrees, is the sensor's view for the IQ measure.
  camera:
    range: 4.0
    rig:
      - {mount: [0.2, 0.0, 0.3], yaw_deg: -60, fov_deg: 70}
      - {mount: [0.2, 0.0, 0.3], yaw_deg: 0, fov_deg: 70}
      - {mount: [0.2, 0.0, 0.3], yaw_deg: 60, fov_deg: 70}
  laser: {mount: [0.15, 0.0, 0.12], max_range: 8.0}
agent: {t_g: 0.0, t_c: 0.0, search_time_s: 0.3, info_ttl_s: 1.0, heartbeat_period_s: 0.5,
        helper_timeout_s: 2.0, request_expiry_s: 5.0}
execution:
  rho1: 0.3
  rho2: 0.05
  v_max: 0.3
  # maintain-formation speed per metre of position error (0.9 by default): with 0.9 a follower of
  # a leader at 0.15 m/s trails its place by 0.15 / (0.9 * 0.3) = 0.55 m, with 2.5 by 0.2 m.
  formation_gain: 2.5
  helper_v_max: 0.55
  quality_filter_s: 0.4
  omega_max: 1.0
  goal_tolerance: 0.4
  uncertainty_samples: 20
  seed: 11

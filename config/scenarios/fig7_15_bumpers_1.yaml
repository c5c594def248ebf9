# Fig. 7.15 of Zhang 2012: push-box-in-line for 4 m with 1 bumper(s) (2: both robots, 1: r1 only,
# 0: none). Both robots are assigned push-box-in-line (Sec. 7.2.1) for box1 along +x. Each needs
# the net torque F_I(box1) and both contacts (the MinIIS of Alg. 5); a robot without a bumper
# approximates its contact by the third RPS of Table 7.6 from F_R(box1, local) (the box EPS) and
# the geometries. report.json: the box's path, its largest angle and lateral errors against the
# line of pushing; box_errors.png: both over the run.
name: fig7_15_bumpers_1
world: worlds/fig7_15_bumpers_1.yaml
lcm_port: 8041
ros_port: 12041
timeout_s: 120
robots:
  - id: r1
    config: ../robots/pusher_inline.yaml
    start_yaw_deg: 0
    task: {id: t_line_r1, ms_class: push-box-in-line, box: box1, push_heading_deg: 0, push_distance: 4.0}
  - id: r2
    config: ../robots/pusher_inline_no_bumper.yaml
    start_yaw_deg: 0
    task: {id: t_line_r2, ms_class: push-box-in-line, box: box1, push_heading_deg: 0, push_distance: 4.0}

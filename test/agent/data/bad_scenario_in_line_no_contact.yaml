# Bad scenario (scenario_check_rejects_in_line_without_contact): r2 is assigned push-box-in-line
# but has no bumper and no rule to approximate its contact with the box.
name: bad_in_line_no_contact
world: ../../../config/scenarios/worlds/fig7_15_bumpers_1.yaml
lcm_port: 8041
ros_port: 12041
timeout_s: 120
robots:
  - id: r1
    config: ../../../config/robots/pusher_inline.yaml
    start_yaw_deg: 0
    task: {id: t_line_r1, ms_class: push-box-in-line, box: box1, push_heading_deg: 0, push_distance: 4.0}
  - id: r2
    config: pusher_inline_no_bumper_no_rule.yaml
    start_yaw_deg: 0
    task: {id: t_line_r2, ms_class: push-box-in-line, box: box1, push_heading_deg: 0, push_distance: 4.0}

# push-box-in-line (Fig. 7.15, both bumpers) with the robots staggered: r2 starts behind, beside
# and turned (worlds/fig7_15_staggered.yaml). The protocol's waiting is what keeps the box straight.
name: fig7_15_staggered
world: worlds/fig7_15_staggered.yaml
lcm_port: 8043
ros_port: 12043
timeout_s: 120
robots:
  - id: r1
    config: ../robots/pusher_inline.yaml
    start_yaw_deg: 0
    task: {id: t_line_r1, ms_class: push-box-in-line, box: box1, push_heading_deg: 0, push_distance: 4.0}
  - id: r2
    config: ../robots/pusher_inline.yaml
    start_yaw_deg: 20
    task: {id: t_line_r2, ms_class: push-box-in-line, box: box1, push_heading_deg: 0, push_distance: 4.0}

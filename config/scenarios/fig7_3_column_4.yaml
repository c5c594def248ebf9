# Fig. 7.3: column of 4; every robot gets goto-global 2 m ahead (the column advances, as in Fig. 3.6(a); the leader moves too, or r2's goal would lie beyond it); what is measured is
# the time until the last robot has its coalition (report.json: time_to_coalition_s).
name: fig7_3_column_4
world: ../worlds/column_4.yaml
lcm_port: 7804
timeout_s: 20
robots:
  - id: r1
    config: ../robots/leader.yaml
    start_yaw_deg: 0
    task: {id: t_r1, ms_class: goto-global, goal: [5.00, 0.0]}
  - id: r2
    config: ../robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [3.70, 0.0]}
  - id: r3
    config: ../robots/follower.yaml
    task: {id: t_r3, ms_class: goto-global, goal: [2.40, 0.0]}
  - id: r4
    config: ../robots/follower.yaml
    task: {id: t_r4, ms_class: goto-global, goal: [1.10, 0.0]}

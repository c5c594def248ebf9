# Fig. 7.11(a)/(d) of Zhang 2012, scenario 1 (world config/worlds/fig7_11_a.yaml).
# All three robots are assigned goto-global to the same goal (3.0, 0.0). r1 localises with GPS and
# navigates by itself; r2 and r3 have no localisation and must form coalitions (r1's F_R(goal, r1)
# over LCM with their own fiducial sighting F_R(r1, local), or a localised teammate's F_G with the
# sighting of it). What is measured: the coalition each follower sets up (report.json), and where
# each robot stops. The team shares one goal F_G(goal) = (3, 0), as in the dissertation; each
# follower's destination is its place in the triangle there (goal_offset, map axes; r1 goes to the
# goal point itself), see docs/results/execution/fig7_11_7_13.md.
name: fig7_11_a
world: ../worlds/fig7_11_a.yaml
lcm_port: 7815
timeout_s: 45
robots:
  - id: r1
    config: ../robots/leader.yaml
    start_yaw_deg: 0
    task: {id: t_r1, ms_class: goto-global, goal: [3.0, 0.0]}
  - id: r2
    config: ../robots/follower.yaml
    task: {id: t_r2, ms_class: goto-global, goal: [3.0, 0.0], goal_offset: [-1.2, 0.5]}
  - id: r3
    config: ../robots/follower.yaml
    task: {id: t_r3, ms_class: goto-global, goal: [3.0, 0.0], goal_offset: [-1.2, -0.5]}

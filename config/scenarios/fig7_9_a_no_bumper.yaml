# Fig. 7.9 (a) with a pusher that has no bumper (pusher_no_bumper.yaml): F_B(box1, local) is
# approximated from F_R(box1, local) + F_O(box1) + F_O(local) (the third RPS of Table 7.6, a
# registered conversion of the one evaluator) instead of being sensed. Same world and task as
# fig7_9_a.yaml (the world's bumper is there, the agent does not use it).
name: fig7_9_a_no_bumper
world: worlds/fig7_9_a.yaml
lcm_port: 7944
ros_port: 11444
timeout_s: 90
robots:
  - id: r1
    config: ../robots/pusher_no_bumper.yaml
    task: {id: t_push, ms_class: push-box-to-goal, box: box1, goal: [-1.6, 0.0], goal_clearance: 0.6}

# End-to-end test scenario (own LCM port): the variant behind_swapped of config/scenarios/variants
# (written after the shipped scenarios were tuned): the follower is r1 and sees nobody; the only
# localiser, r2, stands 1.5 m behind it, off the centre line, and sees its back. r1 must form
# {r1, r2} on r2's sighting of it (F_G(r2) + F_R(r1, r2) => F_G(r1)) and reach its goal; r2 drives
# to its own place 1.5 m short of the goal keeping r1 in view.
name: behind_swapped_e2e
world: ../../../config/scenarios/variants/worlds/behind_swapped.yaml
lcm_port: 7743
timeout_s: 60
robots:
  - id: r1
    config: ../../../config/robots/follower.yaml
    start_yaw_deg: 0
    task: {id: t_r1, ms_class: goto-global, goal: [2.5, 1.0]}
  - id: r2
    config: ../../../config/robots/leader.yaml
    start_yaw_deg: 0
    task: {id: t_r2, ms_class: goto-global, goal: [2.5, 1.0], goal_offset: [-1.5, 0.0]}

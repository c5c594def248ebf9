# The tasks of the Fig. 7.34 scenario (config/scenarios/fig7_34_variant.yaml, Sec. 7.5.3): one goto-global
# task per follower, each to achieve a localisation capability (a leader's F_G and a relative
# position F_R) and navigate to its goal. r2 has no leader in sight: its task gets no bid in the
# Easy Auction; in the IMS Auction r2 sends information task requests (find-entity, Fig. 6.1),
# and nav_r2 runs after the IMS task of its partial-order plan. Goals in the map frame (metres).
tasks:
  - id: nav_r1
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [-4.0, 4.0]
    target: r1
  - id: nav_r2
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [6.5, -2.0]
    target: r2
    ims_reward: 40.0
  - id: nav_r3
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [4.0, 4.0]
    target: r3

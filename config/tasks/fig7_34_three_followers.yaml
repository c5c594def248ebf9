# Sec. 7.5.3, Fig. 7.34: three tasks, each for one follower to achieve a localization capability
# (a leader's F_G plus a relative position F_R) and navigate to its goal. The bottom follower (f3)
# has no leader in sight: it bids nothing in the Easy Auction, answers the IMS Auction with an
# information task request (find-entity), and its task runs after the IMS task in the plan.
# `target` is the follower the task is for; goals are in the map frame (metres).
_scenario: fig7_34
tasks:
  - id: nav_f1
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [8.0, 4.0]
    target: f1
  - id: nav_f2
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [8.0, 0.0]
    target: f2
  - id: nav_f3
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [8.0, -4.0]
    target: f3
    ims_reward: 40.0

# The tasks of the Fig. 7.1 scenario (config/scenarios/fig7_1_auction.yaml) allocated by the
# auctioneer (Zhang 2012, Ch. 6, Alg. 11): one goto-global task per follower. Each follower
# searches for an executable coalition (IQ-ASyMTRe over LCM, from what its camera sees), bids it
# with its cost and quality (Alg. 12), and executes the task it wins with the coalition it bid.
# `target` is the follower the task is for; goals are in the map frame (metres).
tasks:
  - id: t_r1
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [-2.0, -3.0]
    target: r1
  - id: t_r2
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [0.5, 0.0]
    target: r2
  - id: t_r3
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [3.5, -3.0]
    target: r3

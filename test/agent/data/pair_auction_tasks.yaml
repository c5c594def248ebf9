# The task of pair_auction_auth_e2e.yaml and pair_auction_e2e.yaml: r2 (no localisation of its own) to a goal 4 m ahead.
tasks:
  - id: t_r2
    type: goto
    ms_class: goto-global
    reward: 100.0
    goal: [0.5, 0.5]
    target: r2

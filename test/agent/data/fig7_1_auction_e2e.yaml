# End-to-end test copy of config/scenarios/fig7_1_auction.yaml (the test overrides the LCM port).
# Fig. 7.1 with task allocation (Zhang 2012, Ch. 6): the same world and robots as
# config/scenarios/fig7_1.yaml, but no robot is given a task. The auctioneer (Alg. 11) announces
# the three tasks of config/tasks/fig7_1_auction.yaml; each follower searches for executable
# coalitions, bids the cheapest with its cost and coalition quality (Alg. 12); the auctioneer
# allocates the bids (ResourceCentricApprox) so that a robot serves at most one task at a time;
# each winner sets up the coalition it bid and executes it (Alg. 7).
name: fig7_1_auction_e2e
world: ../../../config/worlds/navigation_clusters.yaml
lcm_port: 7749
timeout_s: 100
auction:
  tasks: ../../../config/tasks/fig7_1_auction.yaml
  method: rca
  bid_time_s: 3.0
  decide_after_s: 1.5
  retry_s: 2.0
  ims_after_s: 0
robots:
  - {id: r1, config: ../../../config/robots/follower.yaml}
  - {id: r2, config: ../../../config/robots/follower.yaml}
  - {id: r3, config: ../../../config/robots/follower.yaml}
  - {id: r4, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - {id: r5, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - {id: r6, config: ../../../config/robots/leader.yaml, start_yaw_deg: -90}
  - {id: r7, config: ../../../config/robots/leader.yaml, start_yaw_deg: -90}
  - {id: r8, config: ../../../config/robots/leader.yaml, start_yaw_deg: 180}
  - {id: r9, config: ../../../config/robots/leader.yaml, start_yaw_deg: 180}

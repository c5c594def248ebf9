# End-to-end test of a restarted auction winner (test/agent/e2e_test.cpp,
# AuctionWinnerKilledAndRestartedGetsItsTaskBackAndDoesIt): the pair of pair_e2e.yaml, its one
# task given by the auctioneer. The test kills r2's robot_agent while it executes the task it won
# and starts it again; the auctioneer hears the new incarnation, takes the task back and
# announces it again.
name: pair_auction_e2e
world: ../../../config/scenarios/worlds/pair.yaml
lcm_port: 7921
timeout_s: 90
auction:
  tasks: pair_auction_tasks.yaml
  method: rca
  bid_time_s: 2.0
  decide_after_s: 1.0
  retry_s: 2.0
  ims_after_s: 0
robots:
  - {id: r1, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - {id: r2, config: ../../../config/robots/follower.yaml}

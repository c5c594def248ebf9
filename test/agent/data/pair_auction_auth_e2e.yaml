# End-to-end test of authenticated messages (test/agent/auth_e2e_test.cpp): the pair of
# pair_e2e.yaml, its one task given by the auctioneer, every robot and auction message sealed
# with the team key auth_e2e.key (test only). The test runs iq_lcm_attack beside it.
name: pair_auction_auth_e2e
world: ../../../config/scenarios/worlds/pair.yaml
lcm_port: 7920
timeout_s: 60
auth:
  key: auth_e2e.key
  window_s: 10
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

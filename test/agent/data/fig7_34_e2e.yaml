# End-to-end test copy of config/scenarios/fig7_34.yaml (the test runs it on its own LCM port, a free roscore port).
# Fig. 7.34 of Zhang 2012 (Sec. 7.5.3): task allocation with a task that has no executable
# coalition. Three followers (r1, r2, r3) without localisation and three GPS leaders (r4, r5,
# r6); the auctioneer (Alg. 11) announces the three tasks of config/tasks/fig7_34.yaml. r1 and r3
# see a leader and win their tasks in the Easy Auction. r2 sees nobody: no bid; its task goes to
# the IMS Auction, where r2 reasons about the alternatives (Fig. 6.1: F_R(leader, r2) by r2's
# find-entity, or F_R(r2, leader) by the leader's) and sends them as information task requests.
# The auctioneer makes them one IMS task (the precondition of nav_r2 in the partial-order plan);
# r2 and its free potential leader r5 both bid; the cheaper (r2: no CS) wins, turns until a
# leader is in view, reports DONE; nav_r2 is announced again, r2 bids {r2, r5} and navigates.
name: fig7_34_e2e
world: ../../../config/worlds/fig7_34.yaml
lcm_port: 7923
timeout_s: 150
auction:
  tasks: ../../../config/tasks/fig7_34.yaml
  method: rca
  bid_time_s: 3.0
  decide_after_s: 1.5
  retry_s: 2.0
  ims_after_s: 6.0
robots:
  - {id: r1, config: ../../../config/robots/follower.yaml}
  - {id: r2, config: ../../../config/robots/follower.yaml}
  - {id: r3, config: ../../../config/robots/follower.yaml}
  - {id: r4, config: ../../../config/robots/leader.yaml, start_yaw_deg: 0}
  - {id: r5, config: ../../../config/robots/leader.yaml, start_yaw_deg: 180}
  - {id: r6, config: ../../../config/robots/leader.yaml, start_yaw_deg: 180}

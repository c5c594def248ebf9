#pragma once
/// @file
/// Every LCM channel of the stack, in one place. Between robots: information, requests, set-up
/// and heartbeats (the coalition agents); the auction (Alg. 11/12); task status (robots ->
/// auctioneer, iq_run, the report); the simulator's ground truth (for reports and pictures only:
/// no agent reads it).

namespace iq {

// Coalition formation and execution (robot_agent/src/agent, Ch. 3-4).
inline constexpr const char* kInfoChannel = "IQ_INFO";            ///< info_instance_t
inline constexpr const char* kRequestChannel = "IQ_REQUEST";      ///< info_request_t
inline constexpr const char* kSetupChannel = "IQ_SETUP";          ///< coalition_setup_t
inline constexpr const char* kHeartbeatChannel = "IQ_HEARTBEAT";  ///< heartbeat_t

// Task allocation (auctioneer/, Ch. 5-6).
inline constexpr const char* kAnnounceChannel = "IQ_TASK_ANNOUNCE";  ///< task_announce_t
inline constexpr const char* kBidChannel = "IQ_BID";                  ///< bid_t
inline constexpr const char* kAssignChannel = "IQ_TASK_ASSIGN";      ///< task_assign_t
inline constexpr const char* kStatusChannel = "IQ_TASK_STATUS";      ///< task_status_t
inline constexpr const char* kImsPlanChannel = "IQ_IMS_PLAN";        ///< ims_plan_t

// The simulator (sim_ode/): ground truth of every body, for reports only.
inline constexpr const char* kGroundTruthChannel = "SIM_GROUND_TRUTH";  ///< ground_truth_t

}  // namespace iq

#pragma once
/// @file
/// The auction set-up the auction fuzz targets and the seed generator share: the Fig. 7.1 tasks
/// (config/tasks/fig7_1_auction.yaml), an auctioneer whose output is kept as the bytes LCM would
/// carry, and the messages a robot would send.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "iq/auction/auctioneer.hpp"
#include "iq/auction/protocol.hpp"
#include "iq/auction/task_file.hpp"

#include <spdlog/spdlog.h>

namespace iq::fuzz {

template <typename T>
std::vector<uint8_t> Encode(const T& m) {
  std::vector<uint8_t> out(static_cast<size_t>(m.getEncodedSize()));
  m.encode(out.data(), 0, static_cast<int>(out.size()));
  return out;
}

/// The auctioneer's messages, encoded, with utime 0 (so that seeds are reproducible).
struct RecordingOutput : auction::AuctionOutput {
  std::vector<std::pair<std::string, std::vector<uint8_t>>> sent;
  std::vector<iq_lcm::task_announce_t> announces;
  void Announce(const iq_lcm::task_announce_t& m) override {
    announces.push_back(m);
    announces.back().utime = 0;
    sent.emplace_back(auction::kAnnounceChannel, Encode(announces.back()));
  }
  void Assign(const iq_lcm::task_assign_t& m) override {
    auto c = m;
    c.utime = 0;
    sent.emplace_back(auction::kAssignChannel, Encode(c));
  }
  void Plan(const iq_lcm::ims_plan_t& m) override {
    auto c = m;
    c.utime = 0;
    sent.emplace_back(auction::kImsPlanChannel, Encode(c));
  }
};

/// The auctioneer logs every round at info level; quiet, so that fuzzing is not a log writer.
inline void QuietLogs() { spdlog::set_level(spdlog::level::warn); }

inline const std::vector<auction::TaskSpec>& Fig71Tasks() {
  static const auto t = auction::LoadTasks(std::string(IQ_CONFIG_DIR) + "/tasks/fig7_1_auction.yaml");
  return t;
}

inline auction::AuctioneerOptions FuzzAuctionOptions() {
  auction::AuctioneerOptions o;
  o.bid_time_s = 1.0;
  o.retry_s = 0.5;
  o.ims_after_s = 1.5;
  o.max_bids_per_task = 8;
  return o;
}

/// A coalition bid as AuctionClient::Bid makes it.
inline iq_lcm::bid_t CoalitionBid(const iq_lcm::task_announce_t& a, const std::string& robot,
                                  std::vector<std::string> members, double cost, double quality) {
  iq_lcm::bid_t b{};
  b.auction_id = a.auction_id;
  b.task_id = a.task_id;
  b.robot = robot;
  b.members = std::move(members);
  b.cost = cost;
  b.quality = quality;
  b.expected_cost = auction::SuccessModel::Standard().ExpectedCost(cost, quality, a.task_type);
  b.reward = a.reward;
  auction::FixCounts(b);
  return b;
}

/// An information task request (Sec. 6.1.2) as AuctionClient::RequestInformation makes it.
inline iq_lcm::bid_t InformationRequest(const iq_lcm::task_announce_t& a, const std::string& robot,
                                        std::vector<std::string> missing) {
  iq_lcm::bid_t b{};
  b.auction_id = a.auction_id;
  b.task_id = a.task_id;
  b.robot = robot;
  b.reward = a.reward;
  b.missing = std::move(missing);
  auction::FixCounts(b);
  return b;
}

inline iq_lcm::task_status_t Status(const std::string& task, const std::string& robot, int8_t status,
                                    double progress, const std::string& detail) {
  iq_lcm::task_status_t s{};
  s.task_id = task;
  s.robot = robot;
  s.status = status;
  s.progress = progress;
  s.detail = detail;
  return s;
}

}  // namespace iq::fuzz

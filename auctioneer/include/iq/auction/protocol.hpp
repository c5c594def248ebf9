#pragma once
/// @file
/// The auction protocol of Zhang 2012, Ch. 6 (Algorithms 11 and 12) on the wire: channel names,
/// the task-specific success function F(Q_c, Y_t) and the expected cost of Sec. 6.1.1, the
/// encoding of information task requests (Sec. 6.1.2), and the validation every receiver applies
/// before it trusts a message. Shared by AuctionClient (robot side) and Auctioneer.
///
/// Phases and messages (all `iq_lcm` types, see lcmtypes/README.md):
///  - Easy Auction: `task_announce_t` with `ims = false`. Robots that find an executable
///    coalition answer with a `bid_t` whose `members` is the coalition (the bidder, its leader,
///    included), `cost` the coalition cost, `quality` the coalition quality and
///    `expected_cost = cost / F(quality, task_type)`.
///  - IMS Auction: `task_announce_t` with `ims = true` for a task that had no executable
///    coalition for long enough. Robots answer with information task requests: a `bid_t` with
///    `num_members = 0` and `missing` listing what must be made available, each entry written
///    `"<ims_class>:<information instance>"`, e.g. `"find-entity:F_R(r1,r2)"`. The entries of
///    one request are all needed (a conjunction); separate requests are alternatives. A robot
///    may also send such a request in the Easy Auction phase, when it already knows what is
///    missing.
///  - The auctioneer turns the chosen request into IMS tasks (one per entry, announced in the
///    Easy Auction phase with `parent_task_id` set and `missing = {entry}`, `task_type` and
///    `ms_class` the IMS class) and publishes an `ims_plan_t`: the IMS steps first, the original
///    task after all of them. The original task is announced again when its IMS tasks are DONE.
///    The process may recurse (an IMS task may have its own IMS tasks).
///  - `task_assign_t` gives every announced task's outcome (`winner = ""` when nobody won);
///    the winner (leader) reports `task_status_t` (STARTED, DONE, FAILED, RELEASED).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "iq_lcm/bid_t.hpp"
#include "iq_lcm/heartbeat_t.hpp"
#include "iq_lcm/channels.hpp"
#include "iq_lcm/safe_decode.hpp"
#include "iq_lcm/ims_plan_t.hpp"
#include "iq_lcm/task_announce_t.hpp"
#include "iq_lcm/task_assign_t.hpp"
#include "iq_lcm/task_status_t.hpp"

namespace iq::auction {

/// Channel names, in one place (lcmtypes/README.md).
using iq::kAnnounceChannel;  // channel names: iq_lcm/channels.hpp
using iq::kAssignChannel;
using iq::kBidChannel;
using iq::kHeartbeatChannel;
using iq::kImsPlanChannel;
using iq::kStatusChannel;

/// Default LCM URL: UDP multicast kept on this host (ttl=0), as the agents use.
inline constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

/// Wire limits a receiver enforces.
inline constexpr int kMaxMembers = 64;       ///< iq_alloc's largest team
inline constexpr int kMaxMissing = 16;       ///< entries of one information task request
inline constexpr int kMaxPlanSteps = 256;
inline constexpr std::size_t kMaxIdLength = 128;

/// F(q) = floor + (1 - floor) q^exponent, the success ratio theta of a coalition of quality q for
/// one task type (Sec. 6.1.1, F: [0, 1] x T -> [0, 1]). floor in [0, 1], exponent > 0. A task
/// whose success hardly depends on information quality (navigation, where robots can coordinate
/// by communication) has a floor near 1; one that depends on it strongly (tracking) has floor 0
/// and exponent > 1. The dissertation gives no numbers; the presets of SuccessModel::Standard are
/// this project's choices.
struct SuccessFunction {
  double floor{0.0};
  double exponent{1.0};
};

/// F(Q_c, Y_t) of Sec. 6.1.1, configurable per task type, and the expected cost
/// cost(c, t) = cost^(c, t) / F(Q_c, Y_t).
class SuccessModel {
 public:
  /// Every type uses F(q) = q.
  SuccessModel() = default;

  /// goto, goto-global, goto-relative, navigate: floor 0.8, exponent 1; track: floor 0, exponent
  /// 2; push-box: floor 0.5, exponent 1; find-entity: floor 0.9, exponent 1; others: F(q) = q.
  static SuccessModel Standard();

  /// Sets F for `task_type`. Throws std::invalid_argument for floor outside [0, 1], exponent not
  /// positive or NaN.
  void Set(const std::string& task_type, SuccessFunction f);
  /// Sets F for the types without their own entry.
  void SetDefault(SuccessFunction f);

  /// F(quality, task_type) in [0, 1]. Throws std::invalid_argument if quality is NaN or outside
  /// [0, 1]. O(log |types|).
  double F(double quality, const std::string& task_type) const;

  /// cost / F(quality, task_type); +infinity when F is 0 (the coalition is certain to fail).
  /// Throws std::invalid_argument if cost is negative or not finite, or quality is bad.
  double ExpectedCost(double cost, double quality, const std::string& task_type) const;

 private:
  SuccessFunction default_{};
  std::map<std::string, SuccessFunction> by_type_;
};

/// One entry of an information task request or of an IMS task (Sec. 6.1.2): run the information
/// MS `ims_class` so that `information` becomes available.
struct MissingInfo {
  std::string ims_class;    ///< e.g. "find-entity"
  std::string information;  ///< e.g. "F_R(r1,r2)"
  /// "ims_class:information".
  std::string Encode() const { return ims_class + ":" + information; }
  bool operator==(const MissingInfo& o) const {
    return ims_class == o.ims_class && information == o.information;
  }
};

/// Parses "ims_class:information" (split at the first ':'); nullopt when a part is empty, the
/// entry is longer than kMaxIdLength or holds whitespace or control characters.
std::optional<MissingInfo> ParseMissingInfo(const std::string& entry);

/// Validation of received messages. Each returns "" when the message is usable, otherwise the
/// reason it is dropped: "empty id", "nan", "range", "count", "members", "missing", "steps".
/// Counts are checked against the vectors and the limits above; strings against kMaxIdLength.
std::string ValidateAnnounce(const iq_lcm::task_announce_t& m);
/// A bid needs members (the bidder among them, no duplicates) or missing entries, finite
/// non-negative costs with expected_cost >= cost (F <= 1), quality in [0, 1], reward > 0.
std::string ValidateBid(const iq_lcm::bid_t& m);
/// winner "" (nobody won, no members) or a winner listed in members.
std::string ValidateAssign(const iq_lcm::task_assign_t& m);
std::string ValidateStatus(const iq_lcm::task_status_t& m);
/// The fields the auctioneer uses of a robot's heartbeat: a robot id and an incarnation >= 0.
std::string ValidateHeartbeat(const iq_lcm::heartbeat_t& m);
/// Unique non-empty step ids, `after` naming other steps of the plan, no cycle.
std::string ValidatePlan(const iq_lcm::ims_plan_t& m);

using iq_lcm::SafeDecode;  // iq_lcm/safe_decode.hpp: never throws on a corrupt buffer

/// Sets the num_* counts of outgoing messages from their vectors (a count that disagrees with
/// its vector would make the generated encoder read out of bounds).
void FixCounts(iq_lcm::task_announce_t& m);
void FixCounts(iq_lcm::bid_t& m);
void FixCounts(iq_lcm::task_assign_t& m);
void FixCounts(iq_lcm::ims_plan_t& m);

/// Counts of dropped messages by reason, and by channel and reason.
class DropCounter {
 public:
  void Drop(const std::string& reason) {
    ++total_;
    ++by_reason_[reason];
  }
  /// A message of `channel` dropped for `reason`: counted by reason and by channel.
  void Drop(const std::string& channel, const std::string& reason) {
    Drop(reason);
    ++by_channel_[channel][reason];
  }
  std::int64_t total() const { return total_; }
  const std::map<std::string, std::int64_t>& by_reason() const { return by_reason_; }
  /// channel -> reason -> count, for the drops given a channel.
  const std::map<std::string, std::map<std::string, std::int64_t>>& by_channel() const { return by_channel_; }
  std::int64_t count(const std::string& reason) const {
    const auto it = by_reason_.find(reason);
    return it == by_reason_.end() ? 0 : it->second;
  }

 private:
  std::int64_t total_{0};
  std::map<std::string, std::int64_t> by_reason_;
  std::map<std::string, std::map<std::string, std::int64_t>> by_channel_;
};

}  // namespace iq::auction

#pragma once
/// @file
/// The robot side of the auction (Algorithm 12 of Zhang 2012, Sec. 6.2) over LCM.
///
/// An AuctionClient receives task announcements, assignments, task status and IMS plans,
/// validates each (counts, NaNs, ranges, empty ids; see protocol.hpp) and drops and counts what is
/// malformed, and sends bids, information task requests and task status. It does not reason: the
/// robot's IQ-ASyMTRe search decides what to bid. Usage from a robot node:
///
/// @code
///   iq::auction::AuctionClient::Options opt;
///   opt.robot_id = "r1";
///   opt.success = iq::auction::SuccessModel::Standard();  // F(Q_c, Y_t) per task type
///   iq::auction::AuctionClient auction(iq::auction::kDefaultLcmUrl, opt);
///   if (!auction.good()) { /* bad URL or no multicast route */ }
///
///   auction.OnAnnounce([&](const iq::auction::Announcement& a) {
///     if (auction.busy()) return;                      // Alg. 12: executing, ignore auctions
///     if (a.phase == iq::auction::Phase::kEasy) {
///       // IQ-ASyMTRe: executable coalitions for the MS class a.ms_class (e.g. goto-relative).
///       if (found) auction.Bid(a, {"r1", "r4"}, /*cost=*/12.0, /*quality=*/0.75);
///       else auction.RequestInformation(a, {{"find-entity", "F_R(r1,r4)"}});  // optional
///     } else {                                          // IMS Auction: what is missing?
///       auction.RequestInformation(a, {{"find-entity", "F_R(r1,r4)"}});
///     }
///   });
///   auction.OnAssign([&](const iq::auction::Assignment& w) {
///     if (w.i_lead) { /* set the coalition w.members up (Sec. 3.2.6) and execute */ }
///     else if (w.i_am_member) { /* help the leader w.winner */ }
///   });
///   // in the node's loop (or poll auction.fileno()):
///   auction.Handle(/*timeout_ms=*/0);
///   // when the task ends:
///   auction.ReportStatus(task_id, iq_lcm::task_status_t::DONE, /*progress=*/0.0, "at goal");
/// @endcode
///
/// Without a callback, events are queued and taken with TakeAnnouncements(), TakeAssignments()
/// and TakePlans() (the poll API). Not thread-safe: call everything from one thread.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "iq/auction/protocol.hpp"
#include "iq/net/auth.hpp"
#include "iq/net/faults.hpp"

namespace iq::auction {

/// Which phase an announcement belongs to (Alg. 11, 12).
enum class Phase {
  kEasy,  ///< bid executable coalitions
  kIms,   ///< IMS Auction: answer with information task requests
};

/// A validated task_announce_t.
struct Announcement {
  int auction_id{0};
  std::string task_id;
  std::string task_type;       ///< Y_t of F(Q_c, Y_t)
  std::string ms_class;        ///< the MS class to activate, e.g. "goto-relative", "find-entity"
  double reward{0.0};
  double goal_x{0.0};
  double goal_y{0.0};
  std::string target;
  double bid_deadline_s{0.0};  ///< bids later than this after the announcement are stale
  Phase phase{Phase::kEasy};
  std::string parent_task_id;  ///< non-empty for an IMS task (Sec. 6.1.2)
  std::vector<MissingInfo> missing;
};

/// A validated task_assign_t, with what it means for this robot.
struct Assignment {
  int auction_id{0};
  std::string task_id;
  std::string winner;  ///< "" when nobody won (the task is announced again later)
  std::vector<std::string> members;
  double utility{0.0};
  bool i_lead{false};       ///< this robot is the winner (leader)
  bool i_am_member{false};  ///< this robot is in members (leader included)
};

/// A validated ims_plan_t (Sec. 6.1.2).
struct PlanStep {
  std::string step_id;
  std::string task_id;
  std::string robot;  ///< "" until allocated
  std::vector<std::string> after;
};
struct ImsPlan {
  std::string task_id;  ///< the original task
  std::vector<PlanStep> steps;
};

class AuctionClient {
 public:
  struct Options {
    std::string robot_id;        ///< this robot; required
    SuccessModel success{};      ///< F(Q_c, Y_t) of Sec. 6.1.1
    bool queue_when_no_callback{true};  ///< poll API: keep events that have no callback
    /// In-process use (deterministic tests on an in-memory bus): when set, the client opens no
    /// LCM and the URL is ignored; what it sends goes to this function as (channel, the encoded
    /// bytes LCM would carry), and what it receives is given to Deliver().
    std::function<void(const std::string& channel, const std::vector<std::uint8_t>& bytes)> publish;
    /// The clock of the utime of what it sends (microseconds); empty: the system clock.
    std::function<std::int64_t()> clock_us;
    /// Message faults injected on receive (loss, delay, duplication, reordering; seeded), as in
    /// the robots' transport: what LCM delivers passes through a net::FaultyLink and is handled
    /// when due, in Handle(). Also applied to Deliver(). Validated by the constructor.
    net::NetFaults faults{};
    /// Authenticated messages (iq/net/auth.hpp): with a team key what it sends is sealed (sender
    /// robot_id) and what it receives must verify, be fresh and not replayed; rejections are
    /// dropped with an "auth: ..." reason. The clock of the counters and the window is clock_us
    /// when set, else the system clock. None: bare payloads, envelopes unwrapped unverified.
    std::optional<net::AuthKey> auth_key;
    double auth_window_s{30.0};
  };

  /// Connects to `lcm_url` and subscribes to IQ_TASK_ANNOUNCE, IQ_TASK_ASSIGN, IQ_TASK_STATUS and
  /// IQ_IMS_PLAN. Throws std::invalid_argument for an empty robot id.
  AuctionClient(const std::string& lcm_url, Options options);
  ~AuctionClient();
  AuctionClient(const AuctionClient&) = delete;
  AuctionClient& operator=(const AuctionClient&) = delete;

  /// False if LCM could not be initialised (always true with Options::publish).
  bool good() const;
  const std::string& robot_id() const;

  /// What the authentication accepted and rejected.
  const net::AuthCounts& auth_counts() const;
  bool authenticated() const;

  /// Waits up to `timeout_ms` (0: do not wait) for messages and handles them. Returns the number
  /// of LCM messages handled, or -1 on an LCM error (0 at once with Options::publish).
  int Handle(int timeout_ms);
  /// Handles messages until none arrives within `timeout_ms`; returns how many were handled.
  int HandleAll(int timeout_ms = 0);
  /// The LCM file descriptor, for poll/select loops (-1 with Options::publish).
  int fileno() const;
  /// Handles `size` bytes received on `channel` (one of the four above; others are ignored) as
  /// if LCM had delivered them: decoded, validated, dispatched. For Options::publish clients.
  void Deliver(const std::string& channel, const void* data, std::size_t size);
  /// What the injected faults did (all zero without faults).
  net::NetFaultCounts fault_counts() const;

  void OnAnnounce(std::function<void(const Announcement&)> cb);
  void OnAssign(std::function<void(const Assignment&)> cb);
  void OnPlan(std::function<void(const ImsPlan&)> cb);
  std::vector<Announcement> TakeAnnouncements();
  std::vector<Assignment> TakeAssignments();
  std::vector<ImsPlan> TakePlans();

  /// Sends a coalition bid for `a` (Alg. 12): `members` (this robot is added if absent),
  /// coalition cost and quality; the expected cost is ExpectedCost(cost, quality, a.task_type)
  /// and the reward a.reward. Returns false, sending nothing, if cost or quality are invalid,
  /// a member id is bad or duplicated, or F is 0 (infinite expected cost).
  bool Bid(const Announcement& a, std::vector<std::string> members, double cost, double quality);

  /// Sends an information task request for `a` (Sec. 6.1.2): a bid with no members listing the
  /// missing information and the IMS class that would make each available (a conjunction).
  /// Returns false, sending nothing, if `missing` is empty, longer than kMaxMissing or has an
  /// empty part.
  bool RequestInformation(const Announcement& a, const std::vector<MissingInfo>& missing);

  /// Sends task_status_t for `task_id` from this robot (the leader). DONE, FAILED and RELEASED
  /// end this robot's part (busy() becomes false). `status` is a task_status_t constant.
  void ReportStatus(const std::string& task_id, int8_t status, double progress,
                    const std::string& detail = "");

  /// cost / F(quality, task_type) with this client's SuccessModel (Sec. 6.1.1).
  double ExpectedCost(double cost, double quality, const std::string& task_type) const;
  const SuccessModel& success_model() const;

  /// The task this robot leads or helps, from the last assignment naming it, until the
  /// leader's DONE / FAILED / RELEASED (seen on IQ_TASK_STATUS or sent by ReportStatus), or an
  /// assignment of the same task and auction with no winner (the auctioneer took it back).
  std::optional<Assignment> current_task() const;
  bool busy() const { return current_task().has_value(); }

  std::int64_t received() const;
  std::int64_t sent() const;
  /// Messages dropped by validation, total and by reason ("decode", "nan", "count", ...).
  const DropCounter& dropped() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iq::auction

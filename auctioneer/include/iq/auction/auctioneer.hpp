#pragma once
/// @file
/// The auctioneer process of Zhang 2012, Algorithm 11 (Sec. 6.2), without the transport: it
/// consumes bids and task status, and emits announcements, assignments and IMS plans through an
/// AuctionOutput (the `auctioneer` tool binds it to LCM; tests can bind it to anything).
///
/// Rounds. When no round is open and some tasks are ready, a round opens: every ready task is
/// announced with one auction id (Easy Auction, or IMS Auction for a task due for it), and bids
/// carrying that id are collected for `bid_time_s`. At the deadline the coalition bids whose
/// robots are all free become an allocation instance (bid_allocation.hpp) solved by the
/// configured method; each winner is assigned (task_assign_t with its members) and its robots
/// are busy until the leader reports DONE, FAILED or RELEASED, so a robot and a coalition win at
/// most one task at a time. Every other task of the round gets a task_assign_t with winner "" and
/// is announced again after `retry_s` (sooner when robots are freed).
///
/// Dependencies (the tasks file) and IMS tasks are preconditions of a partial-order plan: a task
/// is announced only when all its preconditions are DONE (Sec. 6.1.2: scheduling is ignored).
///
/// IMS (Sec. 6.1.2). A task with no beneficial bid from any robot (no executable coalition, or
/// all expected costs >= reward) for `ims_after_s` goes to the IMS Auction phase. From the
/// information task requests received (protocol.hpp; also those sent in Easy rounds) the one with
/// the fewest entries wins (ties: smaller robot id); each entry becomes an IMS task
/// "<task>/imsN" announced in the Easy Auction phase, and an ims_plan_t (the IMS steps, then the
/// task after all of them) is published, again whenever a step is allocated. A task whose IMS
/// Auction gets no request returns to the Easy Auction phase and the clock restarts. IMS tasks
/// may get IMS tasks of their own, up to `max_ims_depth` levels.
///
/// Requests are alternatives: a robot may send several for one task in one round (Fig. 6.1: the
/// leader finds the follower, or the follower finds the leader). When the fewest entries of a
/// request is one, every single-entry request becomes an alternative of one IMS task (its
/// announcement's `missing` lists them; whoever can make one of them available bids); otherwise
/// the request with the fewest entries gives one IMS task per entry.
///
/// Bounded: a task whose IMS auctions got no request `max_empty_ims_auctions` times, that
/// nobody won in `max_unserved_rounds` rounds, or that failed `max_failures` times ends
/// "unallocatable" with the reason in the summary; so do the tasks waiting on it.

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "iq/auction/bid_allocation.hpp"
#include "iq/auction/journal.hpp"
#include "iq/auction/protocol.hpp"
#include "iq/auction/task_file.hpp"

namespace iq::auction {

/// Where the auctioneer's messages go.
class AuctionOutput {
 public:
  virtual ~AuctionOutput() = default;
  virtual void Announce(const iq_lcm::task_announce_t& m) = 0;
  virtual void Assign(const iq_lcm::task_assign_t& m) = 0;
  virtual void Plan(const iq_lcm::ims_plan_t& m) = 0;
};

struct AuctioneerOptions {
  BidAllocationOptions allocation{};  ///< method (RCA by default), CBC time limit, tie seed
  double bid_time_s{1.0};    ///< how long a round collects bids
  double retry_s{2.0};       ///< delay before a task nobody won is announced again
  double ims_after_s{3.0};   ///< time without an executable coalition before IMS; <= 0: never
  int max_ims_depth{2};      ///< levels of IMS tasks (an IMS task of an IMS task is level 2)
  int max_bids_per_task{1000};  ///< more bids in one round are dropped ("flood")
  /// A task whose IMS auctions got no information task request this many times (no IMS can
  /// help) ends unallocatable, with the reason; 0: never.
  int max_empty_ims_auctions{2};
  /// A task nobody won in this many rounds in a row ends unallocatable; 0: never.
  int max_unserved_rounds{30};
  /// A task reported FAILED this many times ends unallocatable; 0: never.
  int max_failures{3};
  /// An assignment whose winner has not reported STARTED is sent again this often (it may have
  /// been lost; a robot ignores an assignment it has already taken), at most max_assign_resends
  /// times; <= 0: never.
  double assign_resend_s{1.0};
  int max_assign_resends{10};
};

/// Algorithm 11. Not thread-safe; times are seconds on one monotonic clock.
class Auctioneer {
 public:
  /// `tasks` as LoadTasks returns them (ids unique, dependencies known and acyclic). `start_s`
  /// is the time origin of the summary. `output` must outlive the auctioneer.
  Auctioneer(std::vector<TaskSpec> tasks, AuctioneerOptions options, AuctionOutput& output,
             double start_s);
  ~Auctioneer();

  /// Closes the open round at its deadline, then opens a round if tasks are ready. Call it at
  /// NextEventTime() or sooner. O(round bids + allocation) when a round closes, O(|T|) otherwise.
  void Step(double now_s);
  /// When Step next has something to do (+infinity when nothing is scheduled).
  double NextEventTime() const;

  /// A raw IQ_BID / IQ_TASK_STATUS payload: decoded, validated, dropped and counted if bad.
  void HandleBid(const void* data, std::size_t size, double now_s);
  void HandleStatus(const void* data, std::size_t size, double now_s);
  void HandleHeartbeat(const void* data, std::size_t size, double now_s);
  /// Decoded messages (validated here as well).
  void OnBid(const iq_lcm::bid_t& bid, double now_s);
  void OnStatus(const iq_lcm::task_status_t& status, double now_s);
  /// A robot's heartbeat (IQ_HEARTBEAT). Only its incarnation is used (issue 15, item 5): a
  /// larger one than the robot's last is a restart, and its new run knows nothing of the tasks
  /// of the dead one. A task it won and had not ended is taken back and announced again at once
  /// (it may win it again); a task_assign_t of the old auction with no winner frees the other
  /// members. A task it is a member of (not the winner) is assigned again to the same coalition
  /// once, so that its new run knows it is busy; the winner's coalition replaces it (Alg. 6).
  /// The first heartbeat of each incarnation is a journal record; later ones change nothing.
  void OnHeartbeat(const iq_lcm::heartbeat_t& heartbeat, double now_s);

  /// The journal (issue 15, item 4; journal.hpp, docs/auction_journal.md). Every state change
  /// is one record: a Step that announced, closed a round (assignments, IMS plans) or re-sent
  /// an assignment ("step"), a bid or information task request that was kept ("bid"), a task
  /// status that was accepted ("status"), a restart ("resume"); the first record ("header")
  /// holds the time origin, the task ids and the options. A record is appended (durably) before
  /// the messages of its change go out, so a robot never acts on a message the journal lacks.
  /// The auctioneer is deterministic given its inputs and their times: replaying the records
  /// calls the same code with the same times and rebuilds the same state (message counters of
  /// dropped messages excepted).
  struct ReplayReport {
    int records{0};        ///< records replayed (the header included)
    int mismatches{0};     ///< records whose replay did not do what they recorded (0 expected)
    std::string first_mismatch;
    double last_t{-1.0};   ///< time of the last record (-1: header only)
  };
  /// Rebuilds the state from `records` (ReadJournal's good records), sending nothing. Only on a
  /// fresh auctioneer (before Step and messages), else std::logic_error. Throws
  /// std::runtime_error naming the record for a first record that is not a header, a header
  /// written for other tasks or options, or a malformed record.
  ReplayReport Replay(const std::vector<nlohmann::json>& records);
  /// From now on every state change is appended to `journal` (null: none; it must outlive the
  /// auctioneer). A fresh journal gets its header; after a Replay this is a restart: a "resume"
  /// record (with `note`, e.g. the journal problem found), and every assignment not yet DONE is
  /// sent again (its winner may have reported while the auctioneer was down).
  void AttachJournal(JournalSink* journal, double now_s, const std::string& note = "");
  /// "resume" records so far (replayed ones included).
  int restarts() const;

  /// Every task (IMS tasks included) is DONE.
  bool AllDone() const;
  /// Every task is DONE or unallocatable (nothing more will happen).
  bool Finished() const;
  /// Per task: outcome, winner, members, utility, times (seconds since start_s), announcements;
  /// the IMS plans, the rounds, the message counters.
  nlohmann::json Summary(double now_s) const;

  const DropCounter& dropped() const;
  std::int64_t received() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iq::auction

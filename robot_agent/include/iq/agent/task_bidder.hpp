#pragma once
/// @file
/// The robot side of task allocation with executable coalitions (Zhang 2012, Alg. 12, Sec. 6.1):
/// for each announced task this robot could lead, search (Alg. 2) for the cheapest executable
/// coalition without setting it up, bid it with its coalition quality (the auctioneer's expected
/// cost is cost / F(quality, task type)), set it up if the robot wins, or answer the IMS auction
/// with the information it is missing when no coalition is executable (Sec. 6.1.2).
///
/// IMS reasoning (Sec. 6.1.2, Fig. 6.1). With no executable coalition, the robot asks its agent
/// for every potential solution that lacks exactly one instance an IMS can make available
/// (CoalitionAgent::MissingAlternatives; find-entity makes F_R(a, b) available: b turns until a
/// is in view): for a follower R1 that knows F_G(R2) from a leader R2 those are F_R(R2, R1) (R1
/// runs find-entity for R2) and F_R(R1, R2) (R2 runs it for R1, and sends it). Each becomes a
/// separate information task request (alternatives); with several unsolved parts, one request
/// with the cheapest alternative of each (all are needed). A robot that has no such alternative
/// sends no request: no IMS can help.
///
/// IMS tasks. An announcement with `parent_task_id` and `missing` entries is an IMS task; a
/// robot that has the IMS class bids for it when it can make one of the entries available
/// itself (F_R(a, self): it is the observer). The bid's cost is the IMS's own (MS + its EPS) plus
/// a CS when the information is for another robot (the parent task's target), and its quality
/// the chance of finding the entity (1 when the entity is heard from, i.e. within communication
/// range, else `unheard_quality`): the auctioneer compares expected costs cost / F(q, type).
///
/// Plans (ims_plan_t). The bidder keeps the latest plan of every task; a task that has a plan
/// whose IMS steps are not all done is on hold (Sec. 6.1.2): its announcements in the IMS phase
/// are not answered again while it waits, and the robot's log says which step it waits on.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "iq/agent/coalition_agent.hpp"
#include "iq/auction/auction_client.hpp"

namespace iq::agent {

class TaskBidder {
 public:
  struct Config {
    /// What the MS of each class requires (a kernel of its MinIIS, Alg. 5 / Alg. 6).
    std::map<std::string, Iis> requirements;
    /// Search this long for an executable coalition before bidding or reporting what is missing
    /// (capped by the announcement's bid deadline).
    double decide_after_s{0.6};
    /// The IMS class a missing instance asks for (Sec. 6.1.2), e.g. "find-entity".
    std::string ims_class{"find-entity"};
    /// The clock the auctioneer closes its rounds by (seconds), for the guard that bids before
    /// 80 % of a round has passed on it; empty: this host's steady clock. A simulation whose
    /// auctioneer runs on the simulated clock passes that clock here.
    std::function<double()> auctioneer_clock;
    /// Which IMS class makes an information type available (Sec. 6.1.2): F_R through
    /// find-entity (the observer, the instance's second referent, turns until the first is in view).
    std::map<std::string, std::string> ims_for_type{{"F_R", "find-entity"}};
    /// The costs of an IMS bid: its MS and EPS (schema costs, Sec. 7.1.1), and a CS when the
    /// information it makes available is for another robot.
    double ims_cost{5.0};
    double cs_cost{2.0};
    /// Quality of an IMS bid for an entity this robot does not hear from (not known in range).
    double unheard_quality{0.5};
    /// At most this many alternatives are requested for one task.
    int max_alternatives{8};
    /// Alg. 12 sends information task requests in the IMS Auction phase; with true, also in the
    /// Easy Auction phase (the protocol allows it; the auctioneer may then skip the IMS phase).
    bool request_in_easy_phase{false};
  };

  /// Uses `agent` for the search and `client` for the auction; both must outlive the bidder.
  TaskBidder(CoalitionAgent& agent, auction::AuctionClient& client, Config config);

  /// Takes announcements and assignments from the client (its poll API) and advances the bid in
  /// progress. Call it in the robot's loop after client.Handle() and agent.Step().
  void Step(double now_s);

  /// Drops the announcements received so far unanswered (the robot is not ready to bid: they
  /// are announced again).
  void Discard();
  /// Reports the task this robot leads as finished (DONE) and stops its MS.
  void ReportDone(double now_s, const std::string& detail = "");
  /// Reports the task this robot leads as FAILED with the reason (it cannot execute it, or Alg. 7
  /// gave up) and stops its MS. The auctioneer counts the failure; the task is not done.
  void ReportFailed(double now_s, const std::string& reason);
  /// Gives the task this robot leads back (RELEASED): its coalition broke and no relaxation
  /// found another (Sec. 4.2); the auctioneer announces it again. Stops the MS.
  void Release(double now_s, const std::string& detail = "");
  int releases() const { return releases_; }
  /// Ends reported again because their assignment came again (the auctioneer missed them).
  int status_resends() const { return status_resends_; }

  /// The task this robot leads and executes, if any.
  const std::optional<auction::Assignment>& leading() const { return leading_; }
  /// The announcement of the task in leading() (its MS class, goal, type, reward), if any.
  const std::optional<auction::Announcement>& leading_announcement() const { return leading_announcement_; }
  int bids_sent() const { return bids_sent_; }
  int failures_reported() const { return failures_; }
  const std::string& robot_id() const { return agent_.config().robot_id; }
  int information_requests_sent() const { return info_requests_sent_; }
  /// The alternatives of the last information task requests (encoded entries), for logs/tests.
  const std::vector<std::string>& last_requests() const { return last_requests_; }
  int ims_bids_sent() const { return ims_bids_sent_; }
  /// The entities of the IMS task this robot leads (its find-entity targets), empty otherwise.
  const std::vector<std::string>& ims_entities() const { return ims_entities_; }
  /// The latest ims_plan_t of `task_id`, if one was received.
  const auction::ImsPlan* PlanFor(const std::string& task_id) const;
  /// The entities this robot would find for IMS announcement `a` (F_R(e, self) entries).
  std::vector<std::string> ImsEntities(const auction::Announcement& a) const;

 private:
  struct Pending {
    auction::Announcement announcement;
    double started_s{0.0};
    bool answered{false};
    double started_wall_s{0.0};  ///< on the auctioneer's clock
  };
  CoalitionAgent& agent_;
  auction::AuctionClient& client_;
  Config config_;
  std::optional<Pending> pending_;
  std::optional<auction::Assignment> leading_;
  std::optional<auction::Announcement> leading_announcement_;
  void AnswerWithoutCoalition(const auction::Announcement& a, double now_s);
  bool BidForIms(const auction::Announcement& a, double now_s);
  int bids_sent_{0};
  int info_requests_sent_{0};
  int ims_bids_sent_{0};
  std::vector<std::string> last_requests_;
  std::vector<std::string> ims_entities_;
  std::map<std::string, auction::ImsPlan> plans_;
  std::map<std::string, auction::Announcement> seen_;  ///< last announcement of every task
  int releases_{0};
  /// (task, auction id) -> the end this robot reported (status, detail): sent again when an
  /// assignment of it comes again.
  std::map<std::pair<std::string, int>, std::pair<int8_t, std::string>> ended_;
  int status_resends_{0};
  int failures_{0};
  double AuctioneerNow() const;
};

}  // namespace iq::agent

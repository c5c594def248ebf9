#pragma once
/// @file
/// The robot side of task allocation with executable coalitions (Zhang 2012, Alg. 12, Sec. 6.1):
/// for each announced task this robot could lead, search (Alg. 2) for the cheapest executable
/// coalition without setting it up, bid it with its coalition quality (the auctioneer's expected
/// cost is cost / F(quality, task type)), set it up if the robot wins, or answer the IMS auction
/// with the information it is missing when no coalition is executable (Sec. 6.1.2).

#include <functional>
#include <map>
#include <optional>
#include <string>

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

  /// The task this robot leads and executes, if any.
  const std::optional<auction::Assignment>& leading() const { return leading_; }
  /// The announcement of the task in leading() (its MS class, goal, type, reward), if any.
  const std::optional<auction::Announcement>& leading_announcement() const { return leading_announcement_; }
  int bids_sent() const { return bids_sent_; }
  int failures_reported() const { return failures_; }
  const std::string& robot_id() const { return agent_.config().robot_id; }
  int information_requests_sent() const { return info_requests_sent_; }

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
  int bids_sent_{0};
  int info_requests_sent_{0};
  int releases_{0};
  int failures_{0};
  double AuctioneerNow() const;
};

}  // namespace iq::agent

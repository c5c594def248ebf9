#include "iq/agent/task_bidder.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

namespace iq::agent {

double TaskBidder::AuctioneerNow() const {
  if (config_.auctioneer_clock) return config_.auctioneer_clock();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

TaskBidder::TaskBidder(CoalitionAgent& agent, auction::AuctionClient& client, Config config)
    : agent_(agent), client_(client), config_(std::move(config)) {}

void TaskBidder::Step(double now_s) {
  const std::string& self = agent_.config().robot_id;
  for (const auto& a : client_.TakeAnnouncements()) {
    // Alg. 12: a robot that executes a task (or searches for one) ignores auctions.
    if (leading_ || pending_ || client_.busy()) continue;
    if (!a.target.empty() && a.target != self) continue;  // the task is someone else's to lead
    auto req = config_.requirements.find(a.ms_class);
    if (req == config_.requirements.end()) continue;  // no MS of that class here
    agent_.SetAPrioriValue(ParseInstance("F_G(goal)"), {a.goal_x, a.goal_y, 0.0});
    agent_.Evaluate(a.ms_class, req->second, now_s, a.task_id);
    pending_ = Pending{a, now_s, false, AuctioneerNow()};
  }
  if (pending_ && !pending_->answered) {
    const auto& a = pending_->announcement;
    const double limit = a.bid_deadline_s > 0 ? std::min(config_.decide_after_s, 0.8 * a.bid_deadline_s)
                                              : config_.decide_after_s;
    // The auctioneer closes its round by its own (wall) clock; the robot's clock may run slower
    // (a simulation behind real time), so the bid also goes out before 80 % of the round has
    // passed on the wall clock.
    const double wall = AuctioneerNow() - pending_->started_wall_s;
    if (now_s - pending_->started_s >= limit || (a.bid_deadline_s > 0 && wall >= 0.8 * a.bid_deadline_s)) {
      pending_->answered = true;
      if (auto c = agent_.Candidate()) {
        std::vector<std::string> members(c->members.begin(), c->members.end());
        if (a.phase == auction::Phase::kEasy && client_.Bid(a, members, c->cost, c->quality)) ++bids_sent_;
      } else {
        // No executable coalition: say what information is missing (Sec. 6.1.2).
        // Only what no executable solution yields and the robot does not have itself (its a-priori
        // F_G(goal), its own sensing): not the whole requirement.
        std::vector<auction::MissingInfo> missing;
        for (const auto& x : agent_.Unsatisfied(now_s)) {
          std::string text = agent_.ToNetwork(x).ToString();  // network naming, no spaces on the wire
          text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
          missing.push_back({config_.ims_class, text});
        }
        if (!missing.empty() && client_.RequestInformation(a, missing)) ++info_requests_sent_;
        agent_.Stop(now_s);
        pending_.reset();
      }
    }
  }
  for (const auto& w : client_.TakeAssignments()) {
    if (!pending_ || w.task_id != pending_->announcement.task_id) continue;
    if (w.i_lead) {
      agent_.Commit(now_s);
      leading_ = w;
      leading_announcement_ = pending_->announcement;
    } else {
      agent_.Stop(now_s);  // lost the auction: drop the search
    }
    pending_.reset();
  }
}

void TaskBidder::ReportDone(double now_s, const std::string& detail) {
  if (!leading_) return;
  client_.ReportStatus(leading_->task_id, iq_lcm::task_status_t::DONE, 0.0, detail);
  agent_.Stop(now_s);
  agent_.SetStatus("done");
  leading_.reset();
  leading_announcement_.reset();
}

void TaskBidder::Discard() { client_.TakeAnnouncements(); }

void TaskBidder::ReportFailed(double now_s, const std::string& reason) {
  if (!leading_) return;
  client_.ReportStatus(leading_->task_id, iq_lcm::task_status_t::FAILED, 0.0, reason);
  agent_.Stop(now_s);
  agent_.SetStatus("");
  leading_.reset();
  leading_announcement_.reset();
  ++failures_;
}

void TaskBidder::Release(double now_s, const std::string& detail) {
  if (!leading_) return;
  client_.ReportStatus(leading_->task_id, iq_lcm::task_status_t::RELEASED, 0.0, detail);
  agent_.Stop(now_s);
  leading_.reset();
  leading_announcement_.reset();
  ++releases_;
}

}  // namespace iq::agent

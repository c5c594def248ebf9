#include "iq/agent/task_bidder.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <vector>

namespace iq::agent {

double TaskBidder::AuctioneerNow() const {
  if (config_.auctioneer_clock) return config_.auctioneer_clock();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

TaskBidder::TaskBidder(CoalitionAgent& agent, auction::AuctionClient& client, Config config)
    : agent_(agent), client_(client), config_(std::move(config)) {}

const auction::ImsPlan* TaskBidder::PlanFor(const std::string& task_id) const {
  const auto it = plans_.find(task_id);
  return it == plans_.end() ? nullptr : &it->second;
}

std::vector<std::string> TaskBidder::ImsEntities(const auction::Announcement& a) const {
  std::vector<std::string> out;
  const std::string& self = agent_.config().robot_id;
  for (const auto& m : a.missing) {
    if (m.ims_class != a.ms_class) continue;
    InformationInstance x;
    try {
      x = ParseInstance(m.information);
    } catch (const std::exception&) {
      continue;  // not an instance this robot can read
    }
    // find-entity makes F_R(e, observer) available: only the observer can execute it.
    if (x.type != "F_R" || x.referents.size() != 2 || !x.referents[0].instantiated || !x.referents[1].instantiated) continue;
    if (x.referents[1].name != self || x.referents[0].name == self) continue;
    if (std::find(out.begin(), out.end(), x.referents[0].name) == out.end()) out.push_back(x.referents[0].name);
  }
  return out;
}

bool TaskBidder::BidForIms(const auction::Announcement& a, double now_s) {
  const std::vector<std::string> entities = ImsEntities(a);
  if (entities.empty()) return false;  // none of its entries is for this robot to make available
  // For whom: the parent task's target (its follower) uses the information; another robot's use
  // needs a CS to send it (Fig. 6.1: the leader finding the follower sends F_R(R1, R2)).
  const std::string& self = agent_.config().robot_id;
  std::string user;
  if (const auto it = seen_.find(a.parent_task_id); it != seen_.end()) user = it->second.target;
  double cost = config_.ims_cost + (!user.empty() && user != self ? config_.cs_cost : 0.0);
  // The chance of finding one: an entity heard from recently is within communication range.
  double quality = config_.unheard_quality;
  for (const auto& e : entities) {
    if (const auto hb = agent_.LastHeartbeat(e); hb && now_s - hb->utime_us * 1e-6 <= 5.0 * agent_.config().heartbeat_period_s + 1.0)
      quality = 1.0;
  }
  if (!client_.Bid(a, {self}, cost, quality)) return false;
  ++bids_sent_;
  ++ims_bids_sent_;
  return true;
}

void TaskBidder::AnswerWithoutCoalition(const auction::Announcement& a, double now_s) {
  // No executable coalition: the alternative ways to complete one (Sec. 6.1.2, Fig. 6.1), each a
  // separate information task request; only what an IMS can make available, in network naming
  // without spaces (the wire's entries have none).
  std::set<std::string> types;
  for (const auto& [type, cls] : config_.ims_for_type) types.insert(type);
  const auto parts = agent_.MissingAlternatives(now_s, types);
  const auto entry = [&](const MissingAlternative& x) {
    std::string text = x.missing.ToString();
    text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
    return auction::MissingInfo{config_.ims_for_type.at(x.missing.type), text};
  };
  std::vector<std::vector<auction::MissingInfo>> requests;
  bool every_part = !parts.empty();
  for (const auto& p : parts) every_part = every_part && !p.empty();
  if (every_part && parts.size() == 1) {
    for (const auto& x : parts[0]) {
      if (static_cast<int>(requests.size()) >= config_.max_alternatives) break;
      requests.push_back({entry(x)});
    }
  } else if (every_part) {
    std::vector<auction::MissingInfo> all;
    for (const auto& p : parts) all.push_back(entry(p.front()));
    requests.push_back(std::move(all));
  }
  last_requests_.clear();
  for (const auto& r : requests) {
    if (!client_.RequestInformation(a, r)) continue;
    ++info_requests_sent_;
    std::string text;
    for (const auto& e : r) text += (text.empty() ? "" : " & ") + e.Encode();
    last_requests_.push_back(text);
  }
}

void TaskBidder::Step(double now_s) {
  const std::string& self = agent_.config().robot_id;
  for (auto& p : client_.TakePlans()) plans_[p.task_id] = std::move(p);
  for (const auto& a : client_.TakeAnnouncements()) {
    seen_[a.task_id] = a;
    // A new round of the task this robot bid for: the round it bid in is over, and its outcome
    // was lost (under message loss); waiting for it would ignore every auction from now on.
    if (pending_ && pending_->answered && a.task_id == pending_->announcement.task_id &&
        a.auction_id != pending_->announcement.auction_id) {
      agent_.Stop(now_s);
      pending_.reset();
    }
    // Alg. 12: a robot that executes a task (or searches for one) ignores auctions.
    if (leading_ || pending_ || client_.busy()) continue;
    if (!a.target.empty() && a.target != self) continue;  // the task is someone else's to lead
    auto req = config_.requirements.find(a.ms_class);
    if (req == config_.requirements.end()) continue;  // no MS of that class here
    const bool ims_task = !a.parent_task_id.empty() && !a.missing.empty() && a.phase == auction::Phase::kEasy;
    if (ims_task) {
      // An IMS task: bid if one of its alternatives is this robot's to make available.
      if (BidForIms(a, now_s)) pending_ = Pending{a, now_s, true, AuctioneerNow()};
      continue;
    }
    // A task on hold for its IMS steps (its plan's steps are not all allocated and done) is not
    // asked about again in the IMS phase: the auctioneer already has its requests.
    if (a.phase == auction::Phase::kIms) {
      if (const auto* plan = PlanFor(a.task_id); plan && plan->steps.size() > 1 && plan->steps.back().robot.empty()) {
        bool all_assigned = true;
        for (size_t i = 0; i + 1 < plan->steps.size(); ++i) all_assigned = all_assigned && !plan->steps[i].robot.empty();
        if (!all_assigned) continue;
      }
    }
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
        if (a.phase == auction::Phase::kIms || config_.request_in_easy_phase) AnswerWithoutCoalition(a, now_s);
        agent_.Stop(now_s);
        pending_.reset();
      }
    }
  }
  for (const auto& w : client_.TakeAssignments()) {
    // An assignment of a task this robot already ended: the auctioneer did not hear the end (it
    // was down, or the message was lost; a restarted auctioneer re-sends every open assignment).
    if (w.i_lead) {
      if (const auto it = ended_.find({w.task_id, w.auction_id}); it != ended_.end()) {
        client_.ReportStatus(w.task_id, it->second.first, 0.0, it->second.second);
        ++status_resends_;
        continue;
      }
    }
    // The outcome of this round's announcement only: the previous round's "nobody won" for the
    // same task may come in the same step as its next announcement (the IMS Auction follows at once).
    if (!pending_ || w.task_id != pending_->announcement.task_id || w.auction_id != pending_->announcement.auction_id)
      continue;
    const bool ims_task = !pending_->announcement.parent_task_id.empty() && !pending_->announcement.missing.empty();
    if (w.i_lead) {
      if (!ims_task) agent_.Commit(now_s);
      leading_ = w;
      leading_announcement_ = pending_->announcement;
      ims_entities_ = ims_task ? ImsEntities(pending_->announcement) : std::vector<std::string>{};
    } else if (!ims_task) {
      agent_.Stop(now_s);  // lost the auction: drop the search
    }
    pending_.reset();
  }
}

void TaskBidder::ReportDone(double now_s, const std::string& detail) {
  if (!leading_) return;
  client_.ReportStatus(leading_->task_id, iq_lcm::task_status_t::DONE, 0.0, detail);
  ended_[{leading_->task_id, leading_->auction_id}] = {iq_lcm::task_status_t::DONE, detail};
  agent_.Stop(now_s);
  agent_.SetStatus("done");
  leading_.reset();
  leading_announcement_.reset();
}

void TaskBidder::Discard() { client_.TakeAnnouncements(); }

void TaskBidder::ReportFailed(double now_s, const std::string& reason) {
  if (!leading_) return;
  client_.ReportStatus(leading_->task_id, iq_lcm::task_status_t::FAILED, 0.0, reason);
  ended_[{leading_->task_id, leading_->auction_id}] = {iq_lcm::task_status_t::FAILED, reason};
  agent_.Stop(now_s);
  agent_.SetStatus("");
  leading_.reset();
  leading_announcement_.reset();
  ++failures_;
}

void TaskBidder::Release(double now_s, const std::string& detail) {
  if (!leading_) return;
  client_.ReportStatus(leading_->task_id, iq_lcm::task_status_t::RELEASED, 0.0, detail);
  ended_[{leading_->task_id, leading_->auction_id}] = {iq_lcm::task_status_t::RELEASED, detail};
  agent_.Stop(now_s);
  leading_.reset();
  leading_announcement_.reset();
  ++releases_;
}

}  // namespace iq::agent

#include "iq/auction/auctioneer.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

namespace iq::auction {

namespace {

enum class State { kBlocked, kReady, kAnnounced, kAssigned, kDone, kUnallocatable };

const char* StateName(State s) {
  switch (s) {
    case State::kBlocked: return "blocked";
    case State::kReady: return "unassigned";
    case State::kAnnounced: return "announced";
    case State::kAssigned: return "assigned";
    case State::kDone: return "done";
    case State::kUnallocatable: return "unallocatable";
  }
  return "?";
}

std::int64_t NowMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

/// An information task request (Sec. 6.1.2).
/// A robot may send several for one task in one round: they are alternatives.
struct Request {
  std::string robot;
  int auction_id{0};
  std::vector<MissingInfo> missing;  ///< all needed (a conjunction)
};

struct Task {
  TaskSpec spec;
  std::string parent;                 ///< IMS task: the task it serves
  std::vector<MissingInfo> provides;  ///< IMS task: what it makes available
  int depth{0};                       ///< 0 for tasks of the file
  State state{State::kReady};
  bool next_ims{false};               ///< the next announcement is an IMS Auction
  double ready_at{-kInf};
  std::vector<int> preconditions;     ///< dependencies and IMS tasks (indices)

  // The open round.
  int auction_id{-1};
  bool round_ims{false};
  std::vector<CandidateBid> bids;
  std::vector<Request> requests;      ///< kept across rounds until a plan or a coalition
  double no_coalition_since{-1.0};

  // Outcome.
  std::string winner;
  std::vector<std::string> members;
  double utility{0.0};
  double expected_cost{0.0};
  double first_announced{-1.0}, assigned_at{-1.0}, started_at{-1.0}, done_at{-1.0};
  int announcements{0}, ims_auctions{0}, failures{0}, plans{0};
  int unserved_rounds{0};             ///< rounds without a winner since the last assignment
  double assign_sent_at{-1.0};        ///< when the assignment was last sent
  int assign_resends{0};              ///< sent again for want of a STARTED
  int empty_ims_auctions{0};          ///< IMS auctions that got no information task request
  std::string reason;                 ///< why the task is unallocatable
  std::vector<int> ims_tasks;
  nlohmann::json history = nlohmann::json::array();
};

/// The messages of one state change, held until its journal record is durable (write-ahead:
/// a message a robot acts on is never one the journal lacks).
class BufferedOutput : public AuctionOutput {
 public:
  void Announce(const iq_lcm::task_announce_t& m) override {
    announces_.push_back({order_.size(), m});
    order_.push_back('a');
    digest_.push_back("announce " + m.task_id + " #" + std::to_string(m.auction_id) + (m.ims ? " ims" : ""));
  }
  void Assign(const iq_lcm::task_assign_t& m) override {
    assigns_.push_back({order_.size(), m});
    order_.push_back('w');
    digest_.push_back("assign " + m.task_id + " #" + std::to_string(m.auction_id) + " " + m.winner);
  }
  void Plan(const iq_lcm::ims_plan_t& m) override {
    plans_.push_back({order_.size(), m});
    order_.push_back('p');
    digest_.push_back("plan " + m.task_id);
  }
  /// One line per message, e.g. "assign t_r1 #4 r1": what the record caused, checked on replay.
  const std::vector<std::string>& digest() const { return digest_; }
  bool empty() const { return order_.empty(); }
  void FlushTo(AuctionOutput& out) {
    std::size_t a = 0, w = 0, p = 0;
    for (const char c : order_) {
      if (c == 'a') out.Announce(announces_[a++].second);
      else if (c == 'w') out.Assign(assigns_[w++].second);
      else out.Plan(plans_[p++].second);
    }
    Clear();
  }
  void Clear() {
    order_.clear();
    announces_.clear();
    assigns_.clear();
    plans_.clear();
    digest_.clear();
  }

 private:
  std::vector<char> order_;
  std::vector<std::pair<std::size_t, iq_lcm::task_announce_t>> announces_;
  std::vector<std::pair<std::size_t, iq_lcm::task_assign_t>> assigns_;
  std::vector<std::pair<std::size_t, iq_lcm::ims_plan_t>> plans_;
  std::vector<std::string> digest_;
};

nlohmann::json OptionsJson(const AuctioneerOptions& o) {
  return {{"method", o.allocation.optimum ? std::string("opt") : std::string(alloc::MethodName(o.allocation.method))},
          {"optimum_time_limit_s", o.allocation.optimum_time_limit_s},
          {"seed", o.allocation.seed},
          {"bid_time_s", o.bid_time_s},
          {"retry_s", o.retry_s},
          {"ims_after_s", o.ims_after_s},
          {"max_ims_depth", o.max_ims_depth},
          {"max_bids_per_task", o.max_bids_per_task},
          {"max_empty_ims_auctions", o.max_empty_ims_auctions},
          {"max_unserved_rounds", o.max_unserved_rounds},
          {"max_failures", o.max_failures},
          {"assign_resend_s", o.assign_resend_s},
          {"max_assign_resends", o.max_assign_resends}};
}

nlohmann::json BidJson(const iq_lcm::bid_t& b) {
  return {{"utime", b.utime}, {"auction_id", b.auction_id}, {"task_id", b.task_id}, {"robot", b.robot},
          {"members", b.members}, {"cost", b.cost}, {"quality", b.quality}, {"expected_cost", b.expected_cost},
          {"reward", b.reward}, {"missing", b.missing}};
}

iq_lcm::bid_t BidFromJson(const nlohmann::json& j) {
  iq_lcm::bid_t b{};
  b.utime = j.at("utime").get<std::int64_t>();
  b.auction_id = j.at("auction_id").get<std::int32_t>();
  b.task_id = j.at("task_id").get<std::string>();
  b.robot = j.at("robot").get<std::string>();
  b.members = j.at("members").get<std::vector<std::string>>();
  b.cost = j.at("cost").get<double>();
  b.quality = j.at("quality").get<double>();
  b.expected_cost = j.at("expected_cost").get<double>();
  b.reward = j.at("reward").get<double>();
  b.missing = j.at("missing").get<std::vector<std::string>>();
  FixCounts(b);
  return b;
}

nlohmann::json StatusJson(const iq_lcm::task_status_t& s) {
  return {{"utime", s.utime}, {"task_id", s.task_id}, {"robot", s.robot}, {"status", s.status},
          {"progress", s.progress}, {"detail", s.detail}};
}

iq_lcm::task_status_t StatusFromJson(const nlohmann::json& j) {
  iq_lcm::task_status_t s{};
  s.utime = j.at("utime").get<std::int64_t>();
  s.task_id = j.at("task_id").get<std::string>();
  s.robot = j.at("robot").get<std::string>();
  s.status = j.at("status").get<std::int8_t>();
  s.progress = j.at("progress").get<double>();
  s.detail = j.at("detail").get<std::string>();
  return s;
}

struct RoundLog {
  int id{0};
  double opened{0.0};
  std::vector<std::string> tasks;
  int bids{0};
  int busy_bids{0};
  nlohmann::json allocation;
};

}  // namespace

struct Auctioneer::Impl {
  Impl(AuctioneerOptions o, AuctionOutput& out, double start) : options(o), real_output(out), start_s(start) {}

  AuctioneerOptions options;
  AuctionOutput& real_output;
  BufferedOutput output;      ///< the messages of the change under way (Commit sends them)
  JournalSink* journal{nullptr};
  bool replaying{false};
  bool header_seen{false};    ///< a journal's header was replayed (this is a restart)
  int restarts{0};
  double start_s;
  std::vector<Task> tasks;
  std::map<std::string, int> index;
  std::map<std::string, int> busy;  ///< robot -> task it works on
  int next_auction_id{0};
  bool round_open{false};
  double round_deadline{0.0};
  std::vector<int> round_tasks;
  std::vector<RoundLog> rounds;
  std::vector<nlohmann::json> plans;
  DropCounter dropped;
  std::int64_t received{0};
  std::int64_t busy_bids{0};
  std::map<std::string, std::int64_t> incarnations;  ///< robot -> the incarnation last heard
  int winner_restarts{0};
  int member_restarts{0};

  double Rel(double t) const { return t < 0 ? -1.0 : t - start_s; }
  nlohmann::json Time(double t) const { return t < 0 ? nlohmann::json(nullptr) : nlohmann::json(t - start_s); }

  void Event(Task& t, double now, const std::string& what, nlohmann::json extra = {}) {
    nlohmann::json e = {{"t", now - start_s}, {"event", what}};
    if (!extra.is_null()) e.update(extra);
    t.history.push_back(std::move(e));
  }

  void Announce(Task& t, double now) {
    iq_lcm::task_announce_t m{};
    m.utime = NowMicros();
    m.auction_id = t.auction_id;
    m.task_id = t.spec.id;
    m.task_type = t.spec.type;
    m.ms_class = t.spec.ms_class;
    m.reward = t.spec.reward;
    m.goal_x = t.spec.goal_x;
    m.goal_y = t.spec.goal_y;
    m.target = t.spec.target;
    m.bid_deadline_s = options.bid_time_s;
    m.ims = t.round_ims;
    m.parent_task_id = t.parent;
    if (t.round_ims) {
      for (const auto& r : t.requests) {
        for (const auto& e : r.missing) {
          if (std::find(m.missing.begin(), m.missing.end(), e.Encode()) == m.missing.end()) m.missing.push_back(e.Encode());
        }
      }
    } else {
      // An IMS task: the alternatives, any one of which makes the parent's information available.
      for (const auto& e : t.provides) m.missing.push_back(e.Encode());
    }
    if (m.missing.size() > static_cast<std::size_t>(kMaxMissing)) m.missing.resize(kMaxMissing);
    FixCounts(m);
    output.Announce(m);
    if (t.first_announced < 0) t.first_announced = now;
    ++t.announcements;
    if (t.round_ims) ++t.ims_auctions;
    Event(t, now, t.round_ims ? "ims-auction" : "announce", {{"auction_id", t.auction_id}});
    spdlog::info("auction {}: announce {} '{}' ({}, reward {})", t.auction_id,
                 t.round_ims ? "for IMS requests" : "task", t.spec.id, t.spec.ms_class, t.spec.reward);
  }

  void OpenRound(double now) {
    round_tasks.clear();
    for (int i = 0; i < static_cast<int>(tasks.size()); ++i) {
      if (tasks[i].state == State::kReady && tasks[i].ready_at <= now) round_tasks.push_back(i);
    }
    if (round_tasks.empty()) return;
    round_open = true;
    round_deadline = now + options.bid_time_s;
    const int id = ++next_auction_id;
    RoundLog log;
    log.id = id;
    log.opened = now - start_s;
    for (const int i : round_tasks) {
      Task& t = tasks[i];
      t.state = State::kAnnounced;
      t.auction_id = id;
      t.round_ims = t.next_ims;
      t.bids.clear();
      Announce(t, now);
      log.tasks.push_back(t.spec.id);
    }
    rounds.push_back(std::move(log));
  }

  void PublishAssign(const Task& t) {
    iq_lcm::task_assign_t m{};
    m.utime = NowMicros();
    m.auction_id = t.auction_id;
    m.task_id = t.spec.id;
    m.winner = t.state == State::kAssigned ? t.winner : "";
    if (t.state == State::kAssigned) m.members = t.members;
    m.utility = t.state == State::kAssigned ? t.utility : 0.0;
    FixCounts(m);
    output.Assign(m);
  }

  /// The plan of `parent` as an ims_plan_t: IMS steps (robots filled in once allocated), then
  /// the task itself after all of them.
  void PublishPlan(int parent, double now) {
    const Task& p = tasks[parent];
    iq_lcm::ims_plan_t m{};
    m.utime = NowMicros();
    m.task_id = p.spec.id;
    iq_lcm::ims_step_t last{};
    last.step_id = p.spec.id;
    last.task_id = p.spec.id;
    last.robot = p.state == State::kAssigned || p.state == State::kDone ? p.winner : "";
    for (const int i : p.ims_tasks) {
      const Task& s = tasks[i];
      iq_lcm::ims_step_t step{};
      step.step_id = s.spec.id;
      step.task_id = s.spec.id;
      step.robot = s.state == State::kAssigned || s.state == State::kDone ? s.winner : "";
      m.steps.push_back(step);
      last.after.push_back(s.spec.id);
    }
    m.steps.push_back(last);
    FixCounts(m);
    output.Plan(m);
    nlohmann::json j = {{"t", now - start_s}, {"task", p.spec.id}, {"steps", nlohmann::json::array()}};
    for (const auto& s : m.steps) {
      j["steps"].push_back({{"step", s.step_id}, {"task", s.task_id}, {"robot", s.robot}, {"after", s.after}});
    }
    plans.push_back(std::move(j));
  }

  void Assign(int ti, const CandidateBid& bid, double now) {
    Task& t = tasks[ti];
    t.state = State::kAssigned;
    t.winner = bid.leader;
    t.members = bid.members;
    t.utility = bid.utility();
    t.expected_cost = bid.expected_cost;
    t.assigned_at = now;
    t.started_at = -1.0;
    t.assign_sent_at = now;
    t.assign_resends = 0;
    t.no_coalition_since = -1.0;
    t.requests.clear();
    t.unserved_rounds = 0;
    t.empty_ims_auctions = 0;
    for (const auto& r : bid.members) busy[r] = ti;
    PublishAssign(t);
    std::vector<std::string> bidders;  // every robot that bid for it in this round (Fig. 7.34 (c))
    for (const auto& b : t.bids)
      if (std::find(bidders.begin(), bidders.end(), b.leader) == bidders.end()) bidders.push_back(b.leader);
    Event(t, now, "assigned", {{"winner", t.winner}, {"members", t.members}, {"utility", t.utility}, {"bidders", bidders}});
    spdlog::info("auction {}: '{}' -> {} [{}], utility {:.3f} (reward {} - expected cost {:.3f})",
                 t.auction_id, t.spec.id, t.winner, Join(t.members), t.utility, t.spec.reward,
                 t.expected_cost);
    if (!t.parent.empty()) PublishPlan(index.at(t.parent), now);
  }

  /// Sec. 6.1.2: the information task requests become IMS tasks and a partial-order plan. The
  /// requests are alternatives (Fig. 6.1: the follower finding its leader, or the leader finding
  /// the follower). When some request needs one entry only, every such entry is an alternative of
  /// one IMS task: any robot that can make one of them available may bid for it, and the bids'
  /// expected costs decide who does (Fig. 7.34 (c): both the follower and the leader bid). Else
  /// the request with the fewest entries (ties: smaller robot id) wins, one IMS task per entry
  /// (all are needed).
  void CreateImsTasks(int ti, double now) {
    auto& reqs = tasks[ti].requests;
    const auto best = std::min_element(reqs.begin(), reqs.end(), [](const Request& a, const Request& b) {
      return a.missing.size() != b.missing.size() ? a.missing.size() < b.missing.size() : a.robot < b.robot;
    });
    std::vector<std::vector<MissingInfo>> groups;  // one IMS task per group; a group's entries are alternatives
    std::vector<std::string> requested_by;
    if (best->missing.size() == 1) {
      std::vector<MissingInfo> alternatives;
      std::vector<const Request*> sorted;
      for (const auto& r : reqs) sorted.push_back(&r);
      std::stable_sort(sorted.begin(), sorted.end(), [](const Request* a, const Request* b) { return a->robot < b->robot; });
      for (const Request* r : sorted) {
        if (r->missing.size() != 1) continue;
        if (std::find(alternatives.begin(), alternatives.end(), r->missing[0]) != alternatives.end()) continue;
        if (static_cast<int>(alternatives.size()) >= kMaxMissing) break;
        alternatives.push_back(r->missing[0]);
        if (std::find(requested_by.begin(), requested_by.end(), r->robot) == requested_by.end())
          requested_by.push_back(r->robot);
      }
      groups.push_back(std::move(alternatives));
    } else {
      for (const auto& e : best->missing) groups.push_back({e});
      requested_by.push_back(best->robot);
    }
    std::vector<std::string> ids;
    nlohmann::json alternatives_json = nlohmann::json::array();
    for (auto& g : groups) {
      Task s;
      const Task& p = tasks[ti];
      s.spec.id = p.spec.id + "/ims" + std::to_string(p.ims_tasks.size() + 1);
      s.spec.type = g.front().ims_class;
      s.spec.ms_class = g.front().ims_class;
      s.spec.reward = p.spec.ims_reward;
      s.spec.ims_reward = p.spec.ims_reward / 2.0;
      s.spec.goal_x = p.spec.goal_x;
      s.spec.goal_y = p.spec.goal_y;
      // Open to every robot that can provide the missing information, not only to the parent's
      // target (Fig. 7.34 (c): the follower and the leader bid).
      s.spec.target.clear();
      s.parent = p.spec.id;
      std::vector<std::string> texts;
      for (const auto& e : g) texts.push_back(e.Encode());
      alternatives_json.push_back(texts);
      s.provides = std::move(g);
      s.depth = p.depth + 1;
      s.state = State::kReady;
      s.ready_at = now;
      const int si = static_cast<int>(tasks.size());
      index[s.spec.id] = si;
      ids.push_back(s.spec.id);
      tasks.push_back(std::move(s));  // invalidates references into tasks
      tasks[ti].ims_tasks.push_back(si);
      tasks[ti].preconditions.push_back(si);
    }
    Task& t = tasks[ti];
    t.state = State::kBlocked;
    t.next_ims = false;
    t.requests.clear();
    t.no_coalition_since = -1.0;
    t.unserved_rounds = 0;
    t.empty_ims_auctions = 0;
    ++t.plans;
    Event(t, now, "ims-plan", {{"requested_by", requested_by}, {"ims_tasks", ids}, {"alternatives", alternatives_json}});
    spdlog::info("IMS: '{}' has no executable coalition; plan from the requests of {}: [{}] before it",
                 t.spec.id, Join(requested_by), Join(ids));
    PublishPlan(ti, now);
  }

  /// A task that cannot be served ends here, with the reason; so do the tasks that wait on it
  /// (their precondition can never be DONE). Its robots are not busy with it.
  void Unallocatable(int ti, double now, const std::string& reason) {
    Task& t = tasks[ti];
    if (t.state == State::kDone || t.state == State::kUnallocatable) return;
    t.state = State::kUnallocatable;
    t.reason = reason;
    t.winner.clear();
    t.members.clear();
    Free(ti);
    Event(t, now, "unallocatable", {{"reason", reason}});
    spdlog::warn("'{}' is unallocatable: {}", t.spec.id, reason);
    const std::string id = t.spec.id;
    for (int j = 0; j < static_cast<int>(tasks.size()); ++j) {
      if (tasks[j].state != State::kBlocked) continue;
      const auto& pre = tasks[j].preconditions;
      if (std::find(pre.begin(), pre.end(), ti) != pre.end()) {
        Unallocatable(j, now, "its precondition '" + id + "' is unallocatable (" + reason + ")");
      }
    }
  }

  void CloseRound(double now) {
    round_open = false;
    RoundLog& log = rounds.back();
    std::vector<CandidateBid> free_bids;
    std::vector<std::string> order;
    std::set<int> had_coalition;  // a beneficial bid, even from busy robots
    for (const int i : round_tasks) {
      order.push_back(tasks[i].spec.id);
      for (const auto& b : tasks[i].bids) {
        ++log.bids;
        const bool beneficial = b.utility() > 0.0;
        if (beneficial) had_coalition.insert(i);
        bool free = true;
        for (const auto& r : b.members) free = free && !busy.count(r);
        if (!free) {
          ++log.busy_bids;
          ++busy_bids;
          continue;
        }
        free_bids.push_back(b);
      }
    }
    const BidAllocationResult result = AllocateBids(free_bids, order, options.allocation);
    log.allocation = {{"method", result.method},
                      {"beneficial_bids", result.beneficial_bids},
                      {"robots", result.robots},
                      {"assignments", result.assignments},
                      {"total_utility", result.total_utility}};
    if (options.allocation.optimum) {
      log.allocation["proven_optimal"] = result.proven_optimal;
      log.allocation["bound"] = result.bound;
    }
    std::set<int> won;
    for (const int w : result.winners) {
      const int ti = index.at(free_bids[w].task_id);
      won.insert(ti);
      Assign(ti, free_bids[w], now);
    }
    for (const int i : round_tasks) {
      if (won.count(i)) continue;
      Task& t = tasks[i];
      t.state = State::kReady;
      t.winner.clear();
      t.members.clear();
      PublishAssign(t);
      const bool coalition = had_coalition.count(i) > 0;
      ++t.unserved_rounds;
      Event(t, now, "no-winner", {{"auction_id", t.auction_id}, {"bids", t.bids.size()},
                                  {"executable", coalition}, {"requests", t.requests.size()}});
      if (t.round_ims && t.requests.empty()) ++t.empty_ims_auctions;
      if (options.max_empty_ims_auctions > 0 && t.empty_ims_auctions >= options.max_empty_ims_auctions) {
        Unallocatable(i, now, "no executable coalition, and no information task request in " +
                                  std::to_string(t.empty_ims_auctions) + " IMS auctions (no IMS can help)");
        continue;
      }
      if (options.max_unserved_rounds > 0 && t.unserved_rounds >= options.max_unserved_rounds) {
        Unallocatable(i, now, "no winner in " + std::to_string(t.unserved_rounds) + " rounds (" +
                                  (coalition ? "executable coalitions, none allocated" : "no executable coalition") + ")");
        continue;
      }
      if (coalition) {
        t.no_coalition_since = -1.0;
      } else if (t.no_coalition_since < 0) {
        t.no_coalition_since = now - options.bid_time_s;  // since this round opened
      }
      t.ready_at = now + options.retry_s;
      t.next_ims = false;
      const bool ims_due = options.ims_after_s > 0 && !coalition && t.depth < options.max_ims_depth &&
                           now - t.no_coalition_since >= options.ims_after_s;
      if (ims_due && !t.requests.empty()) {
        CreateImsTasks(i, now);
        continue;
      }
      if (ims_due && !t.round_ims) {
        t.next_ims = true;  // the IMS Auction phase, right away
        t.ready_at = now;
      } else if (ims_due) {
        t.no_coalition_since = now;  // no request came: Easy Auction again, clock restarts
      }
      spdlog::info("auction {}: no winner for '{}' ({} bids{}); {} at +{:.2f} s", t.auction_id,
                   t.spec.id, t.bids.size(), coalition ? ", executable but not allocated" : "",
                   t.next_ims ? "IMS Auction" : "announced again", t.ready_at - start_s);
    }
  }

  /// A state change is complete: its record goes to the journal (durably), then its messages
  /// go out. Replaying, the messages are dropped (they went out before the crash).
  void Commit(nlohmann::json record) {
    if (replaying) {
      output.Clear();
      return;
    }
    if (journal) {
      record["out"] = output.digest();
      journal->Append(record);
    }
    output.FlushTo(real_output);
  }

  /// Step's work; what it changed ("close-round", "announce", "resend"), empty if nothing.
  nlohmann::json DoStep(double now_s);
  /// A bid or request that is kept (true), or dropped and counted (false).
  bool DoBid(const iq_lcm::bid_t& bid, double now_s);
  bool DoStatus(const iq_lcm::task_status_t& status, double now_s);
  /// A new incarnation of a robot (true: a record), and what its restart changes.
  bool DoHeartbeat(const std::string& robot, std::int64_t incarnation, double now_s);
  /// A restart: every assignment not yet DONE is sent again (its winner may have reported
  /// while the auctioneer was down; a robot that finished it reports its end again).
  void DoResume() {
    ++restarts;
    for (const auto& t : tasks)
      if (t.state == State::kAssigned) PublishAssign(t);
  }

  void Free(int ti) {
    for (auto it = busy.begin(); it != busy.end();) {
      it = it->second == ti ? busy.erase(it) : std::next(it);
    }
  }

  /// Task `ti` goes back to the auction: its robots are free and it is announced again now.
  void Reopen(int ti, double now) {
    Free(ti);
    Task& t = tasks[ti];
    t.state = State::kReady;
    t.ready_at = now;
    t.next_ims = false;
  }

  /// Freed robots and finished preconditions: blocked tasks whose preconditions are all DONE
  /// become ready, and tasks waiting to be announced again are announced now.
  void Wake(double now) {
    for (auto& t : tasks) {
      if (t.state == State::kBlocked) {
        bool all = true;
        for (const int p : t.preconditions) all = all && tasks[p].state == State::kDone;
        if (all) {
          t.state = State::kReady;
          t.ready_at = now;
          t.next_ims = false;
          Event(t, now, "preconditions-done");
        }
      } else if (t.state == State::kReady && t.ready_at > now) {
        t.ready_at = now;
      }
    }
  }
};

Auctioneer::Auctioneer(std::vector<TaskSpec> tasks, AuctioneerOptions options, AuctionOutput& output,
                       double start_s)
    : impl_(std::make_unique<Impl>(options, output, start_s)) {
  for (auto& s : tasks) {
    Task t;
    t.spec = std::move(s);
    impl_->index[t.spec.id] = static_cast<int>(impl_->tasks.size());
    impl_->tasks.push_back(std::move(t));
  }
  for (auto& t : impl_->tasks) {
    for (const auto& d : t.spec.dependencies) t.preconditions.push_back(impl_->index.at(d));
    t.state = t.preconditions.empty() ? State::kReady : State::kBlocked;
  }
}

Auctioneer::~Auctioneer() = default;

namespace {
bool AwaitsStart(const Task& t, const AuctioneerOptions& o) {
  return t.state == State::kAssigned && t.started_at < 0 && o.assign_resend_s > 0 &&
         t.assign_resends < o.max_assign_resends;
}
}  // namespace

nlohmann::json Auctioneer::Impl::DoStep(double now_s) {
  nlohmann::json changes = nlohmann::json::array();
  if (round_open && now_s >= round_deadline) {
    CloseRound(now_s);
    changes.push_back("close-round");
  }
  if (!round_open) {
    OpenRound(now_s);
    if (round_open) changes.push_back("announce");
  }
  bool resent = false;
  for (auto& t : tasks) {
    if (!AwaitsStart(t, options) || now_s < t.assign_sent_at + options.assign_resend_s) continue;
    PublishAssign(t);  // the winner has not said STARTED: the assignment may be lost
    t.assign_sent_at = now_s;
    ++t.assign_resends;
    resent = true;
    spdlog::debug("'{}': assignment to {} sent again ({})", t.spec.id, t.winner, t.assign_resends);
  }
  if (resent) changes.push_back("resend");
  return changes;
}

void Auctioneer::Step(double now_s) {
  const nlohmann::json changes = impl_->DoStep(now_s);
  if (!changes.empty()) impl_->Commit({{"k", "step"}, {"t", now_s}, {"changes", changes}});
}

double Auctioneer::NextEventTime() const {
  double next = impl_->round_open ? impl_->round_deadline : kInf;
  for (const auto& t : impl_->tasks) {
    if (!impl_->round_open && t.state == State::kReady) next = std::min(next, t.ready_at);
    if (AwaitsStart(t, impl_->options)) next = std::min(next, t.assign_sent_at + impl_->options.assign_resend_s);
  }
  return next;
}

namespace {
/// Decodes a raw payload into T and hands it to `on`; one that does not decode is counted as
/// received and dropped ("decode") on `channel`.
template <typename T, typename On>
void DecodeOrDrop(const void* data, std::size_t size, const char* channel, std::int64_t& received,
                  DropCounter& dropped, On on) {
  T m{};
  if (!SafeDecode(data, size, m)) {
    ++received;
    dropped.Drop(channel, "decode");
    return;
  }
  on(m);
}
}  // namespace

void Auctioneer::HandleBid(const void* data, std::size_t size, double now_s) {
  DecodeOrDrop<iq_lcm::bid_t>(data, size, kBidChannel, impl_->received, impl_->dropped,
                              [&](const iq_lcm::bid_t& m) { OnBid(m, now_s); });
}

void Auctioneer::HandleStatus(const void* data, std::size_t size, double now_s) {
  DecodeOrDrop<iq_lcm::task_status_t>(data, size, kStatusChannel, impl_->received, impl_->dropped,
                                      [&](const iq_lcm::task_status_t& m) { OnStatus(m, now_s); });
}

void Auctioneer::OnBid(const iq_lcm::bid_t& bid, double now_s) {
  if (impl_->DoBid(bid, now_s)) impl_->Commit({{"k", "bid"}, {"t", now_s}, {"bid", BidJson(bid)}});
}

bool Auctioneer::Impl::DoBid(const iq_lcm::bid_t& bid, double now_s) {
  Impl& a = *this;
  ++a.received;
  const std::string why = ValidateBid(bid);
  if (!why.empty()) {
    a.dropped.Drop(kBidChannel, why);
    spdlog::debug("dropped bid from '{}' for '{}': {}", bid.robot, bid.task_id, why);
    return false;
  }
  const auto it = a.index.find(bid.task_id);
  if (it == a.index.end()) { a.dropped.Drop(kBidChannel, "unknown task"); return false; }
  Task& t = a.tasks[it->second];
  if (t.state != State::kAnnounced || bid.auction_id != t.auction_id || now_s > a.round_deadline) {
    a.dropped.Drop(kBidChannel, "stale");
    return false;
  }
  if (std::fabs(bid.reward - t.spec.reward) > 1e-9 * (1.0 + t.spec.reward)) {
    a.dropped.Drop(kBidChannel, "reward");
    return false;
  }
  if (static_cast<int>(t.bids.size() + t.requests.size()) >= a.options.max_bids_per_task) {
    a.dropped.Drop(kBidChannel, "flood");
    return false;
  }
  if (bid.num_members == 0) {
    Request r;
    r.robot = bid.robot;
    r.auction_id = bid.auction_id;
    for (const auto& e : bid.missing) r.missing.push_back(*ParseMissingInfo(e));
    // A robot's requests of one round are alternatives; a newer round's replace the older ones.
    t.requests.erase(std::remove_if(t.requests.begin(), t.requests.end(),
                                    [&](const Request& x) { return x.robot == r.robot && x.auction_id != r.auction_id; }),
                     t.requests.end());
    const bool known = std::any_of(t.requests.begin(), t.requests.end(), [&](const Request& x) {
      return x.robot == r.robot && x.missing == r.missing;
    });
    if (!known) t.requests.push_back(std::move(r));
    spdlog::info("auction {}: information task request from {} for '{}'", t.auction_id, bid.robot, t.spec.id);
    return true;
  }
  CandidateBid c;
  c.task_id = bid.task_id;
  c.leader = bid.robot;
  c.members = bid.members;
  c.reward = t.spec.reward;
  c.expected_cost = bid.expected_cost;
  t.bids.push_back(std::move(c));
  spdlog::debug("auction {}: bid from {} for '{}' [{}], expected cost {:.3f}", t.auction_id,
                bid.robot, t.spec.id, Join(bid.members), bid.expected_cost);
  return true;
}

void Auctioneer::OnStatus(const iq_lcm::task_status_t& status, double now_s) {
  if (impl_->DoStatus(status, now_s)) impl_->Commit({{"k", "status"}, {"t", now_s}, {"status", StatusJson(status)}});
}

bool Auctioneer::Impl::DoStatus(const iq_lcm::task_status_t& status, double now_s) {
  Impl& a = *this;
  ++a.received;
  const std::string why = ValidateStatus(status);
  if (!why.empty()) { a.dropped.Drop(kStatusChannel, why); return false; }
  const auto it = a.index.find(status.task_id);
  if (it == a.index.end()) { a.dropped.Drop(kStatusChannel, "unknown task"); return false; }
  const int ti = it->second;
  Task& t = a.tasks[ti];
  if (t.state != State::kAssigned) { a.dropped.Drop(kStatusChannel, "not assigned"); return false; }
  if (status.robot != t.winner) { a.dropped.Drop(kStatusChannel, "not winner"); return false; }
  switch (status.status) {
    case iq_lcm::task_status_t::STARTED:
      if (t.started_at < 0) t.started_at = now_s;
      a.Event(t, now_s, "started");
      spdlog::info("'{}' started by {}", t.spec.id, t.winner);
      return true;
    case iq_lcm::task_status_t::DONE:
      t.state = State::kDone;
      t.done_at = now_s;
      a.Free(ti);
      a.Event(t, now_s, "done", {{"detail", status.detail}});
      spdlog::info("'{}' done by {} [{}]; robots free", t.spec.id, t.winner, Join(t.members));
      if (!t.parent.empty()) a.PublishPlan(a.index.at(t.parent), now_s);
      break;
    default:
      ++t.failures;
      a.Event(t, now_s, status.status == iq_lcm::task_status_t::FAILED ? "failed" : "released",
              {{"detail", status.detail}});
      spdlog::warn("'{}' {} by {} ({}); announced again", t.spec.id,
                   status.status == iq_lcm::task_status_t::FAILED ? "failed" : "released", t.winner,
                   status.detail);
      a.Reopen(ti, now_s);
      if (a.options.max_failures > 0 && t.failures >= a.options.max_failures) {
        a.Unallocatable(ti, now_s, "failed " + std::to_string(t.failures) + " times (last: " + status.detail + ")");
      }
      break;
  }
  a.Wake(now_s);
  return true;
}

void Auctioneer::HandleHeartbeat(const void* data, std::size_t size, double now_s) {
  DecodeOrDrop<iq_lcm::heartbeat_t>(data, size, kHeartbeatChannel, impl_->received, impl_->dropped,
                                    [&](const iq_lcm::heartbeat_t& m) { OnHeartbeat(m, now_s); });
}

void Auctioneer::OnHeartbeat(const iq_lcm::heartbeat_t& hb, double now_s) {
  ++impl_->received;
  const std::string why = ValidateHeartbeat(hb);
  if (!why.empty()) {
    impl_->dropped.Drop(kHeartbeatChannel, why);
    return;
  }
  if (impl_->DoHeartbeat(hb.robot, hb.incarnation, now_s))
    impl_->Commit({{"k", "heartbeat"}, {"t", now_s}, {"robot", hb.robot}, {"incarnation", hb.incarnation}});
}

bool Auctioneer::Impl::DoHeartbeat(const std::string& robot, std::int64_t incarnation, double now_s) {
  if (incarnation == 0) return false;  // not announced: a restart cannot be told
  const auto it = incarnations.find(robot);
  if (it != incarnations.end() && incarnation <= it->second) return false;  // the same run, or a stale beat
  const bool restart = it != incarnations.end();
  incarnations[robot] = incarnation;
  if (!restart) return true;
  for (int ti = 0; ti < static_cast<int>(tasks.size()); ++ti) {
    Task& t = tasks[ti];
    if (t.state != State::kAssigned) continue;
    if (t.winner == robot) {
      // Its new run neither executes the task nor will report its end: announced again. The
      // other members learn from the old auction's assignment with no winner that they are free.
      ++winner_restarts;
      Event(t, now_s, "winner-restarted", {{"winner", t.winner}, {"members", t.members}});
      spdlog::warn("'{}': its winner {} restarted; the task is taken back and announced again",
                   t.spec.id, t.winner);
      Reopen(ti, now_s);
      t.winner.clear();
      t.members.clear();
      t.started_at = -1.0;
      PublishAssign(t);
      Wake(now_s);
    } else if (std::find(t.members.begin(), t.members.end(), robot) != t.members.end()) {
      ++member_restarts;
      Event(t, now_s, "member-restarted", {{"member", robot}});
      spdlog::info("'{}': its member {} restarted; the assignment is sent again", t.spec.id, robot);
      PublishAssign(t);
    }
  }
  return true;
}

Auctioneer::ReplayReport Auctioneer::Replay(const std::vector<nlohmann::json>& records) {
  Impl& a = *impl_;
  if (a.next_auction_id > 0 || a.received > 0 || a.header_seen || a.journal)
    throw std::logic_error("Replay: only a fresh auctioneer replays a journal");
  ReplayReport report;
  if (records.empty()) return report;
  const auto level = spdlog::get_level();
  spdlog::set_level(std::max(level, spdlog::level::warn));  // the run's log was written before
  a.replaying = true;
  struct Restore {
    Impl& a;
    spdlog::level::level_enum level;
    ~Restore() {
      a.replaying = false;
      a.output.Clear();
      spdlog::set_level(level);
    }
  } restore{a, level};
  for (std::size_t n = 0; n < records.size(); ++n) {
    const nlohmann::json& r = records[n];
    const std::string where = "journal record " + std::to_string(n + 1);
    try {
      const std::string k = r.at("k").get<std::string>();
      if (n == 0) {
        if (k != "header") throw std::runtime_error("the first record is '" + k + "', not the header");
        if (r.at("version").get<int>() != 1) throw std::runtime_error("unknown journal version " + r.at("version").dump());
        std::vector<std::string> ids;
        for (const auto& t : a.tasks) ids.push_back(t.spec.id);
        if (r.at("tasks") != nlohmann::json(ids))
          throw std::runtime_error("written for the tasks " + r.at("tasks").dump() + ", not these " +
                                   nlohmann::json(ids).dump() + " (another tasks file? start with a new journal)");
        if (r.at("options") != OptionsJson(a.options))
          throw std::runtime_error("written with the options " + r.at("options").dump() + ", not these " +
                                   OptionsJson(a.options).dump() + " (the replay would differ; use the same options)");
        a.start_s = r.at("start_s").get<double>();
        a.header_seen = true;
        ++report.records;
        continue;
      }
      const double t = r.at("t").get<double>();
      bool applied = true;
      if (k == "step") {
        const nlohmann::json changes = a.DoStep(t);
        applied = changes == r.at("changes");
      } else if (k == "bid") {
        applied = a.DoBid(BidFromJson(r.at("bid")), t);
      } else if (k == "status") {
        applied = a.DoStatus(StatusFromJson(r.at("status")), t);
      } else if (k == "heartbeat") {
        applied = a.DoHeartbeat(r.at("robot").get<std::string>(), r.at("incarnation").get<std::int64_t>(), t);
      } else if (k == "resume") {
        a.DoResume();
      } else {
        throw std::runtime_error("unknown record kind '" + k + "'");
      }
      if (r.contains("out") && r["out"] != nlohmann::json(a.output.digest())) applied = false;
      a.output.Clear();
      if (!applied) {
        ++report.mismatches;
        if (report.first_mismatch.empty())
          report.first_mismatch = where + " (" + k + " at t=" + std::to_string(t - a.start_s) +
                                  " s) did not replay as it was recorded";
      }
      report.last_t = t;
      ++report.records;
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(where + ": " + e.what());
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
  }
  return report;
}

void Auctioneer::AttachJournal(JournalSink* journal, double now_s, const std::string& note) {
  Impl& a = *impl_;
  a.journal = journal;
  if (!journal) return;
  if (!a.header_seen) {
    std::vector<std::string> ids;
    for (const auto& t : a.tasks) ids.push_back(t.spec.id);
    journal->Append({{"k", "header"}, {"version", 1}, {"start_s", a.start_s}, {"tasks", ids},
                     {"options", OptionsJson(a.options)}});
    a.header_seen = true;
    return;
  }
  a.DoResume();
  nlohmann::json r = {{"k", "resume"}, {"t", now_s}};
  if (!note.empty()) r["note"] = note;
  a.Commit(std::move(r));
}

int Auctioneer::restarts() const { return impl_->restarts; }

bool Auctioneer::AllDone() const {
  for (const auto& t : impl_->tasks) {
    if (t.state != State::kDone) return false;
  }
  return true;
}

bool Auctioneer::Finished() const {
  for (const auto& t : impl_->tasks) {
    if (t.state != State::kDone && t.state != State::kUnallocatable) return false;
  }
  return true;
}

nlohmann::json Auctioneer::Summary(double now_s) const {
  const Impl& a = *impl_;
  nlohmann::json j;
  j["method"] = a.options.allocation.optimum ? "opt" : alloc::MethodName(a.options.allocation.method);
  j["elapsed_s"] = now_s - a.start_s;
  j["restarts"] = a.restarts;
  j["robot_restarts"] = {{"winners", a.winner_restarts}, {"members", a.member_restarts}};
  j["all_done"] = AllDone();
  j["finished"] = Finished();
  j["tasks"] = nlohmann::json::array();
  for (const auto& t : a.tasks) {
    nlohmann::json x = {{"id", t.spec.id},
                        {"type", t.spec.type},
                        {"ms_class", t.spec.ms_class},
                        {"reward", t.spec.reward},
                        {"outcome", StateName(t.state)},
                        {"winner", t.winner},
                        {"members", t.members},
                        {"utility", t.winner.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.utility)},
                        {"expected_cost", t.winner.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.expected_cost)},
                        {"first_announced_s", a.Time(t.first_announced)},
                        {"assigned_s", a.Time(t.assigned_at)},
                        {"started_s", a.Time(t.started_at)},
                        {"assign_resends", t.assign_resends},
                        {"done_s", a.Time(t.done_at)},
                        {"announcements", t.announcements},
                        {"ims_auctions", t.ims_auctions},
                        {"failures", t.failures},
                        {"history", t.history}};
    if (!t.reason.empty()) x["reason"] = t.reason;
    if (!t.parent.empty()) {
      x["parent"] = t.parent;
      std::vector<std::string> provides;
      for (const auto& e : t.provides) provides.push_back(e.Encode());
      x["provides"] = provides;
    }
    std::vector<std::string> pre;
    for (const int p : t.preconditions) pre.push_back(a.tasks[p].spec.id);
    x["preconditions"] = pre;
    j["tasks"].push_back(std::move(x));
  }
  j["ims_plans"] = a.plans;
  // The phases of the run in time order, as the labels of Fig. 7.34: a task's first Easy
  // Auction, its IMS Auctions and plan, its assignment, an IMS task done (e.g. find-entity), the
  // initiating task announced again once its IMS tasks are done, a task done or unallocatable.
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& t : a.tasks) {
    bool announced = false, waited = false;
    for (const auto& e : t.history) {
      const std::string ev = e.value("event", "");
      std::string phase;
      if (ev == "announce") {
        phase = !announced ? "easy-auction" : waited ? "re-announced" : "";
        announced = true;
        waited = false;
      } else if (ev == "ims-auction") {
        phase = "ims-auction";
      } else if (ev == "ims-plan") {
        phase = "ims-plan";
      } else if (ev == "preconditions-done") {
        waited = true;
      } else if (ev == "assigned" || ev == "unallocatable" || ev == "failed") {
        phase = ev;
      } else if (ev == "done") {
        phase = t.parent.empty() ? "done" : "ims-done";
      }
      if (phase.empty()) continue;
      nlohmann::json x = {{"t", e["t"]}, {"phase", phase}, {"task", t.spec.id}, {"ms_class", t.spec.ms_class}};
      if (e.contains("winner")) x["robot"] = e["winner"];
      if (e.contains("detail")) x["detail"] = e["detail"];
      phases.push_back(std::move(x));
    }
  }
  std::stable_sort(phases.begin(), phases.end(), [](const nlohmann::json& x, const nlohmann::json& y) {
    return x["t"].get<double>() < y["t"].get<double>();
  });
  j["phases"] = phases;
  j["rounds"] = nlohmann::json::array();
  for (const auto& r : a.rounds) {
    j["rounds"].push_back({{"auction_id", r.id}, {"opened_s", r.opened}, {"tasks", r.tasks},
                           {"bids", r.bids}, {"busy_bids", r.busy_bids}, {"allocation", r.allocation}});
  }
  j["messages"] = {{"received", a.received},
                   {"dropped", a.dropped.total()},
                   {"dropped_by_reason", a.dropped.by_reason()},
                   {"dropped_by_channel", a.dropped.by_channel()},
                   {"bids_with_busy_robots", a.busy_bids}};
  return j;
}

const DropCounter& Auctioneer::dropped() const { return impl_->dropped; }
std::int64_t Auctioneer::received() const { return impl_->received; }

}  // namespace iq::auction

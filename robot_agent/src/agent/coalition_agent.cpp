#include "iq/agent/coalition_agent.hpp"

#include <algorithm>
#include <deque>
#include <functional>

#include "agent_counters.hpp"
#include "agent_util.hpp"
#include "coalition_search.hpp"
#include "helper_provisions.hpp"
#include "info_store.hpp"
#include "membership_monitor.hpp"
#include "problem.hpp"
#include "setup_negotiation.hpp"

namespace iq::agent {

using detail::kNever;

/// One robot's agent as a composition of its parts: the information store, the Alg. 2 search,
/// the set-up negotiation, the helper's provisions, the membership monitor and the counters.
/// What is left here is the state machine of the MS being served (idle, searching, setting up,
/// executing; Alg. 2's "choose the cheapest executable coalition after the search time", Alg. 6's
/// relaxation) and the T_C message queue.
struct CoalitionAgent::Impl {
  Impl(RobotCapabilities r, SchemaCosts c, EntityCatalog e, ReasoningOptions o, AgentConfig cfg,
       Transport& t)
      : robot(std::move(r)), costs(c), entities(std::move(e)), options(o), config(std::move(cfg)),
        builder(robot, costs, entities, options),
        out(t, counters.stats()),
        store(config.robot_id, robot.a_priori, config.info_ttl_s, config.communication_scale),
        negotiation(config, out),
        search(config, builder, store, out, counters,
               [this](const std::set<std::string>& m, double now_s) { return negotiation.RefusedAny(m, now_s); }),
        members(config.robot_id, config.heartbeat_period_s, config.helper_timeout_s, config.incarnation),
        provisions(config, robot.rules, *conversions, store, search, members, out, counters.stats()) {
    store.SetPrediction(config.predict_horizon_s, config.predict_window_s);
  }

  RobotCapabilities robot;
  SchemaCosts costs;
  EntityCatalog entities;
  ReasoningOptions options;
  AgentConfig config;
  const ConversionRegistry* conversions{config.conversions ? config.conversions : &ConversionRegistry::Default()};
  SolutionSpaceBuilder builder;
  AgentCounters counters;
  CountingTransport out;  ///< every message goes through here (AgentStats::messages_sent)
  InfoStore store;
  SetupNegotiation negotiation;
  CoalitionSearch search;
  MembershipMonitor members;
  HelperProvisions provisions;

  State state{State::kIdle};
  std::optional<Coalition> coalition;
  bool evaluate_only{false};  // Alg. 12: search, but set up only on Commit()
  std::deque<std::function<void()>> inbox;  // queued message handling when T_C > 0
  double last_inbox_s{-kNever};
  std::vector<TeammateRestart> restarts;  // not yet taken (TakeRestarts)

  /// `robot` was restarted (a heartbeat with a larger incarnation): its dead run's state is
  /// gone, so what this robot held with that run is released at once, without waiting for the
  /// helper timeout (a restart can be quicker than it): the provisions kept for it and the
  /// nested set-ups made for them, what it sent, its refusal, and this robot's own coalition,
  /// set-up or best solution when it rests on the robot. Those are searched again among the
  /// same robots (the new run included), as Alg. 6 would after a lost member.
  void OnRestarted(const std::string& robot, int64_t old_incarnation, int64_t new_incarnation, double silent_s,
                   double now_s) {
    TeammateRestart r;
    r.robot = robot;
    r.old_incarnation = old_incarnation;
    r.new_incarnation = new_incarnation;
    r.at_s = now_s;
    r.silent_s = silent_s;
    auto& st = counters.stats();
    ++st.teammate_restarts;
    r.provisions_timed_out = provisions.TakeTimedOut(robot);
    r.provisions_released = provisions.OnRequesterRestarted(robot, now_s);
    st.provisions_released_for_restart += r.provisions_released;
    store.Forget(robot);
    negotiation.Unrefuse(robot);
    bool rests = false;
    if (state == State::kExecuting) {
      rests = coalition && coalition->members.count(robot) > 0;
    } else if (state == State::kSettingUp) {
      rests = negotiation.Involves(robot);
    } else if (state == State::kSearching) {
      for (const auto& p : search.problems) rests |= p.best && p.best->members.count(robot) > 0;
    }
    if (rests) {
      r.coalition_released = true;
      ++st.coalitions_released_for_restart;
      const std::set<std::string> among = coalition ? coalition->members : search.restrict_to;
      Restart(now_s, among);
    }
    Debug(robot + " restarted (incarnation " + std::to_string(old_incarnation) + " -> " +
          std::to_string(new_incarnation) + "): " + std::to_string(r.provisions_released) + " provisions ended" +
          (rests ? ", own coalition searched again" : ""));
    restarts.push_back(r);
  }

  void Debug(const std::string& s) const { detail::Debug(config.robot_id, s); }

  void StepMs(double now_s) {
    if (state == State::kIdle) return;
    const bool searching = state == State::kSearching;
    for (auto& p : search.problems) search.Advance(p, now_s, 0, searching);
    const bool all_feasible = search.AllFeasible();
    counters.Publish();
    if (state == State::kSearching) {
      // A relaxed search (among the coalition's robots only) that finds nothing in time widens
      // to every robot, as a re-allocation would. Among this robot alone (a coalition of one)
      // nothing is waited for: once every PoS is checked against its own information and none
      // is feasible, it widens at once.
      const bool alone = search.restrict_to.size() == 1;  // restrict_to always holds this robot
      if (!all_feasible && !search.restrict_to.empty() &&
          (now_s - search.restart_s > config.relax_timeout_s || (alone && search.AllChecked()))) {
        Debug("relaxation found nothing; searching among all robots");
        Restart(now_s, {});
        return;
      }
      if (!all_feasible) return;
      // "Among all executable coalitions found so far (after the given search time has
      // elapsed), IQ-ASyMTRe chooses the one with the least coalition cost" (Sec. 3.2.6).
      if (search.first_feasible_s == kNever) search.first_feasible_s = now_s;
      if (now_s - search.first_feasible_s < config.search_time_s || evaluate_only) return;
      BeginSetup(now_s);
    } else if (state == State::kSettingUp) {
      switch (negotiation.Step(now_s)) {
        case SetupNegotiation::Progress::kAccepted: FinishSetup(now_s); break;
        case SetupNegotiation::Progress::kFailed: SearchAgain(); break;
        case SetupNegotiation::Progress::kWaiting: break;
      }
    } else if (state == State::kExecuting) {
      // A member that stopped sending heartbeats is lost: relax among the others.
      if (const auto lost = members.LostMember(coalition->members, coalition->formed_at_s, now_s)) {
        std::set<std::string> keep = coalition->members;
        keep.erase(*lost);
        negotiation.Refuse(*lost, now_s);
        ++counters.stats().helper_lost_relaxations;  // Alg. 6 among the coalition's other robots
        Restart(now_s, keep);
      }
    }
  }

  /// A set-up failed: back to searching, the search time counted afresh.
  void SearchAgain() {
    state = State::kSearching;
    search.first_feasible_s = kNever;
  }

  void BeginSetup(double now_s) {
    std::map<std::string, std::vector<InformationInstance>> items;
    for (const auto& p : search.problems) AddProviders(p, "", store, items);
    // What the coalition rests on, as typed trees in network naming, for every member.
    std::vector<SolutionTree> solution;
    for (const auto& p : search.problems)
      if (p.best) solution.push_back(store.ToNetwork(TreeOf(p, p.best_pos, *p.best, robot.rules)));
    negotiation.Begin(items, solution, search.task_id, search.ms_name, now_s);
    state = State::kSettingUp;
    if (negotiation.Done()) FinishSetup(now_s);
  }

  void FinishSetup(double now_s) {
    Coalition c;
    c.ms_name = search.ms_name;
    c.task_id = search.task_id;
    c.formed_at_s = now_s;
    c.quality = 1.0;
    for (const auto& p : search.problems) {
      c.cost += p.best->cost;
      c.quality *= p.best->quality;
      c.members.insert(p.best->members.begin(), p.best->members.end());
      c.solutions.push_back(TreeOf(p, p.best_pos, *p.best, robot.rules));
      for (const auto& n : c.solutions.back().nodes)
        if (n.kind == SchemaKind::kEsEps) c.constraints.push_back(SensorConstraint{n.schema, n.info});
    }
    c.members.insert(config.robot_id);
    for (auto& p : search.problems) p.locked = true;
    std::set<std::string> providers = c.members;
    providers.erase(config.robot_id);
    provisions.SetOwnProviders(std::move(providers));
    coalition = c;
    state = State::kExecuting;
    if (counters.stats().coalition_formed_s < 0) counters.stats().coalition_formed_s = now_s;
  }

  void Release(double now_s) {
    if (!coalition) return;
    for (const auto& m : coalition->members) {
      if (m == config.robot_id) continue;
      // A provider that a nested set-up of this robot's provisions still uses keeps providing
      // (a release ends every provision for this robot); it is released with that set-up.
      if (provisions.UsesUpstream(m)) continue;
      out.Send(MakeSetup(config.robot_id, SetupMessage::Kind::kRelease, m, 0, search.task_id, search.ms_name, now_s));
    }
    provisions.SetOwnProviders({});
    coalition.reset();
  }

  void Restart(double now_s, const std::set<std::string>& allowed) {
    Release(now_s);
    search.Restart(now_s, allowed);
    state = State::kSearching;
  }

  void HandleInfo(const InfoMessage& m, double now_s) {
    if (m.source == config.robot_id) return;
    if (store.Receive(m, now_s)) provisions.MarkDirty(store.ToLocal(m.info));
    // An answer stops the re-sending of the request it answers.
    search.Answered(m.info);
  }

  void HandleSetup(const SetupMessage& m, double now_s) {
    if (m.receiver != config.robot_id) return;
    if (m.kind == SetupMessage::Kind::kRequest) {
      provisions.OnSetupRequest(m, now_s);
    } else if (m.kind == SetupMessage::Kind::kRelease) {
      provisions.OnRelease(m, now_s);
    } else if (state == State::kSettingUp) {
      if (negotiation.OnAnswer(m, now_s) == SetupNegotiation::Progress::kFailed) SearchAgain();
    }
  }

  void Heartbeat(double now_s) {
    const std::string own = state == State::kIdle ? (provisions.empty() ? "idle" : "helping")
                            : state == State::kExecuting ? "executing" : "searching";
    const auto h = members.Heartbeat(now_s, own, search.task_id, coalition ? &coalition->members : nullptr,
                                     counters.stats());
    if (h) out.Send(*h);
  }

  void Dispatch(std::function<void()> f, double now_s) {
    (void)now_s;
    counters.CountReceived();
    if (config.t_c <= 0) {
      f();  // the MS search advances in the next Step, at the caller's loop rate
      return;
    }
    inbox.push_back(std::move(f));
  }
};

CoalitionAgent::CoalitionAgent(RobotCapabilities robot, SchemaCosts costs, EntityCatalog entities,
                               ReasoningOptions options, AgentConfig config, Transport& transport)
    : impl_(std::make_unique<Impl>(std::move(robot), costs, std::move(entities), options,
                                   std::move(config), transport)) {}

CoalitionAgent::~CoalitionAgent() = default;

void CoalitionAgent::UpdateSensed(std::vector<SensedValue> values, double now_s) {
  // A sighting that appeared is new information, as a teammate's new value is: the helper's
  // provisions without a solution are evaluated again at its next step (not only every
  // unsolved_period_s, which agent_bench sets to 0.5 s). A target that a helper sees for a
  // second or two (Fig. 7.2) can be lost before a provision waiting that long is found.
  if (impl_->store.UpdateSensed(std::move(values), now_s)) impl_->provisions.MarkDirty();
}

void CoalitionAgent::SetPose(double x, double y, double yaw, bool localized) {
  impl_->members.SetPose(x, y, yaw, localized);
}

void CoalitionAgent::StartMs(const std::string& ms_name, const Iis& required, double now_s,
                             const std::string& task_id, const std::set<std::string>& restrict_to) {
  Impl& d = *impl_;
  d.search.ms_name = ms_name;
  d.search.task_id = task_id;
  d.search.required = required;
  d.negotiation.ClearRefusals();
  d.evaluate_only = false;
  d.counters.stats().search_started_s = now_s;
  d.counters.stats().coalition_formed_s = -1.0;
  d.Restart(now_s, restrict_to);
  d.StepMs(now_s);
}

void CoalitionAgent::Evaluate(const std::string& ms_name, const Iis& required, double now_s,
                              const std::string& task_id) {
  StartMs(ms_name, required, now_s, task_id);
  impl_->evaluate_only = true;
}

std::optional<Coalition> CoalitionAgent::Candidate() const {
  const Impl& d = *impl_;
  if (d.state != State::kSearching || d.search.problems.empty()) return std::nullopt;
  Coalition c;
  c.ms_name = d.search.ms_name;
  c.task_id = d.search.task_id;
  c.quality = 1.0;
  for (const auto& p : d.search.problems) {
    if (!p.best) return std::nullopt;
    c.cost += p.best->cost;
    c.quality *= p.best->quality;
    c.members.insert(p.best->members.begin(), p.best->members.end());
  }
  c.members.insert(d.config.robot_id);
  return c;
}

void CoalitionAgent::Commit(double now_s) {
  Impl& d = *impl_;
  d.evaluate_only = false;
  d.StepMs(now_s);
}

void CoalitionAgent::Relax(double now_s) {
  Impl& d = *impl_;
  if (d.state == State::kIdle) return;
  std::set<std::string> members = d.coalition ? d.coalition->members : d.search.restrict_to;
  d.Restart(now_s, members);
}

void CoalitionAgent::Stop(double now_s) {
  impl_->Release(now_s);
  impl_->search.problems.clear();
  impl_->state = State::kIdle;
}

void CoalitionAgent::Step(double now_s) {
  Impl& d = *impl_;
  if (d.config.t_c > 0 && now_s - d.last_inbox_s >= d.config.t_c) {
    d.last_inbox_s = now_s;
    while (!d.inbox.empty()) {
      auto f = std::move(d.inbox.front());
      d.inbox.pop_front();
      f();
    }
  }
  d.search.ExpireRequests(now_s);
  const auto ms_asks = [&d](const std::string& key) {
    for (const auto& p : d.search.problems)
      if (d.search.Asks(p, key)) return true;
    return false;
  };
  d.search.Resend(
      now_s, [&d, &ms_asks](const std::string& key) { return ms_asks(key) || d.provisions.Wants(key); }, ms_asks);
  d.provisions.Step(now_s);
  d.StepMs(now_s);
  d.Heartbeat(now_s);
}

void CoalitionAgent::OnInfo(const InfoMessage& m, double now_s) {
  if (m.source != impl_->config.robot_id) impl_->members.Heard(m.source, now_s);
  impl_->Dispatch([this, m, now_s] { impl_->HandleInfo(m, now_s); }, now_s);
}
void CoalitionAgent::OnRequest(const RequestMessage& m, double now_s) {
  if (m.requester != impl_->config.robot_id) impl_->members.Heard(m.requester, now_s);
  impl_->Dispatch([this, m, now_s] { impl_->provisions.OnRequest(m, now_s); }, now_s);
}
void CoalitionAgent::OnSetup(const SetupMessage& m, double now_s) {
  if (m.sender != impl_->config.robot_id) impl_->members.Heard(m.sender, now_s);
  impl_->Dispatch([this, m, now_s] { impl_->HandleSetup(m, now_s); }, now_s);
}
void CoalitionAgent::OnHeartbeat(const HeartbeatMessage& m, double now_s) {
  Impl& d = *impl_;
  d.counters.CountReceived();
  if (m.robot == d.config.robot_id) return;
  const double last = d.members.LastHeard(m.robot).value_or(now_s);
  int64_t old_incarnation = 0;
  if (d.members.OnHeartbeat(m, now_s, &old_incarnation) == MembershipMonitor::Run::kRestarted)
    d.OnRestarted(m.robot, old_incarnation, m.incarnation, now_s - last, now_s);
}

std::vector<TeammateRestart> CoalitionAgent::TakeRestarts() {
  std::vector<TeammateRestart> out;
  out.swap(impl_->restarts);
  return out;
}

void CoalitionAgent::SetGoalName(const std::string& network_name) { impl_->store.SetGoalName(network_name); }

InformationInstance CoalitionAgent::ToNetwork(const InformationInstance& info) const {
  return impl_->store.ToNetwork(info);
}

void CoalitionAgent::SetAPrioriValue(const InformationInstance& info, std::vector<double> payload) {
  impl_->store.SetAPrioriValue(info, std::move(payload));
}

void CoalitionAgent::SetStatus(const std::string& state_text) { impl_->members.SetStatus(state_text); }

std::optional<HeartbeatMessage> CoalitionAgent::LastHeartbeat(const std::string& robot) const {
  return impl_->members.LastHeartbeat(robot);
}

CoalitionAgent::State CoalitionAgent::state() const { return impl_->state; }
const std::optional<Coalition>& CoalitionAgent::coalition() const { return impl_->coalition; }

std::optional<EvaluatedInfo> CoalitionAgent::Evaluate(const InformationInstance& required,
                                                      double now_s) const {
  const Impl& d = *impl_;
  if (d.state != State::kExecuting) return std::nullopt;
  for (const auto& p : d.search.problems) {
    if (std::find(p.required.begin(), p.required.end(), required) == p.required.end()) continue;
    if (!p.best) return std::nullopt;
    return EvaluateSolution(p, p.best_pos, *p.best, required, now_s, d.store, *d.conversions, d.robot.rules);
  }
  return std::nullopt;
}

std::optional<std::vector<double>> CoalitionAgent::Value(const InformationInstance& required,
                                                         double now_s) const {
  const auto e = Evaluate(required, now_s);
  if (!e) return std::nullopt;
  return Encode(e->value);
}

double CoalitionAgent::Quality(const InformationInstance& required, double now_s) const {
  const auto e = Evaluate(required, now_s);
  return e ? e->quality : 0.0;
}

std::vector<std::vector<MissingAlternative>> CoalitionAgent::MissingAlternatives(
    double now_s, const std::set<std::string>& types) const {
  const Impl& d = *impl_;
  std::vector<std::vector<MissingAlternative>> out;
  const std::vector<Observation> obs = d.store.Observations(now_s, d.search.restrict_to);
  InstantiationOptions io;
  io.communication_scale = d.config.communication_scale;
  for (const auto& p : d.search.problems) {
    if (p.best) continue;
    std::map<std::string, MissingAlternative> by_missing;
    const size_t checked = std::min(p.next, p.pos.size());
    for (size_t i = 0; i < checked; ++i) {
      const PotentialSolution& pos = p.pos[i];
      for (size_t k = 0; k < pos.leaves.size(); ++k) {
        const SchemaNode& leaf = p.space.nodes()[pos.leaves[k]];
        if (!types.count(leaf.output.type)) continue;
        PotentialSolution rest = pos;
        rest.leaves.erase(rest.leaves.begin() + static_cast<std::ptrdiff_t>(k));
        if (rest.leaves.empty()) continue;  // nothing would bind its referents
        for (const auto& s : Instantiate(p.space, rest, obs, d.config.robot_id, io)) {
          const InformationInstance m = BindVariables(leaf.output, s.binding);
          bool bound = true;
          for (const auto& r : m.referents) bound = bound && r.instantiated;
          if (!bound || !IsInformative(m)) continue;
          double cost = 0.0;
          std::set<std::string> members;
          if (!d.store.CoalitionOf(s, cost, members)) continue;
          MissingAlternative a;
          a.local = m;
          a.missing = d.store.ToNetwork(m);
          a.cost = cost;
          a.quality = s.quality;
          a.members = members;
          a.leaf = std::string(SchemaKindName(leaf.kind)) + ": " + leaf.output.ToString();
          const std::string key = a.missing.ToString();
          const auto it = by_missing.find(key);
          if (it == by_missing.end() || cost < it->second.cost - 1e-9) by_missing[key] = std::move(a);
        }
      }
    }
    std::vector<MissingAlternative> alts;
    for (auto& [k, a] : by_missing) alts.push_back(std::move(a));
    std::stable_sort(alts.begin(), alts.end(),
                     [](const MissingAlternative& a, const MissingAlternative& b) { return a.cost < b.cost; });
    out.push_back(std::move(alts));
  }
  return out;
}

const ConversionRegistry& CoalitionAgent::conversions() const { return *impl_->conversions; }

std::set<std::string> CoalitionAgent::Helping(double now_s) const { return impl_->provisions.Helping(now_s); }

std::vector<SensorConstraint> CoalitionAgent::ProvidedSightings(double now_s) const {
  return impl_->provisions.ProvidedSightings(now_s);
}

const AgentStats& CoalitionAgent::stats() const { return impl_->counters.stats(); }
AgentStats& CoalitionAgent::mutable_stats() { return impl_->counters.stats(); }
const AgentConfig& CoalitionAgent::config() const { return impl_->config; }

}  // namespace iq::agent

namespace iq::agent {

std::vector<std::string> Coalition::LeafLabels() const {
  std::vector<std::string> out;
  for (const auto& t : solutions) {
    const auto l = t.LeafLabels();
    out.insert(out.end(), l.begin(), l.end());
  }
  return out;
}

}  // namespace iq::agent

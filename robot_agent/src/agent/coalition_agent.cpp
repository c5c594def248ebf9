#include "iq/agent/coalition_agent.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>

#include "iq/core/min_iis.hpp"

namespace iq::agent {

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

int64_t Micros(double s) { return static_cast<int64_t>(std::llround(s * 1e6)); }

}  // namespace

/// One reasoning problem: an independent set of required instances for the MS (Alg. 6), or one
/// instance a teammate asked for (a CS root). Alg. 2 runs over its ordered potential solutions.
struct Problem {
  Iis required;
  SolutionSpace space;
  std::vector<PotentialSolution> pos;  ///< distinct PoSs in cost order
  size_t next{0};                      ///< PoSs [0, next) are checked
  double last_check_s{-kNever};
  // Best current local coalition solution.
  std::optional<LocalCoalitionSolution> best;
  int best_pos{-1};
  bool locked{false};  ///< set up: keep this solution (its values still come fresh)
};

/// What a helper keeps providing to a requester (Sec. 3.2.4: "keep sending the information until
/// the temporary activations of the schemas expire"), or for good after a set-up.
struct Provision {
  std::string requester;
  int32_t request_id{0};
  InformationInstance asked;  ///< in local naming, localised (footnote 6)
  Problem problem;
  double expires_s{0.0};
  bool committed{false};      ///< set up: keep providing until released
  double last_sent_s{-kNever};
  bool dirty{true};           ///< new information arrived since the last evaluation
  /// The last solution the provision had, and when: held AgentConfig::provision_hold_s.
  std::optional<LocalCoalitionSolution> recent_best;
  int recent_best_pos{-1};
  double recent_best_s{-kNever};
};

struct Received {
  InfoMessage msg;
  double at_s{0.0};
};

struct OutstandingRequest {
  RequestMessage msg;
  double next_send_s{0.0};
  double backoff_s{0.0};
  double expires_s{0.0};
};

struct CoalitionAgent::Impl {
  Impl(RobotCapabilities r, SchemaCosts c, EntityCatalog e, ReasoningOptions o, AgentConfig cfg,
       Transport& t)
      : robot(std::move(r)), costs(c), entities(std::move(e)), options(o), config(std::move(cfg)),
        transport(t), builder(robot, costs, entities, options) {}

  RobotCapabilities robot;
  SchemaCosts costs;
  EntityCatalog entities;
  ReasoningOptions options;
  AgentConfig config;
  Transport& transport;
  SolutionSpaceBuilder builder;
  ValueKinds kinds;
  const ConversionRegistry* conversions{config.conversions ? config.conversions : &ConversionRegistry::Default()};
  /// What this robot's own task goal ("goal" locally) is called on the network (SetGoalName).
  std::string goal_name{kGoalPrefix + config.robot_id};

  /// Network naming (robot ids, goals named by their owner) to local naming ("local" for this
  /// robot, "goal" for its own task's goal), and back. Every robot has a task goal of its own:
  /// a teammate's "goal" is not this robot's.
  InformationInstance ToLocal(const InformationInstance& info) const {
    return RenameEntity(RenameEntity(info, config.robot_id, kLocal), goal_name, kGoal);
  }
  InformationInstance ToNetwork(const InformationInstance& info) const {
    return RenameEntity(RenameEntity(info, kLocal, config.robot_id), kGoal, goal_name);
  }

  State state{State::kIdle};
  std::optional<Coalition> coalition;
  AgentStats stats;

  std::vector<SensedValue> sensed;
  double sensed_at_s{-kNever};
  double x{0}, y{0}, yaw{0};
  bool localized{false};

  std::map<std::string, Received> received;  // key: instance text (network naming) + source
  std::map<std::string, std::vector<double>> a_priori_values;  // key: instance text
  std::map<std::string, HeartbeatMessage> heartbeats;          // last heartbeat of each robot
  std::string status_override;  // heartbeat state set by the caller ("done")
  bool evaluate_only{false};    // Alg. 12: search, but set up only on Commit()
  double restart_s{0.0};
  std::map<std::string, double> last_heartbeat;

  // The MS being served.
  std::string ms_name, task_id;
  Iis required;
  std::set<std::string> restrict_to;
  std::vector<Problem> problems;
  double first_feasible_s{kNever};
  double search_started_s{kNever};
  // Set-up (request-and-wait).
  int32_t next_setup_id{1};
  int32_t pending_setup{0};
  std::set<std::string> awaiting;
  double setup_deadline_s{0};
  /// Robots not to build on until the given time: they rejected or did not answer a set-up, or
  /// stopped sending heartbeats. The ban expires so that a robot that recovers can help again.
  std::map<std::string, double> refused;
  double now_cache_s{0.0};
  std::vector<SetupMessage> setup_out;  // the pending set-up's requests, re-sent until answered
  double setup_resend_s{0.0};

  std::map<std::string, Provision> provisions;  // key: requester + asked
  /// Nested set-up (Def. 3.2.9): for each robot this one is committed to, the robots whose
  /// provisions its own provision uses, set up in turn and released with it.
  std::map<std::string, std::set<std::string>> upstream;
  std::map<std::string, OutstandingRequest> outstanding;  // key: instance text
  DistinctRequests distinct;
  int32_t next_request_id{1};

  std::deque<std::function<void()>> inbox;  // queued message handling when T_C > 0
  double last_inbox_s{-kNever};
  double last_heartbeat_sent_s{-kNever};
  std::set<std::string> feasible_sets, executable_sets;
  std::set<std::string> feasible_two, executable_two;  // coalitions of two robots (Table 7.4)
  std::set<std::string> feasible_upto3, executable_upto3;  // at most three robots (Table 7.17)

  // --- sending -----------------------------------------------------------------------------
  void Send(const InfoMessage& m) { transport.Send(m); ++stats.messages_sent; }
  void Send(const RequestMessage& m) { transport.Send(m); ++stats.messages_sent; }
  void Send(const SetupMessage& m) { transport.Send(m); ++stats.messages_sent; }
  void Send(const HeartbeatMessage& m) { transport.Send(m); ++stats.messages_sent; }

  // --- observations ------------------------------------------------------------------------
  /// Everything the robot has now, in local naming: sensed, received (fresh), a priori.
  std::vector<Observation> Observations(double now_s) const {
    std::vector<Observation> out;
    if (now_s - sensed_at_s <= config.info_ttl_s)
      for (const auto& s : sensed)
        out.push_back(Observation{s.info, Observation::Source::kSensor, s.sensor, "", s.quality});
    for (const auto& [key, r] : received) {
      if (now_s - r.at_s > config.info_ttl_s) continue;
      if (!restrict_to.empty() && !restrict_to.count(r.msg.source)) continue;
      out.push_back(Observation{ToLocal(r.msg.info),
                                Observation::Source::kCommunicated, "", r.msg.source, r.msg.quality});
    }
    for (const auto& a : robot.a_priori)
      out.push_back(Observation{a, Observation::Source::kAPriori, "", "", 1.0});
    return out;
  }

  /// The payload behind observation `o` (same order as Observations()).
  const std::vector<double>* PayloadOf(const Observation& o, double now_s) const {
    if (o.source == Observation::Source::kSensor) {
      if (now_s - sensed_at_s > config.info_ttl_s) return nullptr;
      for (const auto& s : sensed)
        if (s.sensor == o.sensor && s.info == o.info) return &s.payload;
      return nullptr;
    }
    if (o.source == Observation::Source::kCommunicated) {
      auto it = received.find(ToNetwork(o.info).ToString() + "@" + o.robot);
      if (it == received.end() || now_s - it->second.at_s > config.info_ttl_s) return nullptr;
      return &it->second.msg.payload;
    }
    auto it = a_priori_values.find(o.info.ToString());
    if (it != a_priori_values.end()) return &it->second;
    static const std::vector<double> kEmpty;
    return &kEmpty;
  }

  /// Cost and members the providers reported for the CS leaves of an LCS (Def. 3.2.8, 3.2.9).
  /// Returns false when some provider's coalition already includes this robot: the information
  /// would be derived from this robot's own (the loop Distinct Requests prevents, Lemma 3.2.3).
  bool CoalitionOf(const LocalCoalitionSolution& lcs, const std::vector<Observation>& obs,
                   double& cost, std::set<std::string>& members) const {
    cost = lcs.cost;
    members = lcs.members;
    std::set<std::string> counted;
    bool acyclic = true;
    (void)obs;
    for (const Observation& o : lcs.used) {
      if (o.source != Observation::Source::kCommunicated) continue;
      auto it = received.find(ToNetwork(o.info).ToString() + "@" + o.robot);
      if (it == received.end()) continue;
      if (counted.insert(it->first).second) cost += it->second.msg.cost;
      for (const auto& m : it->second.msg.members) {
        if (m == config.robot_id) acyclic = false;
        members.insert(m);
      }
    }
    return acyclic;
  }

  // --- Alg. 2 ------------------------------------------------------------------------------
  Problem MakeProblem(const Iis& iis, bool cs_root) const {
    Problem p;
    p.required = iis;
    p.space = cs_root ? builder.BuildForCs(iis.front()) : builder.BuildForMs(ms_name, iis);
    std::set<std::string> seen;
    for (auto& s : p.space.PotentialSolutions(config.max_potential_solutions))
      if (seen.insert(s.leaf_key).second) p.pos.push_back(std::move(s));
    return p;
  }

  /// Requests the CS leaves of PoS `i` (temporary activation; Distinct Requests).
  void ActivateCs(const Problem& p, size_t i, double now_s, int hops) {
    // The MS's search among this robot alone asks nobody (an empty target list would ask
    // everyone).
    if (hops == 0 && restrict_to.size() == 1) return;
    for (int leaf : p.pos[i].leaves) {
      const SchemaNode& n = p.space.nodes()[leaf];
      if (n.kind != SchemaKind::kCs) continue;
      const InformationInstance net = ToNetwork(n.output);
      if (!distinct.MaySend(net, now_s)) continue;
      distinct.Record(net, now_s, config.request_expiry_s);
      RequestMessage m;
      m.utime_us = Micros(now_s);
      m.requester = config.robot_id;
      m.request_id = next_request_id++;
      m.info = net;
      for (const auto& r : restrict_to)
        if (r != config.robot_id) m.targets.push_back(r);
      m.expiry_s = config.request_expiry_s;
      m.hops = hops;
      Send(m);
      outstanding[net.ToString()] =
          OutstandingRequest{m, now_s + config.resend_initial_s, config.resend_initial_s,
                             now_s + config.request_expiry_s};
    }
  }

  /// Checks the next PoS (respecting T_G), then re-evaluates every checked PoS against the
  /// information available now. Returns true when the best solution changed.
  /// `exclude`: a robot the solution must not build on (a helper never answers a requester with
  /// information derived from the requester's own, which the requester would reject as a loop).
  bool Advance(Problem& p, double now_s, int hops, bool count_stats,
               const std::string* exclude = nullptr) {
    if (p.locked) return false;
    now_cache_s = now_s;
    // The next PoS, T_G after the previous one (all of them at once when T_G is 0).
    while (p.next < p.pos.size() && now_s - p.last_check_s >= config.t_g) {
      ActivateCs(p, p.next, now_s, hops);
      ++p.next;
      if (config.t_g > 0) p.last_check_s = now_s;
      if (count_stats) ++stats.potential_solutions_checked;
    }
    const auto obs = Observations(now_s);
    InstantiationOptions io;
    io.communication_scale = config.communication_scale;
    std::optional<LocalCoalitionSolution> best;
    int best_pos = -1;
    double best_cost = kNever;
    for (size_t i = 0; i < p.next; ++i) {
      auto lcs = Instantiate(p.space, p.pos[i], obs, config.robot_id, io);
      for (auto& s : lcs) {
        double cost;
        std::set<std::string> members;
        if (!CoalitionOf(s, obs, cost, members) || refused_any(members)) continue;
        if (exclude && members.count(*exclude)) continue;
        if (count_stats) {
          std::string key;
          for (const auto& m : members) key += m + ",";
          executable_sets.insert(key);
          if (members.size() == 2) executable_two.insert(key);
          if (members.size() <= 3) executable_upto3.insert(key);
        }
        if (cost < best_cost - 1e-9 || (std::abs(cost - best_cost) <= 1e-9 && best &&
                                        s.quality > best->quality)) {
          best_cost = cost;
          best = s;
          best->members = members;
          best->cost = cost;
          best_pos = static_cast<int>(i);
        }
      }
      if (count_stats) {
        InstantiationOptions loose = io;
        loose.check_referents = false;
        for (const auto& s : Instantiate(p.space, p.pos[i], obs, config.robot_id, loose)) {
          double cost;
          std::set<std::string> members;
          if (!CoalitionOf(s, obs, cost, members)) continue;
          std::string key;
          for (const auto& m : members) key += m + ",";
          feasible_sets.insert(key);
          if (members.size() == 2) feasible_two.insert(key);
          if (members.size() <= 3) feasible_upto3.insert(key);
        }
      }
    }
    const bool changed = best_pos != p.best_pos || (best && p.best && best->binding != p.best->binding);
    p.best = best;
    p.best_pos = best_pos;
    return changed;
  }

  void Refuse(const std::string& who, double now_s) { refused[who] = now_s + config.refusal_s; }

  bool refused_any(const std::set<std::string>& members) const {
    for (const auto& m : members) {
      auto it = refused.find(m);
      if (it != refused.end() && it->second > now_cache_s) return true;
    }
    return false;
  }

  void StepMs(double now_s) {
    if (state == State::kIdle) return;
    const bool searching = state == State::kSearching;
    bool all_feasible = true;
    for (auto& p : problems) {
      Advance(p, now_s, 0, searching);
      if (!p.best) all_feasible = false;
    }
    stats.feasible_coalitions = static_cast<int64_t>(feasible_sets.size());
    stats.executable_coalitions = static_cast<int64_t>(executable_sets.size());
    stats.feasible_two_robot = static_cast<int64_t>(feasible_two.size());
    stats.executable_two_robot = static_cast<int64_t>(executable_two.size());
    stats.feasible_upto3 = static_cast<int64_t>(feasible_upto3.size());
    stats.executable_upto3 = static_cast<int64_t>(executable_upto3.size());
    if (stats.executable_sets.size() != executable_sets.size())
      stats.executable_sets.assign(executable_sets.begin(), executable_sets.end());
    if (state == State::kSearching) {
      // A relaxed search (among the coalition's robots only) that finds nothing in time widens
      // to every robot, as a re-allocation would. Among this robot alone (a coalition of one)
      // nothing is waited for: once every PoS is checked against its own information and none
      // is feasible, it widens at once.
      bool all_checked = true;
      for (const auto& p : problems) all_checked &= p.next >= p.pos.size();
      const bool alone = restrict_to.size() == 1;  // restrict_to always holds this robot
      if (!all_feasible && !restrict_to.empty() &&
          (now_s - restart_s > config.relax_timeout_s || (alone && all_checked))) {
        Debug("relaxation found nothing; searching among all robots");
        Restart(now_s, {});
        return;
      }
      if (!all_feasible) return;
      // "Among all executable coalitions found so far (after the given search time has
      // elapsed), IQ-ASyMTRe chooses the one with the least coalition cost" (Sec. 3.2.6).
      if (first_feasible_s == kNever) first_feasible_s = now_s;
      if (now_s - first_feasible_s < config.search_time_s || evaluate_only) return;
      BeginSetup(now_s);
    } else if (state == State::kSettingUp) {
      // Request-and-wait over a lossy network: re-send to whoever has not answered.
      if (!awaiting.empty() && now_s >= setup_resend_s) {
        for (auto& m : setup_out)
          if (awaiting.count(m.receiver)) {
            m.utime_us = Micros(now_s);
            Send(m);
          }
        setup_resend_s = now_s + config.resend_initial_s / 2;
      }
      if (awaiting.empty()) {
        FinishSetup(now_s);
      } else if (now_s > setup_deadline_s) {
        Debug("set-up timed out");
        for (const auto& r : awaiting) Refuse(r, now_s);
        state = State::kSearching;
        first_feasible_s = kNever;
      }
    } else if (state == State::kExecuting) {
      // A member that stopped sending heartbeats is lost: relax among the others.
      for (const auto& m : coalition->members) {
        if (m == config.robot_id) continue;
        auto it = last_heartbeat.find(m);
        const double last = it == last_heartbeat.end() ? coalition->formed_at_s : it->second;
        if (now_s - std::max(last, coalition->formed_at_s) > config.helper_timeout_s) {
          std::set<std::string> keep = coalition->members;
          keep.erase(m);
          Refuse(m, now_s);
          ++stats.helper_lost_relaxations;  // Alg. 6 among the coalition's other robots
          Restart(now_s, keep);
          return;
        }
      }
    }
  }

  void Debug(const std::string& s) const {
    static const bool on = std::getenv("IQ_AGENT_DEBUG") != nullptr;
    if (on) std::fprintf(stderr, "[%s] %s\n", config.robot_id.c_str(), s.c_str());
  }

  /// A set-up message from this robot (request, accept, reject or release).
  SetupMessage MakeSetup(SetupMessage::Kind kind, const std::string& receiver, int32_t setup_id,
                         const std::string& task, const std::string& ms, double now_s) const {
    SetupMessage m;
    m.utime_us = Micros(now_s);
    m.sender = config.robot_id;
    m.receiver = receiver;
    m.setup_id = setup_id;
    m.kind = kind;
    m.task_id = task;
    m.ms_name = ms;
    return m;
  }

  /// The communicated leaves of a solved problem, per providing robot (network naming), except
  /// those from `skip`.
  void AddProviders(const Problem& p, const std::string& skip,
                    std::map<std::string, std::vector<InformationInstance>>& items) const {
    if (!p.best) return;
    const auto& leaves = p.pos[p.best_pos].leaves;
    for (size_t k = 0; k < leaves.size() && k < p.best->used.size(); ++k) {
      const Observation& o = p.best->used[k];
      if (o.source == Observation::Source::kCommunicated && o.robot != config.robot_id && o.robot != skip)
        items[o.robot].push_back(ToNetwork(o.info));
    }
  }

  void BeginSetup(double now_s) {
    pending_setup = next_setup_id++;
    awaiting.clear();
    setup_out.clear();
    std::map<std::string, std::vector<InformationInstance>> items;
    for (const auto& p : problems) AddProviders(p, "", items);
    // What the coalition rests on, as typed trees in network naming, for every member.
    std::vector<SolutionTree> solution;
    for (const auto& p : problems)
      if (p.best) solution.push_back(RenameEntities(RenameEntities(TreeOf(p, p.best_pos, *p.best), kLocal, config.robot_id), kGoal, goal_name));
    for (const auto& [member, list] : items) {
      SetupMessage m = MakeSetup(SetupMessage::Kind::kRequest, member, pending_setup, task_id, ms_name, now_s);
      m.items = list;
      m.solution = solution;
      Send(m);
      setup_out.push_back(m);
      awaiting.insert(member);
    }
    setup_resend_s = now_s + config.resend_initial_s / 2;
    setup_deadline_s = now_s + 3.0 * std::max(config.resend_initial_s, config.t_c + 0.2);
    Debug("set-up " + std::to_string(pending_setup) + " with " + std::to_string(awaiting.size()) + " members");
    state = State::kSettingUp;
    if (awaiting.empty()) FinishSetup(now_s);
  }

  /// Calls f(node, instantiated output) for every leaf of PoS `pos_index` of `p` bound by `lcs`.
  template <typename F>
  static void ForEachLeaf(const Problem& p, const LocalCoalitionSolution& lcs, int pos_index, F&& f) {
    if (pos_index < 0) return;
    const auto& pos = p.pos[pos_index];
    for (size_t k = 0; k < pos.leaves.size(); ++k) {
      const SchemaNode& n = p.space.nodes()[pos.leaves[k]];
      f(n, BindVariables(n.output, lcs.binding));
    }
  }
  /// The same for the problem's chosen PoS.
  template <typename F>
  static void ForEachLeaf(const Problem& p, F&& f) {
    if (p.best) ForEachLeaf(p, *p.best, p.best_pos, std::forward<F>(f));
  }

  /// The provision's solution now, or the one it had within provision_hold_s (a sighting that
  /// missed a few frames does not end what the helper can provide).
  std::pair<const LocalCoalitionSolution*, int> HeldBest(const Provision& v, double now_s) const {
    if (v.problem.best) return {&*v.problem.best, v.problem.best_pos};
    if (v.recent_best && now_s - v.recent_best_s <= config.provision_hold_s)
      return {&*v.recent_best, v.recent_best_pos};
    return {nullptr, -1};
  }
  /// HeldBest of a provision still in force (committed, or its temporary activation unexpired).
  std::pair<const LocalCoalitionSolution*, int> ActiveBest(const Provision& v, double now_s) const {
    if (!(v.committed || now_s <= v.expires_s)) return {nullptr, -1};
    return HeldBest(v, now_s);
  }

  void FinishSetup(double now_s) {
    Coalition c;
    c.ms_name = ms_name;
    c.task_id = task_id;
    c.formed_at_s = now_s;
    c.quality = 1.0;
    for (const auto& p : problems) {
      c.cost += p.best->cost;
      c.quality *= p.best->quality;
      c.members.insert(p.best->members.begin(), p.best->members.end());
      c.solutions.push_back(TreeOf(p, p.best_pos, *p.best));
      for (const auto& n : c.solutions.back().nodes)
        if (n.kind == SchemaKind::kEsEps) c.constraints.push_back(SensorConstraint{n.schema, n.info});
    }
    c.members.insert(config.robot_id);
    for (auto& p : problems) p.locked = true;
    coalition = c;
    state = State::kExecuting;
    if (stats.coalition_formed_s < 0) stats.coalition_formed_s = now_s;
  }

  void Release(double now_s) {
    if (!coalition) return;
    for (const auto& m : coalition->members) {
      if (m == config.robot_id) continue;
      Send(MakeSetup(SetupMessage::Kind::kRelease, m, 0, task_id, ms_name, now_s));
    }
    coalition.reset();
  }

  void Restart(double now_s, const std::set<std::string>& allowed) {
    Release(now_s);
    restrict_to = allowed;
    if (!restrict_to.empty()) restrict_to.insert(config.robot_id);
    problems.clear();
    for (const auto& part : SplitIndependent(required)) problems.push_back(MakeProblem(part, false));
    first_feasible_s = kNever;
    outstanding.clear();
    distinct = DistinctRequests{};
    state = State::kSearching;
    restart_s = now_s;
  }

  // --- helping -----------------------------------------------------------------------------
  void StepProvisions(double now_s) {
    std::set<std::string> sent_now;  // one broadcast serves every requester of the same instance
    std::map<std::string, const Provision*> evaluated;
    for (auto it = provisions.begin(); it != provisions.end();) {
      Provision& v = it->second;
      if (!v.committed && now_s > v.expires_s) { it = provisions.erase(it); continue; }
      if (v.committed) {
        auto hb = last_heartbeat.find(v.requester);
        if (hb != last_heartbeat.end() && now_s - hb->second > config.helper_timeout_s) {
          const std::string requester = v.requester;
          it = provisions.erase(it);
          bool more = false;
          for (const auto& [k, w] : provisions) more |= w.requester == requester;
          if (!more) ReleaseUpstream(requester, SetupMessage{}, now_s);
          continue;
        }
      }
      // Helpers re-send at the providing rate, and at once when new information arrives
      // (event driven): a solution that becomes feasible is shared without waiting.
      const bool due = now_s - v.last_sent_s >= config.provide_period_s;
      if (!due && !(v.dirty && !v.problem.best)) { ++it; continue; }
      v.dirty = false;
      v.last_sent_s = now_s;
      // Several requesters of the same instance share one evaluation per step.
      const std::string share_key = v.asked.ToString() + "|" + v.requester;
      auto shared = evaluated.find(share_key);
      if (shared != evaluated.end()) {
        v.problem.best = shared->second->problem.best;
        v.problem.best_pos = shared->second->problem.best_pos;
        v.problem.next = std::max(v.problem.next, shared->second->problem.next);
      } else {
        const bool had = v.problem.best.has_value();
        Advance(v.problem, now_s, 1, false, &v.requester);
        evaluated[share_key] = &v;
        if (!had && v.problem.best)
          Debug("can provide " + v.asked.ToString() + " to " + v.requester + " at " + std::to_string(now_s));
      }
      if (v.problem.best) {
        v.recent_best = v.problem.best;
        v.recent_best_pos = v.problem.best_pos;
        v.recent_best_s = now_s;
        auto value = Evaluate(v.problem, v.problem.best_pos, *v.problem.best, v.asked, now_s);
        if (value) {
          InfoMessage m;
          m.utime_us = Micros(now_s);
          m.source = config.robot_id;
          m.info = ToNetwork(BindVariables(v.asked, v.problem.best->binding));
          m.quality = value->quality;
          m.payload = Encode(value->value);
          m.request_id = v.request_id;
          double cost;
          std::set<std::string> members;
          CoalitionOf(*v.problem.best, Observations(now_s), cost, members);
          m.cost = cost;
          m.members.assign(members.begin(), members.end());
          std::string sent_key = m.info.ToString();
          for (const auto& member : m.members) sent_key += "," + member;
          if (sent_now.insert(sent_key).second) Send(m);
        }
      }
      ++it;
    }
  }

  /// A leaf's value and IQ measure now (Def. 4.1.1's inputs): the observation the solution was
  /// built on, looked up afresh; nullopt when it is no longer available or does not decode as
  /// its type's value kind.
  std::optional<EvaluatedInfo> LeafNow(const Observation& o, double now_s) const {
    const std::vector<double>* payload = PayloadOf(o, now_s);
    if (!payload) return std::nullopt;
    auto v = Decode(kinds.Of(o.info.type), *payload);
    if (!v) return std::nullopt;
    double q = 1.0;
    if (o.source == Observation::Source::kSensor) {
      for (const auto& s : sensed)
        if (s.sensor == o.sensor && s.info == o.info) q = s.quality;
    } else if (o.source == Observation::Source::kCommunicated) {
      auto it = received.find(ToNetwork(o.info).ToString() + "@" + o.robot);
      q = it->second.msg.quality * config.communication_scale;
    }
    return EvaluatedInfo{std::move(*v), q};
  }

  /// The one RPS evaluator: instance `target` (a root input) of PoS `pos_index` of `p` bound by
  /// `lcs`, evaluated bottom-up over the solution's tree whatever its shape (any chain of
  /// conversions, any number of hops), each RPS by its registered conversion; its quality is the
  /// product of its leaves' measures now (Def. 4.1.1).
  std::optional<EvaluatedInfo> Evaluate(const Problem& p, int pos_index, const LocalCoalitionSolution& lcs,
                                        const InformationInstance& target, double now_s) const {
    const auto& pos = p.pos[pos_index];
    const auto& nodes = p.space.nodes();
    const auto& needs = p.space.needs();
    std::set<int> chosen(pos.nodes.begin(), pos.nodes.end());
    std::map<int, int> leaf_obs;  // leaf node -> its place in the solution's leaves
    for (size_t k = 0; k < pos.leaves.size(); ++k) leaf_obs[pos.leaves[k]] = static_cast<int>(k);
    std::function<std::optional<EvaluatedInfo>(int)> eval_node = [&](int n) -> std::optional<EvaluatedInfo> {
      const SchemaNode& node = nodes[n];
      if (node.kind == SchemaKind::kRps) {
        std::vector<InfoValue> ins;
        double q = 1.0;
        for (int need : node.needs) {
          int option = -1;
          for (int o : needs[need].options)
            if (chosen.count(o)) option = o;
          if (option < 0) return std::nullopt;
          auto v = eval_node(option);
          if (!v) return std::nullopt;
          q *= v->quality;
          ins.push_back(std::move(v->value));
        }
        auto out = conversions->Apply(robot.rules[node.rule_index], ins);
        if (!out) return std::nullopt;
        return EvaluatedInfo{std::move(*out), q};
      }
      auto it = leaf_obs.find(n);
      if (it == leaf_obs.end()) return std::nullopt;
      return LeafNow(lcs.used[it->second], now_s);
    };
    const SchemaNode& root = nodes[p.space.root()];
    for (int need : root.needs) {
      if (needs[need].info != target) continue;
      for (int o : needs[need].options)
        if (chosen.count(o)) return eval_node(o);
    }
    return std::nullopt;
  }

  /// PoS `pos_index` of `p` bound by `lcs` as a typed tree (this robot named "local").
  SolutionTree TreeOf(const Problem& p, int pos_index, const LocalCoalitionSolution& lcs) const {
    SolutionTree t;
    const auto& pos = p.pos[pos_index];
    const auto& nodes = p.space.nodes();
    const auto& needs = p.space.needs();
    std::set<int> chosen(pos.nodes.begin(), pos.nodes.end());
    std::map<int, int> leaf_obs;
    for (size_t k = 0; k < pos.leaves.size(); ++k) leaf_obs[pos.leaves[k]] = static_cast<int>(k);
    std::function<int(int)> add = [&](int n) -> int {
      const SchemaNode& node = nodes[n];
      const int me = static_cast<int>(t.nodes.size());
      SolutionNode out;
      out.kind = node.kind;
      out.schema = node.kind == SchemaKind::kRps ? robot.rules[node.rule_index].ToString() : node.name;
      out.info = BindVariables(node.output, lcs.binding);
      if (auto it = leaf_obs.find(n); it != leaf_obs.end()) {
        const Observation& o = lcs.used[it->second];
        out.info = o.info;
        if (o.source == Observation::Source::kCommunicated) out.provider = o.robot;
      }
      t.nodes.push_back(std::move(out));
      for (int need : node.needs) {
        for (int o : needs[need].options) {
          if (!chosen.count(o)) continue;
          const int child = add(o);
          t.nodes[me].children.push_back(child);
          break;
        }
      }
      return me;
    };
    add(p.space.root());
    return t;
  }

  void HandleRequest(const RequestMessage& m, double now_s) {
    if (m.requester == config.robot_id) return;
    if (!m.targets.empty() &&
        std::find(m.targets.begin(), m.targets.end(), config.robot_id) == m.targets.end())
      return;
    // The answer to our own outstanding request can not come from the requester's own need.
    for (const auto& asked : LocalizeRequest(RenameEntity(m.info, goal_name, kGoal), config.robot_id)) {
      if (!asked.MentionsLocal()) continue;  // Localness: only what involves this robot
      const std::string key = m.requester + "|" + asked.ToString();
      auto it = provisions.find(key);
      if (it != provisions.end()) {
        it->second.expires_s = std::max(it->second.expires_s, now_s + m.expiry_s);
        it->second.request_id = m.request_id;
        continue;
      }
      Provision v;
      v.requester = m.requester;
      v.request_id = m.request_id;
      v.asked = asked;
      v.problem = MakeProblem({asked}, true);
      v.expires_s = now_s + m.expiry_s;
      provisions.emplace(key, std::move(v));
    }
  }

  void HandleInfo(const InfoMessage& m, double now_s) {
    if (m.source == config.robot_id) return;
    const std::string key = m.info.ToString() + "@" + m.source;
    if (!received.count(key))
      for (auto& [k, v] : provisions) v.dirty = true;
    received[key] = Received{m, now_s};
    // An answer stops the re-sending of the request it answers.
    for (auto it = outstanding.begin(); it != outstanding.end();) {
      if (DistinctRequests::Covers(it->second.msg.info, m.info)) it = outstanding.erase(it);
      else ++it;
    }
  }

  /// A provision committed to `m.sender` that is built on information other robots provide to
  /// this one (a recursive coalition, Def. 3.2.9): asks those robots to commit their provisions
  /// to this robot in turn, so that they do not expire while the requester executes. Their
  /// answers are not awaited (the requester's own set-up already succeeded); a lost request
  /// leaves that provision temporary, as before.
  void SetUpUpstream(const SetupMessage& m, const std::vector<std::string>& keys, double now_s) {
    std::map<std::string, std::vector<InformationInstance>> items;
    for (const auto& k : keys) AddProviders(provisions[k].problem, m.sender, items);
    for (const auto& [provider, list] : items) {
      // setup_id -1: not this robot's own set-up, so the answers are ignored
      SetupMessage r = MakeSetup(SetupMessage::Kind::kRequest, provider, -1, m.task_id, m.ms_name, now_s);
      r.items = list;
      Send(r);
      upstream[m.sender].insert(provider);
      Debug("nested set-up: " + provider + " commits to this robot for " + m.sender);
    }
  }

  void ReleaseUpstream(const std::string& requester, const SetupMessage& m, double now_s) {
    auto it = upstream.find(requester);
    if (it == upstream.end()) return;
    for (const auto& provider : it->second) {
      bool still_needed = false;  // another requester's provision may use the same robot
      for (const auto& [other, robots] : upstream)
        if (other != requester && robots.count(provider)) still_needed = true;
      if (still_needed) continue;
      Send(MakeSetup(SetupMessage::Kind::kRelease, provider, 0, m.task_id, m.ms_name, now_s));
    }
    upstream.erase(it);
  }

  void HandleSetup(const SetupMessage& m, double now_s) {
    if (m.receiver != config.robot_id) return;
    if (m.kind == SetupMessage::Kind::kRequest) {
      bool ok = true;
      std::string missing;  // for the log
      std::vector<std::string> keys;
      for (const auto& item : m.items) {
        const std::string key = m.sender + "|" + ToLocal(item).ToString();
        // (provisions are keyed by requester and the instance asked, in local naming)
        // The item was provided under its localised form; find the provision that produced it.
        // Any provision that yields the item now will do (the requester may have used an answer
        // this robot sent to someone else); it is kept for the requester from now on.
        const Provision* source = nullptr;
        std::pair<const LocalCoalitionSolution*, int> held{nullptr, -1};
        for (auto& [k, v] : provisions) {
          const auto h = HeldBest(v, now_s);
          if (!h.first) continue;
          if (BindVariables(v.asked, h.first->binding) == ToLocal(item)) {
            source = &v;
            held = h;
          }
        }
        if (!source) {
          ok = false;
          missing += " " + item.ToString();
          continue;
        }
        if (!provisions.count(key) || !HeldBest(provisions[key], now_s).first) {
          Provision copy = *source;
          copy.requester = m.sender;
          copy.problem.best = *held.first;  // the next evaluation recomputes it from what is sensed
          copy.problem.best_pos = held.second;
          provisions[key] = std::move(copy);
        }
        keys.push_back(key);
      }
      if (ok) {
        for (const auto& k : keys) provisions[k].committed = true;
        SetUpUpstream(m, keys, now_s);
      }
      Debug(std::string(ok ? "accept " : "reject ") + m.sender + (ok ? "" : ": cannot provide" + missing));
      Send(MakeSetup(ok ? SetupMessage::Kind::kAccept : SetupMessage::Kind::kReject, m.sender, m.setup_id,
                     m.task_id, m.ms_name, now_s));
    } else if (m.kind == SetupMessage::Kind::kRelease) {
      for (auto it = provisions.begin(); it != provisions.end();) {
        if (it->second.requester == m.sender) it = provisions.erase(it);
        else ++it;
      }
      ReleaseUpstream(m.sender, m, now_s);
    } else if (m.setup_id == pending_setup && state == State::kSettingUp) {
      if (m.kind == SetupMessage::Kind::kAccept) {
        awaiting.erase(m.sender);
      } else {
        Debug("rejected by " + m.sender);
        Refuse(m.sender, now_s);
        awaiting.clear();
        state = State::kSearching;
        first_feasible_s = kNever;
      }
    }
  }

  void Resend(double now_s) {
    for (auto it = outstanding.begin(); it != outstanding.end();) {
      OutstandingRequest& o = it->second;
      if (now_s > o.expires_s) {
        it = outstanding.erase(it);
        continue;
      }
      if (now_s >= o.next_send_s) {
        o.msg.utime_us = Micros(now_s);
        Send(o.msg);
        o.backoff_s = std::min(o.backoff_s * 2.0, config.resend_max_s);
        o.next_send_s = now_s + o.backoff_s;
      }
      ++it;
    }
  }

  void Heartbeat(double now_s) {
    if (now_s - last_heartbeat_sent_s < config.heartbeat_period_s) return;
    last_heartbeat_sent_s = now_s;
    HeartbeatMessage h;
    h.utime_us = Micros(now_s);
    h.robot = config.robot_id;
    h.state = !status_override.empty() ? status_override
              : state == State::kIdle ? (provisions.empty() ? "idle" : "helping")
              : state == State::kExecuting ? "executing" : "searching";
    h.task_id = task_id;
    if (coalition) h.members.assign(coalition->members.begin(), coalition->members.end());
    h.x = x;
    h.y = y;
    h.yaw = yaw;
    h.localized = localized;
    h.messages_sent = static_cast<int32_t>(stats.messages_sent + 1);
    h.messages_received = static_cast<int32_t>(stats.messages_received);
    h.messages_dropped = static_cast<int32_t>(stats.messages_dropped);
    Send(h);
  }

  void Dispatch(std::function<void()> f, double now_s) {
    ++stats.messages_received;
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
  impl_->sensed = std::move(values);
  impl_->sensed_at_s = now_s;
}

void CoalitionAgent::SetPose(double x, double y, double yaw, bool localized) {
  impl_->x = x;
  impl_->y = y;
  impl_->yaw = yaw;
  impl_->localized = localized;
}

void CoalitionAgent::StartMs(const std::string& ms_name, const Iis& required, double now_s,
                             const std::string& task_id, const std::set<std::string>& restrict_to) {
  Impl& d = *impl_;
  d.ms_name = ms_name;
  d.task_id = task_id;
  d.required = required;
  d.refused.clear();
  d.evaluate_only = false;
  d.stats.search_started_s = now_s;
  d.stats.coalition_formed_s = -1.0;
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
  if (d.state != State::kSearching || d.problems.empty()) return std::nullopt;
  Coalition c;
  c.ms_name = d.ms_name;
  c.task_id = d.task_id;
  c.quality = 1.0;
  for (const auto& p : d.problems) {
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
  std::set<std::string> members = d.coalition ? d.coalition->members : d.restrict_to;
  d.Restart(now_s, members);
}

void CoalitionAgent::Stop(double now_s) {
  impl_->Release(now_s);
  impl_->problems.clear();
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
  d.distinct.Expire(now_s);
  d.Resend(now_s);
  d.StepProvisions(now_s);
  d.StepMs(now_s);
  d.Heartbeat(now_s);
}

void CoalitionAgent::OnInfo(const InfoMessage& m, double now_s) {
  impl_->Dispatch([this, m, now_s] { impl_->HandleInfo(m, now_s); }, now_s);
}
void CoalitionAgent::OnRequest(const RequestMessage& m, double now_s) {
  impl_->Dispatch([this, m, now_s] { impl_->HandleRequest(m, now_s); }, now_s);
}
void CoalitionAgent::OnSetup(const SetupMessage& m, double now_s) {
  impl_->Dispatch([this, m, now_s] { impl_->HandleSetup(m, now_s); }, now_s);
}
void CoalitionAgent::OnHeartbeat(const HeartbeatMessage& m, double now_s) {
  ++impl_->stats.messages_received;
  impl_->last_heartbeat[m.robot] = now_s;
  impl_->heartbeats[m.robot] = m;
}

void CoalitionAgent::SetGoalName(const std::string& network_name) { impl_->goal_name = network_name; }

InformationInstance CoalitionAgent::ToNetwork(const InformationInstance& info) const { return impl_->ToNetwork(info); }

void CoalitionAgent::SetAPrioriValue(const InformationInstance& info, std::vector<double> payload) {
  impl_->a_priori_values[info.ToString()] = std::move(payload);
}

void CoalitionAgent::SetStatus(const std::string& state_text) { impl_->status_override = state_text; }

std::optional<HeartbeatMessage> CoalitionAgent::LastHeartbeat(const std::string& robot) const {
  auto it = impl_->heartbeats.find(robot);
  if (it == impl_->heartbeats.end()) return std::nullopt;
  return it->second;
}

CoalitionAgent::State CoalitionAgent::state() const { return impl_->state; }
const std::optional<Coalition>& CoalitionAgent::coalition() const { return impl_->coalition; }

std::optional<EvaluatedInfo> CoalitionAgent::Evaluate(const InformationInstance& required,
                                                      double now_s) const {
  const Impl& d = *impl_;
  if (d.state != State::kExecuting) return std::nullopt;
  for (const auto& p : d.problems) {
    if (std::find(p.required.begin(), p.required.end(), required) == p.required.end()) continue;
    if (!p.best) return std::nullopt;
    return d.Evaluate(p, p.best_pos, *p.best, required, now_s);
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

std::vector<InformationInstance> CoalitionAgent::Unsatisfied(double now_s) const {
  const Impl& d = *impl_;
  std::vector<InformationInstance> out;
  const std::vector<Observation> obs = d.Observations(now_s);
  for (const auto& p : d.problems) {
    if (p.best) continue;  // this independent part has an executable solution
    for (const auto& r : p.required) {
      bool direct = false;  // the robot has it itself now (sensed, a priori with a value, received)
      for (const auto& o : obs) {
        if (o.info != r) continue;
        const std::vector<double>* v = d.PayloadOf(o, now_s);
        direct |= o.source != Observation::Source::kAPriori || (v && !v->empty());
      }
      if (!direct) out.push_back(r);
    }
  }
  return out;
}

const ConversionRegistry& CoalitionAgent::conversions() const { return *impl_->conversions; }

std::set<std::string> CoalitionAgent::Helping(double now_s) const {
  std::set<std::string> out;
  for (const auto& [k, v] : impl_->provisions)
    if (impl_->ActiveBest(v, now_s).first) out.insert(v.requester);
  return out;
}

std::vector<SensorConstraint> CoalitionAgent::ProvidedSightings(double now_s) const {
  std::vector<SensorConstraint> out;
  for (const auto& [k, v] : impl_->provisions) {
    const auto held = impl_->ActiveBest(v, now_s);
    if (!held.first) continue;
    Impl::ForEachLeaf(v.problem, *held.first, held.second, [&](const SchemaNode& n, const InformationInstance& inst) {
      if (n.kind != SchemaKind::kEsEps) return;
      for (const auto& c : out) {
        if (c.info == inst && c.sensor == n.name) return;
      }
      out.push_back(SensorConstraint{n.name, inst});
    });
  }
  return out;
}

const AgentStats& CoalitionAgent::stats() const { return impl_->stats; }
AgentStats& CoalitionAgent::mutable_stats() { return impl_->stats; }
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

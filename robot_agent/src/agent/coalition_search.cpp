#include "coalition_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "iq/core/min_iis.hpp"

namespace iq::agent {

CoalitionSearch::CoalitionSearch(const AgentConfig& config, const SolutionSpaceBuilder& builder,
                                 const InfoStore& store, Transport& out, AgentCounters& counters,
                                 RefusedFn refused)
    : config_(config), builder_(builder), store_(store), out_(out), counters_(counters),
      refused_(std::move(refused)) {}

void CoalitionSearch::Restart(double now_s, const std::set<std::string>& allowed) {
  restrict_to = allowed;
  if (!restrict_to.empty()) restrict_to.insert(config_.robot_id);
  problems.clear();
  for (const auto& part : SplitIndependent(required)) problems.push_back(MakeProblem(part, false));
  first_feasible_s = detail::kNever;
  outstanding_.clear();
  distinct_ = DistinctRequests{};
  restart_s = now_s;
}

Problem CoalitionSearch::MakeProblem(const Iis& iis, bool cs_root) const {
  Problem p;
  p.required = iis;
  if (cs_root)
    for (const auto& r : iis.front().referents) p.open_request |= !r.instantiated;
  p.space = cs_root ? builder_.BuildForCs(iis.front()) : builder_.BuildForMs(ms_name, iis);
  std::set<std::string> seen;
  for (auto& s : p.space.PotentialSolutions(config_.max_potential_solutions))
    if (seen.insert(s.leaf_key).second) p.pos.push_back(std::move(s));
  std::set<std::string> leaves;
  for (const auto& pos : p.pos)
    for (int leaf : pos.leaves) {
      const SchemaNode& n = p.space.nodes()[leaf];
      if (n.kind == SchemaKind::kCs && leaves.insert(n.output.ToString()).second) p.cs_leaves.push_back(n.output);
    }
  return p;
}

void CoalitionSearch::ActivateCs(const Problem& p, size_t i, double now_s, int hops) {
  // The MS's search among this robot alone asks nobody (an empty target list would ask
  // everyone).
  if (hops == 0 && restrict_to.size() == 1) return;
  for (int leaf : p.pos[i].leaves) {
    const SchemaNode& n = p.space.nodes()[leaf];
    if (n.kind != SchemaKind::kCs) continue;
    const InformationInstance net = store_.ToNetwork(n.output);
    if (!distinct_.MaySend(net, now_s)) continue;
    distinct_.Record(net, now_s, config_.request_expiry_s);
    RequestMessage m;
    m.utime_us = detail::Micros(now_s);
    m.requester = config_.robot_id;
    m.request_id = next_request_id_++;
    m.info = net;
    for (const auto& r : restrict_to)
      if (r != config_.robot_id) m.targets.push_back(r);
    m.expiry_s = config_.request_expiry_s;
    m.hops = hops;
    out_.Send(m);
    outstanding_[net.ToString()] = OutstandingRequest{m, now_s + config_.resend_initial_s, config_.resend_initial_s,
                                                      now_s + config_.request_expiry_s};
  }
}

bool CoalitionSearch::AboutObject(const InformationInstance& info) const {
  for (const auto& r : info.referents)
    if (builder_.entities().IsObject(r)) return true;
  return false;
}

bool CoalitionSearch::BindsObjectsOnly(const InformationInstance& asked,
                                       const std::map<std::string, std::string>& binding) const {
  for (const auto& r : asked.referents) {
    if (r.instantiated) continue;
    const auto it = binding.find(r.name);
    if (it == binding.end() || !builder_.entities().IsObject(Referent::Entity(it->second))) return false;
  }
  return true;
}

bool CoalitionSearch::Advance(Problem& p, double now_s, int hops, bool count_stats, const std::string* exclude,
                              bool exclude_only_derived, const std::vector<InformationInstance>* only_new) {
  if (p.locked) return false;
  const size_t checked_before = p.next;
  // The next PoS, T_G after the previous one (all of them at once when T_G is 0).
  while (p.next < p.pos.size() && now_s - p.last_check_s >= config_.t_g) {
    ActivateCs(p, p.next, now_s, hops);
    ++p.next;
    if (config_.t_g > 0) p.last_check_s = now_s;
    if (count_stats) counters_.CountPosChecked();
  }
  // A teammate's value whose coalition holds this robot makes every solution that uses it an
  // echo (InfoStore::CoalitionOf), unless it is about an object; one from or built on the
  // requester excluded makes it excluded. Left out before instantiating, so that they are not
  // combined with everything else first (the same solutions remain, in the same order): on a
  // column of 20 most of the relative positions a helper held were built on itself.
  const auto usable = [&](const InfoMessage& m) {
    const bool on_self = std::find(m.members.begin(), m.members.end(), config_.robot_id) != m.members.end();
    if (on_self && !AboutObject(m.info)) return false;
    if (!exclude) return true;
    if (!exclude_only_derived)
      return m.source != *exclude && std::find(m.members.begin(), m.members.end(), *exclude) == m.members.end();
    for (const auto& member : m.members)
      if (m.source == *exclude ? member != *exclude : member == *exclude) return false;
    return true;
  };
  Gathered fresh;
  Gathered* gathered = &fresh;
  if (batch_open_) {
    const std::string key = exclude ? (exclude_only_derived ? "derived:" : "excluded:") + *exclude : "";
    auto it = batch_.find(key);
    if (it == batch_.end()) it = batch_.emplace(key, Gathered{}).first;
    gathered = &it->second;
  }
  if (!gathered->index) {
    gathered->obs = store_.Observations(now_s, restrict_to, usable);
    gathered->index = std::make_unique<ObservationIndex>(gathered->obs);
  }
  const std::vector<Observation>& obs = gathered->obs;
  InstantiationOptions io;
  io.index = gathered->index.get();
  io.communication_scale = config_.communication_scale;
  std::optional<LocalCoalitionSolution> best;
  int best_pos = -1;
  double best_cost = detail::kNever;
  bool best_through_self = false;
  std::map<std::string, std::pair<LocalCoalitionSolution, int>> own;  // by instantiation
  // Information about an object may come back through this robot (what it sensed, composed by a
  // helper); anything else built on this robot is an echo and no solution.
  const auto about_object = [this](const InformationInstance& info) { return AboutObject(info); };
  // Branch and bound (issue 18): only the cheapest solution is wanted unless every
  // instantiation is (the MS's counts of feasible and executable coalitions; a request with a
  // variable, answered with each sighting of an object). A solution costs its PoS's cost plus
  // that of each provider's coalition (InfoStore::CoalitionOf), so nothing costlier than the
  // best so far can win, and the PoSs come in cost order. Not while the best builds on this
  // robot's own sightings: any solution that does not is preferred to it. On a column of 20
  // each helper held about 100 relative positions composed along the column, and instantiating
  // every PoS against all of them was most of the agents' CPU.
  const bool only_best = !count_stats && !p.open_request;
  for (size_t i = 0; i < p.next; ++i) {
    const bool bound = only_best && best && !best_through_self;
    if (bound && p.pos[i].cost > best_cost + 1e-9) break;
    io.cost_bound = bound ? best_cost : std::numeric_limits<double>::infinity();
    if (only_new && i < checked_before) {
      bool may = false;
      for (int leaf : p.pos[i].leaves) {
        const SchemaNode& n = p.space.nodes()[leaf];
        if (n.kind != SchemaKind::kCs) continue;
        for (const auto& info : *only_new) may = may || LeafFits(n.output, info);
      }
      if (!may) continue;  // no solution before, and nothing new it could use
    }
    auto lcs = Instantiate(p.space, p.pos[i], obs, config_.robot_id, io);
    for (auto& s : lcs) {
      double cost;
      std::set<std::string> members;
      bool through_self = false;
      if (!store_.CoalitionOf(s, cost, members, &through_self, about_object) || refused_(members, now_s)) continue;
      if (exclude && (exclude_only_derived ? store_.BuildsOnDerived(s, *exclude) : members.count(*exclude) > 0)) continue;
      if (count_stats) counters_.CountExecutable(members);
      if (p.open_request && members.size() == 1 && BindsObjectsOnly(p.required.front(), s.binding)) {
        const std::string key = BindVariables(p.required.front(), s.binding).ToString();
        auto o = own.find(key);
        if (o == own.end() || cost < o->second.first.cost - 1e-9) {
          LocalCoalitionSolution keep = s;
          keep.members = members;
          keep.cost = cost;
          own[key] = {std::move(keep), static_cast<int>(i)};
        }
      }
      // A solution whose providers build on this robot's own sightings (a helper's fallback,
      // HelperProvisions::Step) is taken only when no other is there: the column of 10 took
      // such cheap chains of relative sightings through itself over its chain of global
      // positions, and ended metres off (docs/results/monitoring.md, "Who localises").
      const bool better = !best || (best_through_self && !through_self) ||
                          (best_through_self == through_self &&
                           (cost < best_cost - 1e-9 || (std::abs(cost - best_cost) <= 1e-9 && s.quality > best->quality)));
      if (better) {
        best_through_self = through_self;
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
      for (const auto& s : Instantiate(p.space, p.pos[i], obs, config_.robot_id, loose)) {
        double cost;
        std::set<std::string> members;
        if (!store_.CoalitionOf(s, cost, members)) continue;
        counters_.CountFeasible(members);
      }
    }
  }
  const bool changed = best_pos != p.best_pos || (best && p.best && best->binding != p.best->binding);
  p.best = best;
  p.best_pos = best_pos;
  p.own_instantiations.clear();
  if (!own.empty()) {
    const std::string best_key = best ? BindVariables(p.required.front(), best->binding).ToString() : "";
    for (auto& [key, v] : own)
      if (key != best_key) p.own_instantiations.push_back(std::move(v));
  }
  return changed;
}

bool CoalitionSearch::AllFeasible() const {
  for (const auto& p : problems)
    if (!p.best) return false;
  return true;
}

bool CoalitionSearch::AllChecked() const {
  bool all_checked = true;
  for (const auto& p : problems) all_checked &= p.next >= p.pos.size();
  return all_checked;
}

bool CoalitionSearch::Asks(const Problem& p, const std::string& key) const {
  if (p.best) return false;
  for (size_t i = 0; i < p.next && i < p.pos.size(); ++i)
    for (int leaf : p.pos[i].leaves) {
      const SchemaNode& n = p.space.nodes()[leaf];
      if (n.kind == SchemaKind::kCs && store_.ToNetwork(n.output).ToString() == key) return true;
    }
  return false;
}

bool CoalitionSearch::MayUse(const Problem& p, const InformationInstance& info) const {
  if (p.next < p.pos.size()) return true;
  for (const auto& leaf : p.cs_leaves)
    if (LeafFits(leaf, info)) return true;
  return false;
}

void CoalitionSearch::Resend(double now_s, const std::function<bool(const std::string&)>& wanted,
                             const std::function<bool(const std::string&)>& renew) {
  for (auto it = outstanding_.begin(); it != outstanding_.end();) {
    OutstandingRequest& o = it->second;
    if (now_s > o.expires_s) {
      // A request that an unsolved problem of the MS still asks for is renewed, not dropped: its PoSs
      // were all activated once, so nothing would ask again, and the helpers' provisions
      // (temporary activations) would lapse for good. On a long column the grand coalition
      // needs more than one expiry period to form; before this the search stalled for ever
      // after 5 s (issue 18: no coalition beyond about 11 robots). Only the MS's own requests
      // (`renew`): every helper renews its provision for the MS robot on each renewal, and
      // renewing helpers' requests too kept provisions nobody needs alive for ever.
      if (renew && renew(it->first)) {
        o.msg.utime_us = detail::Micros(now_s);
        out_.Send(o.msg);
        ++counters_.stats().messages_resent;
        ++counters_.stats().requests_renewed;
        distinct_.Record(o.msg.info, now_s, config_.request_expiry_s);
        o.expires_s = now_s + config_.request_expiry_s;
        o.next_send_s = now_s + o.backoff_s;
        ++it;
        continue;
      }
      it = outstanding_.erase(it);
      continue;
    }
    if (now_s >= o.next_send_s && wanted && !wanted(it->first)) {
      it = outstanding_.erase(it);  // every problem that asked for it is solved
      continue;
    }
    if (now_s >= o.next_send_s) {
      o.msg.utime_us = detail::Micros(now_s);
      out_.Send(o.msg);
      ++counters_.stats().messages_resent;  // the first send is ActivateCs's
      o.backoff_s = std::min(o.backoff_s * 2.0, config_.resend_max_s);
      o.next_send_s = now_s + o.backoff_s;
    }
    ++it;
  }
}

void CoalitionSearch::Answered(const InformationInstance& info) {
  // Only an answer that is the instance asked for ends its re-sending. A request with variable
  // referents (F_G(X)) is for every robot that can provide it: one robot's answer (F_G(r3))
  // says nothing of whether the robot this one needs (the one it sees) heard it; lost to that
  // robot, it would never be asked again (found with 20 % injected loss on the column). Such a
  // request is re-sent with its back-off until it expires.
  for (auto it = outstanding_.begin(); it != outstanding_.end();) {
    if (it->second.msg.info == info) it = outstanding_.erase(it);
    else ++it;
  }
}

}  // namespace iq::agent

#include "iq/core/instantiation.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <set>
#include <unordered_map>

namespace iq {

namespace {

using Binding = std::map<std::string, std::string>;

/// The part of the referent instantiation constraint that does not depend on the binding: `obs`
/// is actual information of the leaf's type, naming the entities the leaf names, and no variable
/// of the leaf stands for `local`.
bool FitsUnboundImpl(const InformationInstance& leaf, const InformationInstance& obs) {
  if (leaf.type != obs.type || leaf.referents.size() != obs.referents.size()) return false;
  for (size_t k = 0; k < leaf.referents.size(); ++k) {
    const Referent& l = leaf.referents[k];
    const Referent& o = obs.referents[k];
    if (!o.instantiated) return false;  // observations are actual information
    if (l.instantiated ? l.name != o.name : o.name == kLocal) return false;
  }
  return true;
}

/// Binds the leaf's variables to `obs` in place, the same label to the same entity (the
/// referent instantiation constraint); the labels it adds are pushed on `added`, so that the
/// caller can undo them. `obs` must fit the leaf (LeafFits). False, with nothing bound, when
/// a label is bound to another entity already.
bool BindInPlace(const InformationInstance& leaf, const InformationInstance& obs, Binding& b,
                 std::vector<Binding::iterator>& added) {
  const size_t mark = added.size();
  for (size_t k = 0; k < leaf.referents.size(); ++k) {
    const Referent& l = leaf.referents[k];
    if (l.instantiated) continue;
    const std::string& o = obs.referents[k].name;
    auto it = b.find(l.name);
    if (it == b.end()) {
      added.push_back(b.emplace(l.name, o).first);
    } else if (it->second != o) {
      while (added.size() > mark) {
        b.erase(added.back());
        added.pop_back();
      }
      return false;
    }
  }
  return true;
}

bool SourceFits(const SchemaNode& leaf, const Observation& o) {
  switch (leaf.kind) {
    case SchemaKind::kEsEps: return o.source == Observation::Source::kSensor && o.sensor == leaf.name;
    case SchemaKind::kCs: return o.source == Observation::Source::kCommunicated;
    case SchemaKind::kAPriori: return o.source == Observation::Source::kAPriori;
    default: return false;
  }
}

}  // namespace

std::vector<LocalCoalitionSolution> Instantiate(const SolutionSpace& space,
                                                const PotentialSolution& pos,
                                                const std::vector<Observation>& observations,
                                                const std::string& local_id,
                                                const InstantiationOptions& options) {
  std::vector<LocalCoalitionSolution> out;
  const auto& nodes = space.nodes();
  // Candidates per leaf: the observations of its source kind and type and, when referents are
  // checked, that fit its named entities (what no binding can change). The leaves are taken in
  // the order of their counts by source and type alone (most constrained first: binding their
  // variables early prunes the rest), so that the solutions come in the same order whatever the
  // filter removed (ties between equal solutions are decided by that order).
  const bool bounded = options.cost_bound < std::numeric_limits<double>::infinity();
  if (bounded && pos.cost > options.cost_bound + 1e-9) return out;
  std::vector<std::vector<int>> candidates(pos.leaves.size());
  std::vector<size_t> typed(pos.leaves.size(), 0);
  std::vector<int> all;
  if (!options.index) {
    all.resize(observations.size());
    for (size_t j = 0; j < all.size(); ++j) all[j] = static_cast<int>(j);
  }
  for (size_t i = 0; i < pos.leaves.size(); ++i) {
    const SchemaNode& leaf = nodes[pos.leaves[i]];
    const std::vector<int>* group = &all;
    if (options.index) {
      const auto source = leaf.kind == SchemaKind::kEsEps ? Observation::Source::kSensor
                          : leaf.kind == SchemaKind::kCs  ? Observation::Source::kCommunicated
                                                          : Observation::Source::kAPriori;
      group = leaf.kind == SchemaKind::kEsEps || leaf.kind == SchemaKind::kCs || leaf.kind == SchemaKind::kAPriori
                  ? &options.index->Of(source, leaf.output.type)
                  : &all;
    }
    for (int j : *group) {
      if (!SourceFits(leaf, observations[j]) || observations[j].info.type != leaf.output.type) continue;
      ++typed[i];
      if (!options.check_referents || FitsUnboundImpl(leaf.output, observations[j].info))
        candidates[i].push_back(static_cast<int>(j));
    }
    if (candidates[i].empty()) return out;  // some required information is not available
  }
  std::vector<size_t> order(pos.leaves.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return typed[a] < typed[b]; });
  // Per leaf and variable position, its candidates by the entity there (in the candidates'
  // order): a leaf whose variable an earlier leaf bound looks only at the candidates naming that
  // entity, the only ones that can bind (issue 18: on a column of 20, trying every relative
  // position of a leaf against the binding was most of a helper's CPU).
  std::vector<std::vector<std::pair<std::string, std::unordered_map<std::string, std::vector<int>>>>> by_entity(
      pos.leaves.size());
  if (options.check_referents)
    for (size_t i = 0; i < pos.leaves.size(); ++i) {
      const InformationInstance& leaf = nodes[pos.leaves[i]].output;
      for (size_t k = 0; k < leaf.referents.size(); ++k) {
        if (leaf.referents[k].instantiated) continue;
        std::unordered_map<std::string, std::vector<int>> m;
        for (int j : candidates[i]) m[observations[j].info.referents[k].name].push_back(j);
        by_entity[i].emplace_back(leaf.referents[k].name, std::move(m));
      }
    }
  const std::vector<int> no_candidates;
  std::vector<int> chosen(pos.leaves.size(), -1);
  Binding b;
  std::vector<Binding::iterator> added;  // labels bound on the way down, undone on the way up
  double cost_so_far = pos.cost;  // with each distinct observation chosen so far
  std::function<void(size_t)> rec = [&](size_t depth) {
    if (out.size() >= options.max_solutions) return;
    if (depth == pos.leaves.size()) {
      LocalCoalitionSolution s;
      s.binding = b;
      s.leaf_observation = chosen;
      for (int j : chosen) s.used.push_back(observations[j]);
      s.cost = pos.cost;
      s.members.insert(local_id);
      std::set<int> distinct(chosen.begin(), chosen.end());
      for (int j : distinct) {
        const Observation& o = observations[j];
        double q = o.quality;
        if (o.source == Observation::Source::kCommunicated) {
          s.members.insert(o.robot);
          q *= options.communication_scale;
        }
        s.quality *= q;
      }
      out.push_back(std::move(s));
      return;
    }
    const size_t i = order[depth];
    const InformationInstance& leaf = nodes[pos.leaves[i]].output;
    // The candidates of the leaf, or those naming the entity a variable of it is bound to.
    const std::vector<int>* list = &candidates[i];
    for (const auto& [label, m] : by_entity[i]) {
      const auto bound = b.find(label);
      if (bound == b.end()) continue;
      const auto it = m.find(bound->second);
      list = it == m.end() ? &no_candidates : &it->second;
      break;
    }
    for (int j : *list) {
      const size_t mark = added.size();
      if (options.check_referents && !BindInPlace(leaf, observations[j].info, b, added)) continue;
      // The same observation counts once (InfoStore::CoalitionOf).
      const bool again = bounded && std::find(chosen.begin(), chosen.end(), j) != chosen.end();
      const double extra = bounded && !again ? observations[j].cost : 0.0;
      if (bounded && cost_so_far + extra > options.cost_bound + 1e-9) {
        while (added.size() > mark) {
          b.erase(added.back());
          added.pop_back();
        }
        continue;
      }
      chosen[i] = j;
      cost_so_far += extra;
      rec(depth + 1);
      cost_so_far -= extra;
      chosen[i] = -1;
      while (added.size() > mark) {
        b.erase(added.back());
        added.pop_back();
      }
      if (out.size() >= options.max_solutions) return;
    }
  };
  rec(0);
  // Every instance of the instantiated solution must still be informative (Sec. 3.2.5 (b)).
  if (!options.check_referents) return out;
  std::vector<LocalCoalitionSolution> valid;
  for (auto& s : out) {
    bool ok = true;
    for (int n : pos.nodes) {
      InformationInstance x = nodes[n].output;
      for (auto& r : x.referents)
        if (!r.instantiated) {
          auto it = s.binding.find(r.name);
          if (it != s.binding.end()) r = Referent::Entity(it->second);
        }
      if (!IsInformative(x)) ok = false;
      // Distinct variables of one rule instance stand for distinct entities.
      std::set<std::string> entities;
      for (const auto& r : nodes[n].rule_variables) {
        const auto it = r.instantiated ? s.binding.end() : s.binding.find(r.name);
        const std::string e = r.instantiated ? r.name : it == s.binding.end() ? "?" + r.name : it->second;
        ok = ok && entities.insert(e).second;
      }
    }
    if (ok) valid.push_back(std::move(s));
  }
  return valid;
}

bool LeafFits(const InformationInstance& leaf, const InformationInstance& obs) { return FitsUnboundImpl(leaf, obs); }

ObservationIndex::ObservationIndex(const std::vector<Observation>& observations) {
  for (size_t j = 0; j < observations.size(); ++j)
    groups_[{static_cast<int>(observations[j].source), observations[j].info.type}].push_back(static_cast<int>(j));
}

const std::vector<int>& ObservationIndex::Of(Observation::Source source, const std::string& type) const {
  const auto it = groups_.find({static_cast<int>(source), type});
  return it == groups_.end() ? none_ : it->second;
}

double CoalitionQuality(const std::vector<double>& local_qualities) {
  double q = 1.0;
  for (double x : local_qualities) q *= x;
  return q;
}

bool DistinctRequests::Covers(const InformationInstance& general,
                              const InformationInstance& specific) {
  if (general.type != specific.type || general.referents.size() != specific.referents.size())
    return false;
  std::map<std::string, Referent> b;
  for (size_t k = 0; k < general.referents.size(); ++k) {
    const Referent& g = general.referents[k];
    const Referent& s = specific.referents[k];
    if (g.instantiated) {
      if (g != s) return false;
      continue;
    }
    auto it = b.find(g.name);
    if (it == b.end()) b.emplace(g.name, s);
    else if (it->second != s) return false;
  }
  return true;
}

bool DistinctRequests::MaySend(const InformationInstance& info, double now_s) const {
  for (const auto& s : sent_)
    if (s.expires_s > now_s && Covers(s.info, info)) return false;
  return true;
}

void DistinctRequests::Record(const InformationInstance& info, double now_s, double ttl_s) {
  sent_.push_back(Sent{info, now_s + ttl_s});
}

size_t DistinctRequests::Expire(double now_s) {
  const size_t before = sent_.size();
  std::vector<Sent> keep;
  for (auto& s : sent_)
    if (s.expires_s > now_s) keep.push_back(std::move(s));
  sent_ = std::move(keep);
  return before - sent_.size();
}

std::vector<InformationInstance> LocalizeRequest(const InformationInstance& info,
                                                 const std::string& self_id) {
  InformationInstance own = info;
  bool mentions_self = false;
  for (auto& r : own.referents)
    if (r.instantiated && r.name == self_id) {
      r = Referent::Entity(kLocal);
      mentions_self = true;
    }
  if (mentions_self || own.MentionsLocal()) return {own};
  std::vector<InformationInstance> out;
  std::set<std::string> done;
  for (size_t k = 0; k < own.referents.size(); ++k) {
    const Referent r = own.referents[k];
    if (r.instantiated || done.count(r.name)) continue;
    done.insert(r.name);
    InformationInstance x = own;
    for (auto& y : x.referents)
      if (!y.instantiated && y.name == r.name) y = Referent::Entity(kLocal);
    out.push_back(std::move(x));
  }
  if (out.empty()) out.push_back(own);
  return out;
}

}  // namespace iq

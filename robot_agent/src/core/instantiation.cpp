#include "iq/core/instantiation.hpp"

#include <algorithm>
#include <functional>
#include <limits>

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
  std::vector<std::vector<int>> candidates(pos.leaves.size());
  std::vector<size_t> typed(pos.leaves.size(), 0);
  for (size_t i = 0; i < pos.leaves.size(); ++i) {
    const SchemaNode& leaf = nodes[pos.leaves[i]];
    for (size_t j = 0; j < observations.size(); ++j) {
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
  std::vector<int> chosen(pos.leaves.size(), -1);
  Binding b;
  std::vector<Binding::iterator> added;  // labels bound on the way down, undone on the way up
  const bool bounded = options.cost_bound < std::numeric_limits<double>::infinity();
  if (bounded && pos.cost > options.cost_bound + 1e-9) return out;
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
    for (int j : candidates[i]) {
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
    }
    if (ok) valid.push_back(std::move(s));
  }
  return valid;
}

bool LeafFits(const InformationInstance& leaf, const InformationInstance& obs) { return FitsUnboundImpl(leaf, obs); }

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

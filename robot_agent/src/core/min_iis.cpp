#include "iq/core/min_iis.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "iq/core/solution_space.hpp"

namespace iq {

namespace {

using Binding = std::map<std::string, Referent>;

/// Binds rule input `pattern` to a concrete element `x` of the set, extending `b`. Distinct rule
/// variables must bind distinct referents, none of them one the rule names (`named`: a rule in a
/// robot's own form, F_G(local) + F_G(Y) + ..., has Y for another robot).
bool Match(const InformationInstance& pattern, const InformationInstance& x, Binding& b,
           const std::vector<Referent>& named) {
  if (pattern.type != x.type || pattern.referents.size() != x.referents.size()) return false;
  for (size_t k = 0; k < pattern.referents.size(); ++k) {
    const Referent& p = pattern.referents[k];
    const Referent& v = x.referents[k];
    if (p.instantiated) {
      if (p != v) return false;
      continue;
    }
    auto it = b.find(p.name);
    if (it != b.end()) {
      if (it->second != v) return false;
      continue;
    }
    for (const auto& kv : b)
      if (kv.second == v) return false;  // injective
    if (std::find(named.begin(), named.end(), v) != named.end()) return false;
    b.emplace(p.name, v);
  }
  return true;
}

InformationInstance Apply(const InformationInstance& pattern, const Binding& b) {
  InformationInstance out = pattern;
  for (auto& r : out.referents)
    if (!r.instantiated) r = b.at(r.name);
  return out;
}

/// Everything one application of `rule` can add to `set`.
void Fire(const Rps& rule, const std::vector<InformationInstance>& set,
          std::set<InformationInstance>& out) {
  std::vector<Referent> named;
  for (const auto& r : rule.output.referents)
    if (r.instantiated) named.push_back(r);
  for (const auto& in : rule.inputs)
    for (const auto& r : in.referents)
      if (r.instantiated) named.push_back(r);
  std::function<void(size_t, Binding&)> rec = [&](size_t i, Binding& b) {
    if (i == rule.inputs.size()) {
      InformationInstance y = Apply(rule.output, b);
      if (IsInformative(y)) out.insert(std::move(y));
      return;
    }
    for (const auto& x : set) {
      Binding nb = b;
      if (Match(rule.inputs[i], x, nb, named)) rec(i + 1, nb);
    }
  };
  Binding b;
  rec(0, b);
}

}  // namespace

Iis PowerSet(const Iis& s, const std::vector<Rps>& rules) {
  std::set<InformationInstance> closure(s.begin(), s.end());
  while (true) {
    std::vector<InformationInstance> current(closure.begin(), closure.end());
    std::set<InformationInstance> added;
    for (const auto& r : rules) Fire(r, current, added);
    size_t before = closure.size();
    closure.insert(added.begin(), added.end());
    if (closure.size() == before) break;
  }
  return Iis(closure.begin(), closure.end());
}

bool Reducible(const Iis& s1, const Iis& s2, const std::vector<Rps>& rules) {
  const Iis p = PowerSet(s1, rules);
  for (const auto& x : s2)
    if (!std::binary_search(p.begin(), p.end(), x)) return false;
  return true;
}

bool SemanticallyEquivalent(const Iis& s1, const Iis& s2, const std::vector<Rps>& rules) {
  return Reducible(s1, s2, rules) && Reducible(s2, s1, rules);
}

bool IsMaxIis(const Iis& s, const std::vector<Rps>& rules) {
  return PowerSet(s, rules).size() == std::set<InformationInstance>(s.begin(), s.end()).size();
}

Iis KernelIis(const Iis& s, const std::vector<Rps>& rules, const Iis& prefer) {
  Iis kernel = PowerSet(s, rules);
  auto preferred = [&](const InformationInstance& x) {
    for (const auto& p : prefer) {
      if (p.type != x.type || p.referents.size() != x.referents.size()) continue;
      bool ok = true;
      for (size_t k = 0; k < p.referents.size() && ok; ++k)
        if (p.referents[k].instantiated && p.referents[k] != x.referents[k]) ok = false;
      if (ok) return true;
    }
    return false;
  };
  // Try to drop non-preferred instances first; keep an instance only if the rest cannot give it.
  std::vector<InformationInstance> order(kernel.begin(), kernel.end());
  std::stable_partition(order.begin(), order.end(),
                        [&](const InformationInstance& x) { return !preferred(x); });
  for (const auto& x : order) {
    Iis rest;
    for (const auto& y : kernel)
      if (y != x) rest.push_back(y);
    const Iis p = PowerSet(rest, rules);
    if (std::binary_search(p.begin(), p.end(), x)) kernel = rest;
  }
  return kernel;
}

Iis ApproximateMinIis(const MsClass& ms_class, const std::vector<Rps>& rules) {
  if (ms_class.implementations.empty()) return {};
  Iis result = PowerSet(ms_class.implementations.front().requires, rules);
  for (size_t i = 1; i < ms_class.implementations.size(); ++i) {
    const Iis p = PowerSet(ms_class.implementations[i].requires, rules);
    Iis inter;
    std::set_intersection(result.begin(), result.end(), p.begin(), p.end(),
                          std::back_inserter(inter));
    result = std::move(inter);
  }
  return result;
}

std::vector<Iis> SplitIndependent(const Iis& s) {
  std::vector<int> parent(s.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  for (size_t i = 0; i < s.size(); ++i)
    for (size_t j = i + 1; j < s.size(); ++j)
      for (const auto& a : s[i].referents)
        for (const auto& b : s[j].referents)
          if (!a.instantiated && !b.instantiated && a.name == b.name)
            parent[find(static_cast<int>(i))] = find(static_cast<int>(j));
  std::vector<Iis> out;
  std::map<int, size_t> slot;
  for (size_t i = 0; i < s.size(); ++i) {
    const int r = find(static_cast<int>(i));
    auto it = slot.find(r);
    if (it == slot.end()) {
      slot[r] = out.size();
      out.push_back({s[i]});
    } else {
      out[it->second].push_back(s[i]);
    }
  }
  return out;
}

}  // namespace iq

namespace iq {

uint64_t CountDistinct(const SolutionSpace& space) {
  std::set<std::string> keys;
  for (const auto& p : space.PotentialSolutions()) keys.insert(p.leaf_key);
  return keys.size();
}

SearchCounts CountSearch(const SolutionSpaceBuilder& builder, const std::string& ms_name,
                         const Iis& iis) {
  SearchCounts c;
  const SolutionSpace joint = builder.BuildForMs(ms_name, iis);
  c.potential = joint.CountPotentialSolutions();
  c.distinct = CountDistinct(joint);
  for (const auto& part : SplitIndependent(iis))
    c.searched_with_independence += CountDistinct(builder.BuildForMs(ms_name, part));
  return c;
}

}  // namespace iq

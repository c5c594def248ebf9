#include "iq/core/solution_space.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

namespace iq {

const char* SchemaKindName(SchemaKind kind) {
  switch (kind) {
    case SchemaKind::kMs: return "MS";
    case SchemaKind::kCsRoot: return "CS-root";
    case SchemaKind::kEsEps: return "EPS";
    case SchemaKind::kRps: return "RPS";
    case SchemaKind::kCs: return "CS";
    case SchemaKind::kAPriori: return "a priori";
  }
  return "?";
}

bool IsInformative(const InformationInstance& info) {
  for (size_t i = 0; i < info.referents.size(); ++i)
    for (size_t j = i + 1; j < info.referents.size(); ++j)
      if (info.referents[i] == info.referents[j]) return false;
  return true;
}

namespace {

using Substitution = std::map<std::string, Referent>;  // rule variable -> need-space referent

/// Unifies a rule/sensor pattern with a required instance. Pattern variables bind to whatever
/// the required instance holds; a pattern entity must meet the same entity. A variable of the
/// required instance is never specialised here: it stays free until information instantiates it
/// (specialising it would silently constrain sibling instances that share the label).
bool Unify(const InformationInstance& pattern, const InformationInstance& target,
           Substitution& subst) {
  if (pattern.type != target.type || pattern.referents.size() != target.referents.size())
    return false;
  for (size_t k = 0; k < pattern.referents.size(); ++k) {
    const Referent& p = pattern.referents[k];
    const Referent& t = target.referents[k];
    if (p.instantiated) {
      if (t != p) return false;
      continue;
    }
    auto it = subst.find(p.name);
    if (it == subst.end()) subst.emplace(p.name, t);
    else if (it->second != t) return false;
  }
  return true;
}

const char* kFreshNames[] = {"X", "Y", "Z", "W", "V", "U", "T", "S", "Q", "P"};

std::string FreshName(int n) {
  const int base = static_cast<int>(sizeof(kFreshNames) / sizeof(kFreshNames[0]));
  if (n < base) return kFreshNames[n];
  return std::string(kFreshNames[n % base]) + std::to_string(n / base);
}

}  // namespace

SolutionSpaceBuilder::SolutionSpaceBuilder(const RobotCapabilities& robot, SchemaCosts costs,
                                           EntityCatalog entities, ReasoningOptions options)
    : robot_(robot), costs_(costs), entities_(std::move(entities)), options_(options) {}

bool SolutionSpaceBuilder::LocalnessSatisfied(const InformationInstance& info) const {
  if (info.MentionsLocal()) return true;
  if (info.referents.empty()) return true;  // e.g. F_M: nobody's in particular
  bool any_instantiated = false;
  for (const auto& r : info.referents) {
    if (r.instantiated) {
      any_instantiated = true;
      if (!entities_.IsObject(r)) return false;
    } else if (options_.lr == LrReading::kAllReferents) {
      return false;
    }
  }
  return any_instantiated;
}

bool SolutionSpaceBuilder::ExternalCommunicationSatisfied(const InformationInstance& info) const {
  for (const auto& r : info.referents)
    if (!r.IsLocal()) return true;
  return false;
}

bool SolutionSpaceBuilder::GiAllows(int rule_index, const InformationInstance& produced,
                                    const std::vector<InformationInstance>& inputs,
                                    const std::vector<PathEntry>& path) const {
  // True when `now` is less general than, or as general as, `before`.
  auto not_more_general = [&](const InformationInstance& now, const InformationInstance& before) {
    if (now.type != before.type) return false;
    if (options_.gi == GiReading::kPositional) {
      const Generality g = CompareGenerality(now, before);
      return g == Generality::kLessGeneral || g == Generality::kSame;
    }
    return now.NumInstantiated() >= before.NumInstantiated();
  };
  for (const auto& e : path) {
    if (options_.gi_scope == GiScope::kSameRps && e.rule_index != rule_index) continue;
    if (options_.gi_target == GiTarget::kOutput) {
      if (not_more_general(produced, e.produced)) return false;
    } else {
      for (const auto& now : inputs)
        for (const auto& before : e.inputs)
          if (not_more_general(now, before)) return false;
    }
  }
  return true;
}

/// Generates variable labels unique within one space and unused by its requirement.
struct SolutionSpaceBuilder::FreshLabels {
  std::set<std::string> used;
  int next{0};
  std::string Next() {
    std::string name;
    do name = FreshName(next++);
    while (used.count(name));
    return name;
  }
};

int SolutionSpaceBuilder::Expand(SolutionSpace& space, const InformationInstance& info,
                                 std::vector<PathEntry>& path, FreshLabels& fresh) const {
  const int need_index = static_cast<int>(space.needs_.size());
  space.needs_.push_back(NeedNode{info, {}});
  auto add_leaf = [&](SchemaKind kind, const std::string& name, double cost) {
    SchemaNode n;
    n.kind = kind;
    n.name = name;
    n.output = info;
    n.cost = cost;
    space.needs_[need_index].options.push_back(static_cast<int>(space.nodes_.size()));
    space.nodes_.push_back(std::move(n));
  };

  // Information given a priori: a dummy sensor of cost 0.
  for (const auto& known : robot_.a_priori) {
    if (known == info) {
      add_leaf(SchemaKind::kAPriori, "a priori", costs_.a_priori);
      if (options_.a_priori_exclusive) return need_index;
    }
  }

  if (LocalnessSatisfied(info)) {
    for (const auto& sensor : robot_.sensors) {
      for (const auto& pattern : sensor.yields) {
        Substitution s;
        if (Unify(pattern, info, s) && IsInformative(info))
          add_leaf(SchemaKind::kEsEps, sensor.name, sensor.cost.value_or(costs_.es_eps));
      }
    }
    for (size_t ri = 0; ri < robot_.rules.size(); ++ri) {
      const Rps& rule = robot_.rules[ri];
      Substitution s;
      if (!Unify(rule.output, info, s)) continue;
      // Populate the instantiations of the rule from the label; free rule variables get fresh
      // labels unique in this space.
      std::vector<InformationInstance> inputs;
      bool ok = true;
      for (const auto& in : rule.inputs) {
        InformationInstance x = in;
        for (auto& r : x.referents) {
          if (r.instantiated) continue;
          auto it = s.find(r.name);
          if (it == s.end()) it = s.emplace(r.name, Referent::Variable(fresh.Next())).first;
          r = it->second;
        }
        if (!IsInformative(x)) ok = false;
        inputs.push_back(std::move(x));
      }
      if (!ok) continue;
      if (!GiAllows(static_cast<int>(ri), info, inputs, path)) continue;
      if (space.nodes_.size() > options_.max_nodes)
        throw std::runtime_error("solution space exceeds " + std::to_string(options_.max_nodes) +
                                 " nodes; check the rule set");
      // Remember sizes so a dead branch (an input nobody can provide) is cut off whole.
      const size_t nodes_mark = space.nodes_.size(), needs_mark = space.needs_.size();
      const int node_index = static_cast<int>(space.nodes_.size());
      SchemaNode n;
      n.kind = SchemaKind::kRps;
      n.name = rule.ToString();
      n.output = info;
      n.cost = costs_.rps;
      n.rule_index = static_cast<int>(ri);
      for (const auto& [var, ref] : s) n.rule_variables.push_back(ref);
      space.nodes_.push_back(std::move(n));
      path.push_back(PathEntry{static_cast<int>(ri), info, inputs});
      bool alive = true;
      std::vector<int> needs;
      for (const auto& x : inputs) {
        const int child = Expand(space, x, path, fresh);
        if (space.needs_[child].options.empty()) { alive = false; break; }
        needs.push_back(child);
      }
      path.pop_back();
      if (!alive) {
        space.nodes_.resize(nodes_mark);
        space.needs_.resize(needs_mark);
        continue;
      }
      space.nodes_[node_index].needs = std::move(needs);
      space.needs_[need_index].options.push_back(node_index);
    }
  }

  if (robot_.can_communicate && ExternalCommunicationSatisfied(info))
    add_leaf(SchemaKind::kCs, "CS", costs_.cs);
  return need_index;
}

SolutionSpace SolutionSpaceBuilder::Build(SchemaKind root_kind, const std::string& name,
                                          const Iis& iis, double root_cost) const {
  SolutionSpace space;
  SchemaNode root;
  root.kind = root_kind;
  root.name = name;
  root.cost = root_cost;
  if (root_kind == SchemaKind::kCsRoot && !iis.empty()) root.output = iis.front();
  space.nodes_.push_back(root);
  space.root_ = 0;
  // Fresh labels must not collide with the labels of the requirement.
  FreshLabels fresh;
  for (const auto& x : iis)
    for (const auto& r : x.referents)
      if (!r.instantiated) fresh.used.insert(r.name);
  std::vector<int> needs;
  for (const auto& x : iis) {
    std::vector<PathEntry> path;
    needs.push_back(Expand(space, x, path, fresh));
  }
  space.nodes_[0].needs = std::move(needs);
  return space;
}

SolutionSpace SolutionSpaceBuilder::BuildForMs(const std::string& ms_name, const Iis& iis) const {
  return Build(SchemaKind::kMs, ms_name, iis, costs_.ms);
}

SolutionSpace SolutionSpaceBuilder::BuildForCs(const InformationInstance& info) const {
  return Build(SchemaKind::kCsRoot, "CS", Iis{info}, costs_.cs);
}

uint64_t SolutionSpace::CountPotentialSolutions() const {
  constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();
  std::function<uint64_t(int)> count_node, count_need;
  count_need = [&](int need) -> uint64_t {
    uint64_t total = 0;
    for (int o : needs_[need].options) {
      const uint64_t c = count_node(o);
      total = (kMax - total < c) ? kMax : total + c;
    }
    return total;
  };
  count_node = [&](int node) -> uint64_t {
    uint64_t product = 1;
    for (int need : nodes_[node].needs) {
      const uint64_t c = count_need(need);
      if (c == 0) return 0;
      product = (product > kMax / c) ? kMax : product * c;
    }
    return product;
  };
  return count_node(root_);
}

std::string SolutionSpace::LeafLabel(int node) const {
  const SchemaNode& n = nodes_[node];
  switch (n.kind) {
    case SchemaKind::kEsEps: return "EPS(" + n.name + "): " + n.output.ToString();
    case SchemaKind::kCs: return "CS: " + n.output.ToString();
    case SchemaKind::kAPriori: return "a priori: " + n.output.ToString();
    default: return std::string(SchemaKindName(n.kind)) + ": " + n.output.ToString();
  }
}

namespace {

/// A leaf reduced to what its canonical key depends on: the rank of its text with variables
/// masked, and its variables slot by slot.
struct CodedLeaf {
  int masked_rank{0};
  std::vector<std::string> vars;
};

/// The canonical key of a set of leaves under renaming of variables: the smallest sorted,
/// de-duplicated list of (masked rank, variable numbers) over the renamings that can matter.
/// Variables are first split into classes by colour refinement (where they occur, and with which
/// classes), so only permutations inside a class are tried (at most 5040 renamings).
std::string CanonicalKeyOf(const std::vector<CodedLeaf>& leaves) {
  std::vector<std::string> vars;
  std::vector<std::pair<int, size_t>> by_mask;
  for (size_t i = 0; i < leaves.size(); ++i) by_mask.emplace_back(leaves[i].masked_rank, i);
  std::sort(by_mask.begin(), by_mask.end());
  for (const auto& bm : by_mask)
    for (const auto& v : leaves[bm.second].vars)
      if (std::find(vars.begin(), vars.end(), v) == vars.end()) vars.push_back(v);
  auto var_index = [&](const std::string& v) {
    return static_cast<int>(std::find(vars.begin(), vars.end(), v) - vars.begin());
  };
  std::vector<int> cls(vars.size(), 0);
  for (size_t round = 0; round <= vars.size(); ++round) {
    std::vector<std::vector<int>> sig(vars.size());
    for (size_t v = 0; v < vars.size(); ++v) sig[v].push_back(cls[v]);
    for (const auto& leaf : leaves) {
      for (size_t slot = 0; slot < leaf.vars.size(); ++slot) {
        auto& s = sig[var_index(leaf.vars[slot])];
        s.push_back(-1);
        s.push_back(leaf.masked_rank);
        s.push_back(static_cast<int>(slot));
        for (const auto& other : leaf.vars) s.push_back(cls[var_index(other)]);
      }
    }
    for (auto& s : sig) std::sort(s.begin() + 1, s.end());
    std::vector<std::vector<int>> uniq = sig;
    std::sort(uniq.begin(), uniq.end());
    uniq.erase(std::unique(uniq.begin(), uniq.end()), uniq.end());
    std::vector<int> next(vars.size());
    for (size_t v = 0; v < vars.size(); ++v)
      next[v] = static_cast<int>(std::lower_bound(uniq.begin(), uniq.end(), sig[v]) - uniq.begin());
    const bool stable = std::set<int>(next.begin(), next.end()).size() ==
                        std::set<int>(cls.begin(), cls.end()).size();
    cls = std::move(next);
    if (stable) break;
  }
  std::vector<int> perm(vars.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::stable_sort(perm.begin(), perm.end(), [&](int a, int b) { return cls[a] < cls[b]; });
  std::vector<std::pair<size_t, size_t>> groups;
  for (size_t i = 0; i < perm.size();) {
    size_t j = i + 1;
    while (j < perm.size() && cls[perm[j]] == cls[perm[i]]) ++j;
    groups.emplace_back(i, j);
    i = j;
  }
  std::vector<int> name_of(vars.size());
  auto render = [&]() {
    std::vector<std::vector<int>> items;
    for (const auto& leaf : leaves) {
      std::vector<int> item{leaf.masked_rank};
      for (const auto& v : leaf.vars) item.push_back(name_of[var_index(v)]);
      items.push_back(std::move(item));
    }
    std::sort(items.begin(), items.end());
    items.erase(std::unique(items.begin(), items.end()), items.end());
    std::vector<int> flat;
    for (const auto& it : items) {
      flat.push_back(-1);
      flat.insert(flat.end(), it.begin(), it.end());
    }
    return flat;
  };
  std::vector<int> best;
  size_t budget = 5040;
  std::function<void(size_t)> rec = [&](size_t g) {
    if (budget == 0) return;
    if (g == groups.size()) {
      --budget;
      for (size_t i = 0; i < perm.size(); ++i) name_of[perm[i]] = static_cast<int>(i);
      std::vector<int> key = render();
      if (best.empty() || key < best) best = std::move(key);
      return;
    }
    auto b = perm.begin() + groups[g].first, e = perm.begin() + groups[g].second;
    std::sort(b, e);
    do rec(g + 1);
    while (std::next_permutation(b, e) && budget > 0);
  };
  rec(0);
  std::string key;
  for (int x : best) {
    if (x == -1) {
      key += ';';
    } else {
      key += std::to_string(x);
      key += ',';
    }
  }
  return key;
}

/// Text of an instance with its variables masked, behind `prefix`.
std::string MaskedText(const std::string& prefix, const InformationInstance& x) {
  std::string m = prefix + x.type + "(";
  for (const auto& r : x.referents) m += (r.instantiated ? r.name : "?") + ",";
  return m + ")";
}

std::vector<std::string> VarsOf(const InformationInstance& x) {
  std::vector<std::string> v;
  for (const auto& r : x.referents)
    if (!r.instantiated) v.push_back(r.name);
  return v;
}

}  // namespace

std::string CanonicalLeafKey(std::vector<InformationInstance> instances,
                             const std::vector<std::string>& prefixes) {
  std::vector<std::string> masked;
  for (size_t i = 0; i < instances.size(); ++i) masked.push_back(MaskedText(prefixes[i], instances[i]));
  std::vector<std::string> sorted = masked;
  std::sort(sorted.begin(), sorted.end());
  std::vector<CodedLeaf> leaves;
  for (size_t i = 0; i < instances.size(); ++i)
    leaves.push_back(CodedLeaf{static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), masked[i]) -
                                                sorted.begin()),
                               VarsOf(instances[i])});
  // The ranks stand for the masked texts; spell them out so keys compare across calls.
  std::string key = CanonicalKeyOf(leaves);
  std::string out;
  for (const auto& s : sorted) out += s + "|";
  return out + key;
}

std::vector<PotentialSolution> SolutionSpace::PotentialSolutions(size_t limit, bool leaf_keys) const {
  struct Partial {
    std::vector<int> nodes;
    double cost;
  };
  std::function<std::vector<Partial>(int)> of_node, of_need;
  of_need = [&](int need) {
    std::vector<Partial> out;
    for (int o : needs_[need].options) {
      auto v = of_node(o);
      out.insert(out.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
    }
    return out;
  };
  of_node = [&](int node) {
    std::vector<Partial> acc{Partial{{node}, nodes_[node].cost}};
    for (int need : nodes_[node].needs) {
      auto alts = of_need(need);
      std::vector<Partial> next;
      next.reserve(acc.size() * alts.size());
      for (const auto& a : acc)
        for (const auto& b : alts) {
          Partial p{a.nodes, a.cost + b.cost};
          p.nodes.insert(p.nodes.end(), b.nodes.begin(), b.nodes.end());
          next.push_back(std::move(p));
        }
      acc = std::move(next);
      if (acc.empty()) break;
    }
    return acc;
  };
  // Per leaf node, computed once: the rank of its text with variables masked, and its
  // variables. Distinct potential solutions are those "requiring the same set of information
  // instances" (Sec. 7.1.1): the key is the set of leaf instances, whatever their sources.
  std::vector<int> masked_rank(nodes_.size(), -1);
  std::vector<CodedLeaf> coded(nodes_.size());
  {
    std::vector<std::string> masked(nodes_.size());
    std::vector<std::string> texts;
    for (size_t n = 0; n < nodes_.size(); ++n) {
      const auto k = nodes_[n].kind;
      if (k != SchemaKind::kEsEps && k != SchemaKind::kCs && k != SchemaKind::kAPriori) continue;
      masked[n] = MaskedText("", nodes_[n].output);
      texts.push_back(masked[n]);
    }
    std::sort(texts.begin(), texts.end());
    texts.erase(std::unique(texts.begin(), texts.end()), texts.end());
    for (size_t n = 0; n < nodes_.size(); ++n) {
      if (masked[n].empty()) continue;
      masked_rank[n] = static_cast<int>(std::lower_bound(texts.begin(), texts.end(), masked[n]) - texts.begin());
      coded[n] = CodedLeaf{masked_rank[n], VarsOf(nodes_[n].output)};
    }
  }
  std::vector<PotentialSolution> out;
  for (auto& p : of_node(root_)) {
    PotentialSolution s;
    s.nodes = std::move(p.nodes);
    s.cost = p.cost;
    for (int n : s.nodes)
      if (masked_rank[n] >= 0) s.leaves.push_back(n);
    if (leaf_keys) {
      std::vector<CodedLeaf> leaves;
      for (int n : s.leaves) leaves.push_back(coded[n]);
      s.leaf_key = CanonicalKeyOf(leaves);
    }
    out.push_back(std::move(s));
  }
  std::stable_sort(out.begin(), out.end(), [](const PotentialSolution& a,
                                              const PotentialSolution& b) {
    if (a.cost != b.cost) return a.cost < b.cost;
    return a.leaf_key < b.leaf_key;
  });
  if (out.size() > limit) out.resize(limit);
  return out;
}

std::string SolutionSpace::ToTree() const {
  std::ostringstream os;
  std::function<void(int, int)> node_fn, need_fn;
  node_fn = [&](int node, int depth) {
    const SchemaNode& n = nodes_[node];
    os << std::string(depth * 2, ' ') << SchemaKindName(n.kind);
    if (n.kind == SchemaKind::kEsEps) os << "(" << n.name << ")";
    if (n.kind == SchemaKind::kRps || n.kind == SchemaKind::kMs) os << " " << n.name;
    else os << " " << n.output.ToString();
    os << "  [cost " << n.cost << "]\n";
    for (int need : n.needs) need_fn(need, depth + 1);
  };
  need_fn = [&](int need, int depth) {
    const NeedNode& n = needs_[need];
    os << std::string(depth * 2, ' ') << "needs " << n.info.ToString();
    if (n.options.size() > 1) os << "  (tOR, " << n.options.size() << " options)";
    os << "\n";
    for (int o : n.options) node_fn(o, depth + 1);
  };
  node_fn(root_, 0);
  return os.str();
}

std::string SolutionSpace::ToDot() const {
  std::ostringstream os;
  auto esc = [](std::string s) {
    std::string out;
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out;
  };
  os << "digraph solution_space {\n  rankdir=BT;\n  node [fontname=\"Helvetica\"];\n";
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const SchemaNode& n = nodes_[i];
    std::string label = SchemaKindName(n.kind);
    if (n.kind == SchemaKind::kEsEps) label += "(" + n.name + ")";
    label += n.kind == SchemaKind::kRps || n.kind == SchemaKind::kMs ? "\\n" + esc(n.name)
                                                                     : "\\n" + n.output.ToString();
    os << "  s" << i << " [shape=box,label=\"" << label << "\"];\n";
  }
  for (size_t j = 0; j < needs_.size(); ++j) {
    const NeedNode& n = needs_[j];
    os << "  t" << j << " [shape=ellipse,label=\"tOR\\n" << n.info.ToString() << "\"];\n";
    for (int o : n.options) os << "  s" << o << " -> t" << j << ";\n";
  }
  for (size_t i = 0; i < nodes_.size(); ++i)
    for (int need : nodes_[i].needs) os << "  t" << need << " -> s" << i << ";\n";
  os << "}\n";
  return os.str();
}

}  // namespace iq

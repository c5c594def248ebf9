#include "problem.hpp"

#include <functional>
#include <set>

namespace iq::agent {

std::optional<EvaluatedInfo> EvaluateSolution(const Problem& p, int pos_index, const LocalCoalitionSolution& lcs,
                                              const InformationInstance& target, double now_s,
                                              const InfoStore& store, const ConversionRegistry& conversions,
                                              const std::vector<Rps>& rules) {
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
      auto out = conversions.Apply(rules[node.rule_index], ins);
      if (!out) return std::nullopt;
      return EvaluatedInfo{std::move(*out), q};
    }
    auto it = leaf_obs.find(n);
    if (it == leaf_obs.end()) return std::nullopt;
    return store.LeafNow(lcs.used[it->second], now_s);
  };
  const SchemaNode& root = nodes[p.space.root()];
  for (int need : root.needs) {
    if (needs[need].info != target) continue;
    for (int o : needs[need].options)
      if (chosen.count(o)) return eval_node(o);
  }
  return std::nullopt;
}

SolutionTree TreeOf(const Problem& p, int pos_index, const LocalCoalitionSolution& lcs,
                    const std::vector<Rps>& rules) {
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
    out.schema = node.kind == SchemaKind::kRps ? rules[node.rule_index].ToString() : node.name;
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

void AddProviders(const Problem& p, const std::string& skip, const InfoStore& store,
                  std::map<std::string, std::vector<InformationInstance>>& items) {
  if (!p.best) return;
  const auto& leaves = p.pos[p.best_pos].leaves;
  for (size_t k = 0; k < leaves.size() && k < p.best->used.size(); ++k) {
    const Observation& o = p.best->used[k];
    if (o.source == Observation::Source::kCommunicated && o.robot != store.robot_id() && o.robot != skip)
      items[o.robot].push_back(store.ToNetwork(o.info));
  }
}

}  // namespace iq::agent

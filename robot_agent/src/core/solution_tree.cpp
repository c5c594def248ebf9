#include "iq/core/solution_tree.hpp"

#include <functional>

namespace iq {

std::vector<std::string> SolutionTree::LeafLabels() const {
  std::vector<std::string> out;
  for (const auto& n : nodes) {
    if (!n.children.empty() || n.kind == SchemaKind::kMs || n.kind == SchemaKind::kCsRoot) continue;
    std::string label = SchemaKindName(n.kind);
    if (n.kind == SchemaKind::kEsEps) label += "(" + n.schema + ")";
    out.push_back(label + ": " + n.info.ToString());
  }
  return out;
}

std::string SolutionTree::ToString() const {
  std::function<std::string(int)> text = [&](int i) {
    const SolutionNode& n = nodes[i];
    std::string s = n.kind == SchemaKind::kMs || n.kind == SchemaKind::kCsRoot
                        ? std::string(SchemaKindName(n.kind)) + " " + n.schema
                        : std::string(SchemaKindName(n.kind)) + ": " + n.info.ToString();
    if (!n.provider.empty()) s += "@" + n.provider;
    if (n.children.empty()) return s;
    s += " <- [";
    for (size_t k = 0; k < n.children.size(); ++k) s += (k ? ", " : "") + text(n.children[k]);
    return s + "]";
  };
  return nodes.empty() ? std::string() : text(0);
}

SolutionTree RenameEntities(SolutionTree t, const std::string& from, const std::string& to) {
  for (auto& n : t.nodes) {
    n.info = RenameEntity(n.info, from, to);
    if (n.provider == from) n.provider = to;
  }
  return t;
}

}  // namespace iq

#pragma once
/// @file
/// One reasoning problem of Alg. 2 and what is done with its chosen solution: the typed tree
/// (Def. 3.2.7-3.2.9) and the one RPS evaluator (Def. 4.1.1) (private header of iq_agent).

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agent_util.hpp"
#include "info_store.hpp"
#include "iq/core/conversions.hpp"
#include "iq/core/instantiation.hpp"
#include "iq/core/solution_space.hpp"
#include "iq/core/solution_tree.hpp"

namespace iq::agent {

/// One reasoning problem: an independent set of required instances for the MS (Alg. 6), or one
/// instance a teammate asked for (a CS root). Alg. 2 runs over its ordered potential solutions.
struct Problem {
  Iis required;
  SolutionSpace space;
  std::vector<PotentialSolution> pos;  ///< distinct PoSs in cost order
  size_t next{0};                      ///< PoSs [0, next) are checked
  double last_check_s{-detail::kNever};
  // Best current local coalition solution.
  std::optional<LocalCoalitionSolution> best;
  int best_pos{-1};
  bool locked{false};  ///< set up: keep this solution (its values still come fresh)
  /// A teammate's request (CS root) whose instance has variables (F_R(X, local)) asks for every
  /// instantiation: besides `best`, the cheapest solution of each other instantiation with an
  /// object (a target, a box) that rests on this robot's own information alone (its
  /// sightings), with its PoS index. Objects only: instantiations with teammates too gave
  /// the column of 10 cheap chains through long sightings, metres off (docs/results/monitoring.md).
  bool open_request{false};  ///< a CS root whose instance has a variable (set by MakeProblem)
  std::vector<std::pair<LocalCoalitionSolution, int>> own_instantiations;
  /// The distinct outputs of the communicated leaves of every PoS (set by MakeProblem; what
  /// CoalitionSearch::MayUse matches a teammate's new information against).
  std::vector<InformationInstance> cs_leaves;
};

/// PoS `pos_index` of `p` bound by `lcs` as a typed tree (Def. 3.2.7-3.2.9; this robot named
/// "local"). `rules`: the robot's rules the RPS nodes index.
SolutionTree TreeOf(const Problem& p, int pos_index, const LocalCoalitionSolution& lcs,
                    const std::vector<Rps>& rules);

/// The one RPS evaluator: instance `target` (a root input) of PoS `pos_index` of `p` bound by
/// `lcs`, evaluated bottom-up over the solution's tree whatever its shape (any chain of
/// conversions, any number of hops), each RPS by its registered conversion; its quality is the
/// product of its leaves' measures now (Def. 4.1.1), the leaves looked up afresh in `store`.
std::optional<EvaluatedInfo> EvaluateSolution(const Problem& p, int pos_index, const LocalCoalitionSolution& lcs,
                                              const InformationInstance& target, double now_s,
                                              const InfoStore& store, const ConversionRegistry& conversions,
                                              const std::vector<Rps>& rules);

/// The communicated leaves of a solved problem, per providing robot (network naming), except
/// those from `skip`: what a set-up asks each provider to keep providing (Sec. 3.2.6).
void AddProviders(const Problem& p, const std::string& skip, const InfoStore& store,
                  std::map<std::string, std::vector<InformationInstance>>& items);

/// Calls f(node, instantiated output) for every leaf of PoS `pos_index` of `p` bound by `lcs`.
template <typename F>
void ForEachLeaf(const Problem& p, const LocalCoalitionSolution& lcs, int pos_index, F&& f) {
  if (pos_index < 0) return;
  const auto& pos = p.pos[pos_index];
  for (size_t k = 0; k < pos.leaves.size(); ++k) {
    const SchemaNode& n = p.space.nodes()[pos.leaves[k]];
    f(n, BindVariables(n.output, lcs.binding));
  }
}

}  // namespace iq::agent

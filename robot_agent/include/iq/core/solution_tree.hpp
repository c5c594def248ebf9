#pragma once
/// @file
/// A coalition solution as a typed tree (Def. 3.2.7-3.2.9): the MS root, the RPSs and the
/// information sources (EPS, CS, a priori) with their instances bound to entities. What the agent
/// sets up, executes and sends in set-up requests; text is only rendered from it, never parsed.

#include <string>
#include <vector>

#include "iq/core/information.hpp"
#include "iq/core/schema.hpp"

namespace iq {

/// One node of a coalition solution as a typed tree (Def. 3.2.7-3.2.9): the MS root, the RPSs
/// and the information sources (EPS, CS, a priori) with their instances bound to entities.
struct SolutionNode {
  SchemaKind kind{SchemaKind::kMs};
  std::string schema;          ///< MS name, sensor name (EPS) or rule text (RPS)
  InformationInstance info;    ///< bound; this robot named "local" (network naming on the wire); unset for the MS root
  std::string provider;        ///< CS: the robot that provides it
  std::vector<int> children;   ///< inputs, as indices into SolutionTree::nodes
};

/// A local coalition solution as a tree; nodes[0] is the root.
struct SolutionTree {
  std::vector<SolutionNode> nodes;
  /// Display labels of the leaves, e.g. "CS: F_G(r2)", "EPS(fiducial): F_R(r2, local)". For
  /// people (logs, report.json, DOT) only: no code path reads them back.
  std::vector<std::string> LeafLabels() const;
  /// One line, e.g. "MS goto-global <- [F_R(goal, local) <- RPS ... <- CS: F_G(r2)@r2 ...]".
  std::string ToString() const;
};

/// The network form of `t`: "local" renamed `self` (for set-up messages), or back.
SolutionTree RenameEntities(SolutionTree t, const std::string& from, const std::string& to);

}  // namespace iq

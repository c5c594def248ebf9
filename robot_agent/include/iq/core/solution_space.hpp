#pragma once
/// @file
/// Solution spaces and potential solutions (Zhang 2012, Sec. 3.2.3 - 3.2.8, Algorithm 1).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "iq/core/information.hpp"
#include "iq/core/schema.hpp"

namespace iq {

/// How the Generality Imposition constraint compares an instance with the instance the same
/// RPS produced downstream (see docs/solution_counts.md for what each reading yields).
enum class GiReading {
  /// Def. 3.2.3 position by position: prohibit when the new instance is less general than, or
  /// as general as, the downstream one. F_R(local, X) and F_R(X, local) are incomparable.
  kPositional,
  /// Compare only the number of instantiated referents: prohibit when the new instance has at
  /// least as many. F_R(local, X) and F_R(X, local) then have equal generality.
  kInstantiatedCount,
};

/// Which downstream RPS nodes the Generality Imposition constraint compares with.
enum class GiScope {
  /// Only nodes of the same RPS ("prohibit the use of the same RPS", Sec. 3.2.3, literally).
  kSameRps,
  /// Every RPS node producing the same type (the loop argument in the proof of Lemma 3.2.2).
  kAnyRps,
};

/// What the Generality Imposition constraint compares: the instance an RPS produces, or the
/// instances it converts (its inputs), against those of the same RPS downstream.
enum class GiTarget {
  kOutput,  ///< compare the produced instance with the downstream produced instance
  kInputs,  ///< compare each converted input with the downstream inputs of the same type
};

/// How the object exception of the Localness in Reasoning constraint reads.
enum class LrReading {
  /// "all referents instantiated to non-robot entities" (the text, literally).
  kAllReferents,
  /// every instantiated referent is a non-robot entity (variables allowed).
  kInstantiatedReferents,
};

/// Options of Algorithm 1.
struct ReasoningOptions {
  GiReading gi{GiReading::kPositional};
  // The default reading compares the produced instance with every RPS node of the same type
  // downstream (the loop of the proof of Lemma 3.2.2); it reproduces all of Table 7.5. The
  // literal reading (kSameRps, kInputs) reproduces Table 7.2. See docs/solution_counts.md.
  GiScope gi_scope{GiScope::kAnyRps};
  GiTarget gi_target{GiTarget::kOutput};
  LrReading lr{LrReading::kAllReferents};
  /// When a required instance equals a-priori information, use only the a-priori source.
  bool a_priori_exclusive{true};
  /// Hard cap on schema nodes in one space, against runaway rule sets.
  size_t max_nodes{2'000'000};
};

/// A schema node of the and-or tree. Its inputs are tOR need nodes, one per input instance.
struct SchemaNode {
  SchemaKind kind{SchemaKind::kMs};
  std::string name;            ///< sensor name, rule text or MS name
  InformationInstance output;  ///< instance it provides (unset for an MS root)
  double cost{0.0};
  int rule_index{-1};          ///< index into the robot's rules for an RPS
  std::vector<int> needs;      ///< indices of NeedNodes (the node's inputs)
  /// An RPS: what each of the rule's variables stands for in this instance (an entity or a label
  /// of the space). Distinct variables of one rule stand for distinct entities: an instantiation
  /// binding two of them to one entity is no solution (F_G(X) + F_G(Y) + F_B(Z, X) + F_B(Z, Y)
  /// => F_I(Z) with X = Y is one robot counted twice, not the net torque of two).
  std::vector<Referent> rule_variables;
};

/// A tOR node: one required information instance and the schema nodes that can provide it.
struct NeedNode {
  InformationInstance info;
  std::vector<int> options;  ///< indices of SchemaNodes
};

/// One potential solution (PoS): a choice of one option at every tOR node.
struct PotentialSolution {
  std::vector<int> nodes;   ///< schema nodes chosen, root first
  std::vector<int> leaves;  ///< the information sources among them (EPS, CS, a priori)
  double cost{0.0};         ///< sum of the costs of all chosen schemas
  /// Canonical set of the leaf information instances under renaming of variables: equal for
  /// potential solutions "requiring the same set of information instances" (Sec. 7.1.1),
  /// whichever schemas (EPS, CS, a priori) provide them.
  std::string leaf_key;
};

/// The solution space of Algorithm 1 for one root, as an and-or tree.
class SolutionSpace {
 public:
  const std::vector<SchemaNode>& nodes() const { return nodes_; }
  const std::vector<NeedNode>& needs() const { return needs_; }
  int root() const { return root_; }

  /// Number of potential solutions, by dynamic programming over the tree (no enumeration).
  /// Saturates at UINT64_MAX. O(|nodes|).
  uint64_t CountPotentialSolutions() const;

  /// Enumerates the potential solutions in non-descending cost order (ties: by leaf key), at
  /// most `limit`. With `leaf_keys` false the canonical leaf keys (needed to recognise identical
  /// leaf sets) are not computed and ties keep enumeration order. O(P log P) for P solutions.
  std::vector<PotentialSolution> PotentialSolutions(size_t limit = SIZE_MAX,
                                                    bool leaf_keys = true) const;

  /// Human-readable indented tree.
  std::string ToTree() const;
  /// Graphviz DOT.
  std::string ToDot() const;
  /// "CS: F_G(X)" etc. for a leaf.
  std::string LeafLabel(int node) const;

 private:
  friend class SolutionSpaceBuilder;
  std::vector<SchemaNode> nodes_;
  std::vector<NeedNode> needs_;
  int root_{-1};
};

/// Builds solution spaces for one robot (Algorithm 1 under the GI, LR and EC constraints and the
/// referent instantiation constraint).
///
/// Complexity: linear in the number of required instances for the tree built per instance, which
/// is O(N_t 2^{N_r} N_c^{N_t 2^{N_r}}) in the worst case (Sec. 3.2.8).
class SolutionSpaceBuilder {
 public:
  SolutionSpaceBuilder(const RobotCapabilities& robot, SchemaCosts costs, EntityCatalog entities,
                       ReasoningOptions options = {});

  /// Space for a motor schema requiring `iis`.
  SolutionSpace BuildForMs(const std::string& ms_name, const Iis& iis) const;
  /// Space for providing `info` to another robot (a CS root).
  SolutionSpace BuildForCs(const InformationInstance& info) const;
  /// The non-robot entities (objects) the robot reasons about.
  const EntityCatalog& entities() const { return entities_; }

 private:
  struct PathEntry {
    int rule_index;
    InformationInstance produced;
    std::vector<InformationInstance> inputs;
  };
  SolutionSpace Build(SchemaKind root_kind, const std::string& name, const Iis& iis,
                      double root_cost) const;
  struct FreshLabels;
  int Expand(SolutionSpace& space, const InformationInstance& info,
             std::vector<PathEntry>& path, FreshLabels& fresh) const;
  bool LocalnessSatisfied(const InformationInstance& info) const;
  bool ExternalCommunicationSatisfied(const InformationInstance& info) const;
  bool GiAllows(int rule_index, const InformationInstance& produced,
                const std::vector<InformationInstance>& inputs,
                const std::vector<PathEntry>& path) const;

  const RobotCapabilities& robot_;
  SchemaCosts costs_;
  EntityCatalog entities_;
  ReasoningOptions options_;
};

/// Counts for Table 7.5: all potential solutions, distinct ones (identical leaf sets merged), and
/// the number searched when the IIS is split into independent sets (Def. 4.1.9): the sum of the
/// distinct counts of the sets.
struct SearchCounts {
  uint64_t potential{0};
  uint64_t distinct{0};
  uint64_t searched_with_independence{0};
};

/// Canonical text of a set of leaf labels under renaming of variables; two leaf sets that differ
/// only in variable names get the same key. Exact for up to 6 variables (tries all renamings).
std::string CanonicalLeafKey(std::vector<InformationInstance> instances,
                             const std::vector<std::string>& prefixes);

/// True when no variable repeats and no entity repeats among the referents (an instance naming
/// the same thing twice carries no information; Sec. 3.2.5 (b)).
bool IsInformative(const InformationInstance& info);

}  // namespace iq

#pragma once
/// @file
/// The information model of IQ-ASyMTRe (Zhang 2012, Sec. 3.2.1): information types, referents,
/// information instances and the generality partial order (Def. 3.2.3).

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace iq {

/// The entity name that refers to the robot doing the reasoning ("local", Fig. 3.3).
inline constexpr const char* kLocal = "local";
/// A robot's own task goal in its local naming; on the network it is `kGoalPrefix` + the robot's
/// id (or the marker entity standing for it), so that two robots' goals are never confused.
inline constexpr const char* kGoal = "goal";
inline const std::string kGoalPrefix = "goal-";

/// An information type (Def. 3.2.1): a semantic label and the number of referents it takes.
struct InformationType {
  std::string label;  ///< e.g. "F_G" (global position), "F_R" (relative position)
  int arity{0};       ///< N_i, the number of referents
};

/// The set of information types a domain uses, looked up by label.
class TypeRegistry {
 public:
  /// Adds a type; throws std::invalid_argument if the label exists with another arity.
  void Add(const InformationType& type);
  /// The type with this label, or nullopt.
  std::optional<InformationType> Find(const std::string& label) const;
  const std::map<std::string, InformationType>& types() const { return types_; }

 private:
  std::map<std::string, InformationType> types_;
};

/// One referent of an information instance: either instantiated to an entity ("local", "goal",
/// "r3") or a variable ("X", "Y") awaiting instantiation.
struct Referent {
  bool instantiated{false};
  std::string name;  ///< entity name when instantiated, variable label otherwise

  static Referent Entity(std::string n) { return Referent{true, std::move(n)}; }
  static Referent Variable(std::string n) { return Referent{false, std::move(n)}; }
  bool IsLocal() const { return instantiated && name == kLocal; }
  bool operator==(const Referent& o) const {
    return instantiated == o.instantiated && name == o.name;
  }
  bool operator!=(const Referent& o) const { return !(*this == o); }
  bool operator<(const Referent& o) const {
    return instantiated != o.instantiated ? instantiated < o.instantiated : name < o.name;
  }
};

/// Classifies a token as a variable or an entity. Variables are a single upper-case letter
/// optionally followed by digits or primes (X, Y, Z, X1, Z'); everything else is an entity.
Referent ParseReferent(const std::string& token);

/// An information instance F_i(Ref_1..Ref_N) (Def. 3.2.2).
struct InformationInstance {
  std::string type;                ///< the information type label
  std::vector<Referent> referents; ///< exactly arity(type) referents

  /// True when every referent is instantiated (actual information, not a class of it).
  bool FullyInstantiated() const;
  /// Number of instantiated referents.
  int NumInstantiated() const;
  /// True if some referent is instantiated to the local entity.
  bool MentionsLocal() const;
  /// Text form, e.g. "F_R(X, local)"; a type with no referents prints as its label.
  std::string ToString() const;
  bool operator==(const InformationInstance& o) const {
    return type == o.type && referents == o.referents;
  }
  bool operator!=(const InformationInstance& o) const { return !(*this == o); }
  bool operator<(const InformationInstance& o) const {
    return type != o.type ? type < o.type : referents < o.referents;
  }
};

/// Result of comparing two instances by Def. 3.2.3.
enum class Generality {
  kMoreGeneral,  ///< x ≻ y
  kLessGeneral,  ///< y ≻ x
  kSame,         ///< x = y (same generality)
  kIncomparable, ///< neither, or different types
};

/// Compares the generality of x and y position by position, exactly as Def. 3.2.3: x ≻ y iff
/// some referent instantiated in y is not in x, and every referent instantiated in x is also
/// instantiated in y. Different types are incomparable. O(N).
Generality CompareGenerality(const InformationInstance& x, const InformationInstance& y);

/// Parses "F_R(X, local)" or "F_M"; checks the type and arity against `types` when given.
/// Throws ParseError (rule_parser.hpp) with the column on failure.
InformationInstance ParseInstance(const std::string& text, const TypeRegistry* types = nullptr);

/// `x` with every instantiated referent named `from` renamed `to` (e.g. local <-> a robot id when
/// information crosses the network). O(N).
InformationInstance RenameEntity(InformationInstance x, const std::string& from, const std::string& to);

/// `x` with each variable referent that `binding` names replaced by that entity. O(N log |binding|).
InformationInstance BindVariables(InformationInstance x, const std::map<std::string, std::string>& binding);

/// An information instance set (IIS, Def. 4.1.2): instances joined by AND.
using Iis = std::vector<InformationInstance>;

/// "{F_G(local), F_G(goal)}".
std::string ToString(const Iis& iis);

}  // namespace iq

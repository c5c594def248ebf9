#pragma once
/// @file
/// Information requirements as IISs (Sec. 4.1.4 - 4.1.6): power sets, reduction, semantic
/// equivalence, kernel IISs, the MinIIS approximation (Algorithm 5) and independence (Def. 4.1.9).

#include <vector>

#include "iq/core/information.hpp"
#include "iq/core/rule_parser.hpp"
#include "iq/core/schema.hpp"

namespace iq {

/// P(s) (Def. 4.1.6): s and every instance convertible from it by the rules, to a fixed point.
/// A rule fires when its inputs match distinct-referent bindings of instances already in the set;
/// variables of s are treated as labels (they name "the same unknown entity" throughout s).
/// Uninformative results (the same referent twice) are dropped. The result is sorted.
/// O(R * |P|^k) per round for R rules with at most k inputs, at most |P| rounds.
Iis PowerSet(const Iis& s, const std::vector<Rps>& rules);

/// s1 ≻ s2 (Def. 4.1.4): every instance of s2 is in s1 or convertible from s1.
bool Reducible(const Iis& s1, const Iis& s2, const std::vector<Rps>& rules);

/// Def. 4.1.5: s1 ≻ s2 and s2 ≻ s1.
bool SemanticallyEquivalent(const Iis& s1, const Iis& s2, const std::vector<Rps>& rules);

/// True when no instance of s is in P(s minus itself) and nothing is lost (s is a MaxIIS if it
/// equals its power set).
bool IsMaxIis(const Iis& s, const std::vector<Rps>& rules);

/// A kernel IIS K(s) (Def. 4.1.7): a subset of P(s), none of whose instances converts from the
/// others, with K(s) ≻ s. Instances in `prefer` (e.g. what the robot's own sensors yield, matched
/// as patterns) are kept over the others when there is a choice.
Iis KernelIis(const Iis& s, const std::vector<Rps>& rules, const Iis& prefer = {});

/// Algorithm 5: approximates the MinIIS of an MS class as the intersection of the power sets of
/// the IISs of its implemented MSs. O(N_MS N_c N_t N_e^{N_r (N_i + 1)}) (Sec. 4.1.5).
Iis ApproximateMinIis(const MsClass& ms_class, const std::vector<Rps>& rules);

/// Def. 4.1.9: splits an IIS into mutually independent IISs, i.e. the connected components of the
/// relation "shares an uninstantiated referent label". Order of first appearance is kept. O(n^2 r).
std::vector<Iis> SplitIndependent(const Iis& s);

}  // namespace iq

#include "iq/core/solution_space.hpp"

namespace iq {

/// The counts of Table 7.5 for an MS requiring `iis`: potential solutions of the joint space,
/// distinct ones, and the number searched when each independent set (Def. 4.1.9) is reasoned
/// about separately (sum of the distinct counts of the sets' spaces).
SearchCounts CountSearch(const SolutionSpaceBuilder& builder, const std::string& ms_name,
                         const Iis& iis);

/// Number of distinct leaf sets among the potential solutions of a space.
uint64_t CountDistinct(const SolutionSpace& space);

}  // namespace iq

#pragma once
/// @file
/// From potential solutions to executable local coalitions (Sec. 3.2.4, 3.2.6): instantiating a
/// potential solution against the information actually retrieved, under the referent
/// instantiation constraint, and the Distinct Requests bookkeeping of the distributed search.

#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "iq/core/solution_space.hpp"

namespace iq {

/// A concrete, fully instantiated piece of information the robot has right now.
struct Observation {
  enum class Source { kSensor, kCommunicated, kAPriori };
  InformationInstance info;  ///< fully instantiated; the robot itself is named `local`
  Source source{Source::kSensor};
  std::string sensor;        ///< the EPS's sensor, for kSensor
  std::string robot;         ///< the sender, for kCommunicated
  double quality{1.0};       ///< IQ measure in [0, 1]
  /// What a solution that uses it adds to its cost, at least (>= 0): for communicated
  /// information the cost of the coalition behind it, which the sender announces. Only
  /// InstantiationOptions::cost_bound reads it.
  double cost{0.0};
};

/// A local coalition solution (Def. 3.2.7): a potential solution with every variable bound.
struct LocalCoalitionSolution {
  std::map<std::string, std::string> binding;  ///< variable label -> entity
  std::vector<int> leaf_observation;           ///< per leaf of the PoS, index into observations
  /// Per leaf of the PoS, the observation it was instantiated with (a copy: the index above is
  /// only meaningful for the vector passed to Instantiate).
  std::vector<Observation> used;
  std::set<std::string> members;               ///< the local robot and every CS source
  double cost{0.0};                            ///< the PoS cost (local coalition cost)
  double quality{1.0};                         ///< Def. 4.1.1 over distinct inputs
};

/// Observations grouped by source kind and type: the indices, in order, into the vector it was
/// built from. Instantiate given one looks at a leaf's group only instead of every observation
/// (a robot instantiates many PoSs against the same observations; CoalitionSearch::Advance).
class ObservationIndex {
 public:
  explicit ObservationIndex(const std::vector<Observation>& observations);
  /// The observations of `source` and `type` (empty if none).
  const std::vector<int>& Of(Observation::Source source, const std::string& type) const;

 private:
  std::map<std::pair<int, std::string>, std::vector<int>> groups_;
  std::vector<int> none_;
};

/// Options of instantiation.
struct InstantiationOptions {
  /// Quality factor for information that was communicated (Sec. 4.1.3: "scale down ... when
  /// information is transferred"); 1 keeps it unchanged.
  double communication_scale{1.0};
  /// At most this many solutions are returned.
  size_t max_solutions{1000};
  /// With false, leaves match information of their type and source kind whatever its referents:
  /// the coalitions "previous approaches" consider feasible by capabilities alone (Table 7.17).
  bool check_referents{true};
  /// Leave out every solution whose cost, the PoS cost plus the cost of each distinct
  /// observation it uses (Observation::cost), exceeds this (by more than 1e-9): a caller that
  /// wants only the cheapest solution passes the cost of the best one it has (branch and bound;
  /// CoalitionSearch::Advance). Infinity: every solution.
  double cost_bound{std::numeric_limits<double>::infinity()};
  /// An index of the observations passed to Instantiate (built from that same vector), or null.
  /// The same solutions in the same order either way.
  const ObservationIndex* index{nullptr};
};

/// All feasible instantiations of `pos` against `observations` (Alg. 2, "if the required
/// information is available and no conflict with the referent instantiation constraints
/// occurs"). EPS leaves match sensor observations of the same sensor, CS leaves communicated
/// ones, a-priori leaves a-priori ones. The same label binds the same entity everywhere; no
/// variable binds `local`; no instantiated instance names one entity twice. Quality is the product
/// of the qualities of the distinct observations used (each counted once, Def. 4.1.1).
/// Backtracking, O(prod over leaves of candidates) in the worst case, usually tiny.
std::vector<LocalCoalitionSolution> Instantiate(const SolutionSpace& space,
                                                const PotentialSolution& pos,
                                                const std::vector<Observation>& observations,
                                                const std::string& local_id,
                                                const InstantiationOptions& options = {});

/// Whether `obs` can instantiate `leaf` under some binding: the same type and arity, actual
/// information, the entities the leaf names where it names them, and no variable of the leaf
/// standing for `local` (the part of the referent instantiation constraint that no binding
/// changes). Instantiate's candidates of a leaf are the observations of its source kind that fit.
bool LeafFits(const InformationInstance& leaf, const InformationInstance& obs);

/// Coalition quality (Sec. 6.1.1): the product of the qualities of the local coalitions that make
/// up a coalition.
double CoalitionQuality(const std::vector<double>& local_qualities);

/// The Distinct Requests constraint (Sec. 3.2.4): a robot sends a request only if it has not
/// already requested the same information, or information at least as general that covers it
/// (a request for F_G(X) covers F_G(r1)). Requests expire so they can be renewed.
class DistinctRequests {
 public:
  /// True if a request for `info` may be sent at time `now_s` (nothing live covers it).
  bool MaySend(const InformationInstance& info, double now_s) const;
  /// Records a request sent at `now_s`, live until `now_s + ttl_s`.
  void Record(const InformationInstance& info, double now_s, double ttl_s);
  /// Drops expired requests. Returns how many were dropped.
  size_t Expire(double now_s);
  size_t live() const { return sent_.size(); }

  /// True if a request for `general` also asks for `specific`: same type, and every position is
  /// either the same entity or a variable bound consistently.
  static bool Covers(const InformationInstance& general, const InformationInstance& specific);

 private:
  struct Sent {
    InformationInstance info;
    double expires_s;
  };
  std::vector<Sent> sent_;
};

/// Footnote 6 of Sec. 3.2.3: a robot asked for information with no referent instantiated to
/// itself tries every way to instantiate one uninstantiated referent to `local`. Returns the
/// instance itself when it already mentions `local` or has nothing to instantiate.
std::vector<InformationInstance> LocalizeRequest(const InformationInstance& info,
                                                 const std::string& self_id);

}  // namespace iq

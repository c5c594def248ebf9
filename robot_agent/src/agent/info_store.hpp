#pragma once
/// @file
/// What one robot knows, for instantiating potential solutions (private header of iq_agent).

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/messages.hpp"
#include "iq/core/info_value.hpp"
#include "iq/core/instantiation.hpp"
#include "iq/core/solution_tree.hpp"

namespace iq::agent {

/// The information store: the concrete information a robot has now, against which potential
/// solutions are instantiated into local coalition solutions (Def. 3.2.7; Alg. 2 "if the
/// required information is available"). It holds the values of the robot's own EPSs
/// (SensedValue), the InfoMessages teammates sent (Sec. 3.2.4) and a-priori values; sensed and
/// received information is available for `info_ttl_s` after it arrived, a-priori information
/// always. It also translates between the network naming (robot ids; a robot's own task goal as
/// "goal-<id>" or its marker entity) and the local naming ("local" for this robot, "goal" for its
/// own task goal). A teammate's "goal" is never this robot's.
class InfoStore {
 public:
  InfoStore(std::string robot_id, Iis a_priori, double info_ttl_s, double communication_scale);
  /// Received pose values are predicted to the time they are used (AgentConfig::predict_horizon_s,
  /// predict_window_s); horizon 0: used as they came.
  void SetPrediction(double horizon_s, double window_s) {
    predict_horizon_s_ = horizon_s;
    predict_window_s_ = window_s;
  }

  // --- naming ------------------------------------------------------------------------------
  const std::string& robot_id() const { return robot_id_; }
  /// What this robot's own task goal is called on the network (default "goal-<robot id>").
  void SetGoalName(const std::string& network_name) { goal_name_ = network_name; }
  const std::string& goal_name() const { return goal_name_; }
  InformationInstance ToLocal(const InformationInstance& info) const;
  InformationInstance ToNetwork(const InformationInstance& info) const;
  SolutionTree ToNetwork(const SolutionTree& tree) const;

  // --- what arrives ------------------------------------------------------------------------
  /// Replaces what the robot's EPSs yield (local naming), all stamped `now_s`.
  /// Returns true when an instance appeared that the last values (unexpired) did not have.
  bool UpdateSensed(std::vector<SensedValue> values, double now_s);
  /// The value of an a-priori instance (local naming).
  void SetAPrioriValue(const InformationInstance& info, std::vector<double> payload);
  /// Keeps a teammate's message (network naming), replacing the last one of the same instance
  /// from the same source. Returns true when that instance and source are new, or its members changed.
  bool Receive(const InfoMessage& m, double now_s);
  /// Forgets what `source` sent (its run died: a restart). Returns the instances forgotten.
  int Forget(const std::string& source);

  // --- lookups -----------------------------------------------------------------------------
  /// Everything the robot has now, in local naming: sensed and received (both unexpired), then
  /// a priori. With `restrict_to` non-empty only information from those robots is counted as
  /// received (Alg. 6). A received value of quality 0 is left out (no information, Def. 4.1.1).
  std::vector<Observation> Observations(double now_s, const std::set<std::string>& restrict_to) const;
  /// The same, without the teammates' values for which `keep` (given the message as received)
  /// is false; the others keep their order.
  std::vector<Observation> Observations(double now_s, const std::set<std::string>& restrict_to,
                                        const std::function<bool(const InfoMessage&)>& keep) const;
  /// The payload behind observation `o` now; nullptr when it expired or is gone. An a-priori
  /// instance without a value has an empty payload.
  const std::vector<double>* PayloadOf(const Observation& o, double now_s) const;
  /// A leaf's value and IQ measure now (the inputs of Def. 4.1.1): `o` looked up afresh and
  /// decoded by its type's value kind; communicated quality scaled by communication_scale
  /// (Sec. 4.1.3); a communicated pose predicted from its send time to `now_s` (SetPrediction).
  /// nullopt when unavailable or not decodable.
  std::optional<EvaluatedInfo> LeafNow(const Observation& o, double now_s) const;
  /// The cost and members of the coalition behind `lcs` (Def. 3.2.8, 3.2.9): its own cost and
  /// members plus what the providers of its CS leaves reported (each message counted once).
  /// Returns false when a provider's coalition includes this robot (the information could be
  /// derived from this robot's own: an echo, the loop Distinct Requests prevents, Lemma 3.2.3),
  /// unless `may_pass` accepts that leaf: the helper then composed what this robot senses itself
  /// (HelperProvisions, InfoStore::BuildsOnDerived), and `through_self` is set.
  bool CoalitionOf(const LocalCoalitionSolution& lcs, double& cost, std::set<std::string>& members,
                   bool* through_self = nullptr,
                   const std::function<bool(const InformationInstance&)>& may_pass = nullptr) const;
  /// Whether `lcs`, a helper's solution for `requester`, builds on information that the
  /// requester did not sense itself: a message from the requester whose coalition holds other
  /// robots, or another robot's message whose coalition holds the requester. Answering with it
  /// would send the requester back what it derived (an echo that could outlive its sources).
  bool BuildsOnDerived(const LocalCoalitionSolution& lcs, const std::string& requester) const;

 private:
  struct Received {
    InfoMessage msg;
    double at_s{0.0};
    /// The last pose values of this instance from this source (send time, x, y, theta), oldest
    /// first, within predict_window_s of the newest; restarted when the coalition behind them
    /// changes or they jump.
    std::vector<std::array<double, 4>> poses;
  };
  /// The newest pose of `r` predicted to `now_s`; nullopt when there is no rate to predict with.
  std::optional<Pose2> Predicted(const Received& r, double now_s) const;
  static std::string Key(const InformationInstance& network_info, const std::string& source) {
    return network_info.ToString() + "@" + source;
  }

  std::string robot_id_;
  std::string goal_name_;
  Iis a_priori_;
  double info_ttl_s_;
  double communication_scale_;
  double predict_horizon_s_{0.0};
  double predict_window_s_{0.5};
  ValueKinds kinds_;
  std::vector<SensedValue> sensed_;
  double sensed_at_s_;
  std::map<std::string, Received> received_;                   // key: Key(instance, source)
  std::map<std::string, std::vector<double>> a_priori_values_;  // key: instance text
};

}  // namespace iq::agent

#pragma once
/// @file
/// What a helper provides to its teammates (private header of iq_agent).

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "agent_util.hpp"
#include "coalition_search.hpp"
#include "info_store.hpp"
#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/messages.hpp"
#include "iq/core/conversions.hpp"
#include "membership_monitor.hpp"
#include "problem.hpp"

namespace iq::agent {

/// What a helper keeps providing to a requester (Sec. 3.2.4: "keep sending the information until
/// the temporary activations of the schemas expire"), or for good after a set-up.
struct Provision {
  std::string requester;
  int32_t request_id{0};
  InformationInstance asked;  ///< in local naming, localised (footnote 6)
  std::string asked_key;      ///< asked.ToString(): provisions of one instance are evaluated together
  Problem problem;
  double expires_s{0.0};
  bool committed{false};      ///< set up: keep providing until released
  double last_sent_s{-detail::kNever};
  bool dirty{true};           ///< information it may use arrived since the last evaluation
  double evaluated_s{-detail::kNever};  ///< the last full evaluation (CoalitionSearch::Advance)
  /// The teammates' values that made it dirty (local naming), while it has no solution; with
  /// `new_all` anything may have changed (its own sightings, a start, too many values).
  std::vector<InformationInstance> new_values;
  bool new_all{true};
  /// The last solution the provision had, and when: held AgentConfig::provision_hold_s.
  std::optional<LocalCoalitionSolution> recent_best;
  int recent_best_pos{-1};
  double recent_best_s{-detail::kNever};
};

/// The helper's side of Alg. 2: a teammate's request for information that involves this robot
/// (Localness, footnote 6) activates a CS-rooted problem temporarily (Sec. 3.2.4); while it
/// lasts, the helper searches it with the same PoS advancing, evaluates the chosen solution
/// (Def. 4.1.1) and streams the value with its coalition's cost and members (Def. 3.2.8) at
/// AgentConfig::provide_period_s, or at once when new information makes it feasible. A set-up
/// request commits the provisions it names (Sec. 3.2.6), and, for a provision built on other
/// robots' information, sets those robots up in turn (the nested set-up of a recursive
/// coalition, Def. 3.2.9); a release, or a requester whose heartbeats stop, ends them.
class HelperProvisions {
 public:
  HelperProvisions(const AgentConfig& config, const std::vector<Rps>& rules, const ConversionRegistry& conversions,
                   const InfoStore& store, CoalitionSearch& search, const MembershipMonitor& members,
                   Transport& out, AgentStats& stats)
      : config_(config), rules_(rules), conversions_(conversions), store_(store), search_(search),
        members_(members), out_(out), stats_(stats) {}

  /// A teammate's request: starts or renews a provision for each localised instance of it that
  /// involves this robot. Requests from this robot or targeted at others are ignored.
  void OnRequest(const RequestMessage& m, double now_s);
  /// New information arrived: every provision re-evaluates at once.
  void MarkDirty();
  /// A teammate's new information (`info`, in local naming) arrived: the provisions that may
  /// use it (CoalitionSearch::MayUse) re-evaluate at once; for the others it changes nothing.
  void MarkDirty(const InformationInstance& info);
  /// Drops expired provisions and those of silent requesters; evaluates and sends the due ones.
  void Step(double now_s);
  /// A set-up request to this robot: commits the provisions of its items and answers accept,
  /// or reject when some item cannot be provided now (nor within provision_hold_s).
  void OnSetupRequest(const SetupMessage& m, double now_s);
  /// A release from a requester: its provisions end, and the nested set-ups made for it.
  void OnRelease(const SetupMessage& m, double now_s);

  /// `requester` was restarted (a new incarnation): what this robot provided to its dead run
  /// ends, committed or not, and the nested set-ups made for it are released. Returns the
  /// provisions ended.
  int OnRequesterRestarted(const std::string& requester, double now_s);
  /// Committed provisions to `requester` that its silence ended (the helper timeout) since its
  /// last restart was seen; reset by the call.
  int TakeTimedOut(const std::string& requester);

  /// The providers of this robot's own coalition (none without one): a nested set-up made for
  /// a teammate does not release them when that teammate releases this robot.
  void SetOwnProviders(std::set<std::string> providers) { own_providers_ = std::move(providers); }
  /// Whether a nested set-up for some teammate uses `provider`: this robot's own release (its
  /// task done or given up) must not release it then.
  bool UsesUpstream(const std::string& provider) const;
  /// Whether an unsolved provision asks for the request `key` (CoalitionSearch::Asks).
  bool Wants(const std::string& key) const;

  bool empty() const { return provisions_.empty(); }
  /// Robots this one currently provides information to.
  std::set<std::string> Helping(double now_s) const;
  /// The EPS leaves of the provisions in force (the sensor constraints kept for teammates).
  std::vector<SensorConstraint> ProvidedSightings(double now_s) const;

 private:
  using Held = std::pair<const LocalCoalitionSolution*, int>;
  /// The provision's solution now, or the one it had within provision_hold_s (a sighting that
  /// missed a few frames does not end what the helper can provide).
  Held HeldBest(const Provision& v, double now_s) const;
  /// HeldBest of a provision still in force (committed, or its temporary activation unexpired).
  Held ActiveBest(const Provision& v, double now_s) const;
  /// Asks the providers of the committed provisions `keys` to commit to this robot in turn.
  /// Their answers are not awaited (the requester's own set-up already succeeded); a lost
  /// request leaves that provision temporary.
  void SetUpUpstream(const SetupMessage& m, const std::vector<std::string>& keys, double now_s);
  void ReleaseUpstream(const std::string& requester, const SetupMessage& m, double now_s);

  const AgentConfig& config_;
  const std::vector<Rps>& rules_;
  const ConversionRegistry& conversions_;
  const InfoStore& store_;
  CoalitionSearch& search_;
  const MembershipMonitor& members_;
  Transport& out_;
  AgentStats& stats_;  ///< messages_resent
  std::map<std::string, Provision> provisions_;  // key: requester + "|" + asked (local naming)
  /// Nested set-up (Def. 3.2.9): for each robot this one is committed to, the robots whose
  /// provisions its own provision uses, set up in turn and released with it.
  std::map<std::string, std::set<std::string>> upstream_;
  std::set<std::string> own_providers_;
  /// The nested set-up requests sent for each requester, re-sent every request_expiry_s / 2
  /// while they stand: their answers are not awaited, so a lost one would leave the upstream
  /// provision temporary, and it would end (found with injected loss).
  struct UpstreamSetups {
    std::vector<SetupMessage> requests;
    double sent_s{0.0};
  };
  std::map<std::string, UpstreamSetups> upstream_setups_;
  std::map<std::string, int> timed_out_;  // requester -> provisions its silence ended
};

}  // namespace iq::agent

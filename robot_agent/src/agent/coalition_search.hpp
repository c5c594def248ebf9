#pragma once
/// @file
/// The Alg. 2 search of one robot (private header of iq_agent).

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "agent_counters.hpp"
#include "info_store.hpp"
#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/messages.hpp"
#include "iq/core/instantiation.hpp"
#include "iq/core/solution_space.hpp"
#include "problem.hpp"

namespace iq::agent {

/// The search of Alg. 2 (Alg. 6 when restricted to some robots): the problems of the MS being
/// served, each with its potential solutions in cost order; checking the next PoS every T_G
/// (Eq. 7.1) with the temporary activation of its CS leaves, i.e. requests to teammates under
/// the Distinct Requests constraint (Sec. 3.2.4), re-sent with back-off until answered or
/// expired; and re-instantiating every checked PoS against the information store, keeping the
/// cheapest executable local coalition solution (Sec. 3.2.6). Helpers' provisions use the same
/// PoS advancing for the instances they are asked for (HelperProvisions).
class CoalitionSearch {
 public:
  /// True when a robot of the member set must not be built on now (a refused set-up).
  using RefusedFn = std::function<bool(const std::set<std::string>& members, double now_s)>;

  CoalitionSearch(const AgentConfig& config, const SolutionSpaceBuilder& builder, const InfoStore& store,
                  Transport& out, AgentCounters& counters, RefusedFn refused);

  // The MS being served (set by StartMs; Restart rebuilds the problems).
  std::string ms_name, task_id;
  Iis required;
  /// Alg. 6: only these robots (this one included) may help; empty: every robot.
  std::set<std::string> restrict_to;
  std::vector<Problem> problems;  ///< one per independent part of `required`
  double first_feasible_s{detail::kNever};
  double restart_s{0.0};

  /// A fresh search for `required` among `allowed` (empty: everyone; this robot is added):
  /// new problems, outstanding requests and Distinct Requests forgotten.
  void Restart(double now_s, const std::set<std::string>& allowed);
  /// A problem for an MS part (`cs_root` false) or for one instance a teammate asked for.
  Problem MakeProblem(const Iis& iis, bool cs_root) const;
  /// Checks the next PoSs of `p` (respecting T_G), then re-evaluates every checked PoS against
  /// the information available now. Returns true when the best solution changed. `hops` goes
  /// into the requests (0: the MS's own search); `count_stats` counts PoSs and coalitions;
  /// `exclude`: the requester a helper answers, whom the solution must not build on; with
  /// `exclude_only_derived` it may build on what the requester senses itself, never on what it
  /// derived with others' help (InfoStore::BuildsOnDerived).
  /// `only_new`: `p` had no solution at its last evaluation, and these teammates' values (local
  /// naming) are all that arrived or changed since: a solution now must use one of them, so
  /// only the PoSs checked before with a communicated leaf that one of them fits are
  /// instantiated again (values that lapse cannot make a solution; refusals that lapse are
  /// for the caller's periodic evaluation without it).
  bool Advance(Problem& p, double now_s, int hops, bool count_stats, const std::string* exclude = nullptr,
               bool exclude_only_derived = false, const std::vector<InformationInstance>* only_new = nullptr);
  /// Whether `info` names an object (a target, a box: a non-robot entity of the catalog).
  bool AboutObject(const InformationInstance& info) const;
  /// Every problem has a best solution.
  bool AllFeasible() const;
  /// Every PoS of every problem has been checked.
  bool AllChecked() const;

  /// Distinct Requests expire so that they can be renewed.
  void ExpireRequests(double now_s) { distinct_.Expire(now_s); }
  /// Re-sends unanswered requests (doubling back-off up to resend_max_s); drops expired ones,
  /// and, when `wanted` is given, those it says no unsolved problem asks for any more (key: the
  /// request's instance in network naming, ToString).
  /// A request `renew` says is still asked for is renewed at its expiry (sent again, live for
  /// another request_expiry_s) instead of dropped.
  void Resend(double now_s, const std::function<bool(const std::string&)>& wanted = nullptr,
              const std::function<bool(const std::string&)>& renew = nullptr);
  /// Whether `p` is unsolved and one of its activated PoSs has a CS leaf for `key`.
  bool Asks(const Problem& p, const std::string& key) const;
  /// Whether information received from a teammate (`info`, in local naming) may take part in a
  /// solution of `p`: it fits a communicated leaf of its PoSs (LeafFits), or some
  /// PoS is still to be checked. Information for which this is false cannot change what
  /// Advance finds for `p`.
  bool MayUse(const Problem& p, const InformationInstance& info) const;
  /// An answer `info` (network naming) stops the re-sending of the request for exactly that
  /// instance; requests with variable referents are re-sent until they expire.
  void Answered(const InformationInstance& info);
  size_t outstanding_requests() const { return outstanding_.size(); }

  /// While a batch is open, Advance reuses the observations it gathered from the store (and
  /// their index) for every problem with the same exclusion: the caller promises that the store
  /// does not change until EndBatch (HelperProvisions::Step evaluates every due provision of a
  /// step against the same information; issue 18: gathering them anew for each was a large
  /// part of a helper's CPU on the column of 20).
  void BeginBatch() { batch_open_ = true; }
  void EndBatch() {
    batch_open_ = false;
    batch_.clear();
  }

 private:
  struct Gathered {
    std::vector<Observation> obs;
    std::unique_ptr<ObservationIndex> index;
  };
  bool batch_open_{false};
  std::map<std::string, Gathered> batch_;  // by exclusion
  struct OutstandingRequest {
    RequestMessage msg;
    double next_send_s{0.0};
    double backoff_s{0.0};
    double expires_s{0.0};
  };
  /// Requests the CS leaves of PoS `i` (temporary activation; Distinct Requests).
  void ActivateCs(const Problem& p, size_t i, double now_s, int hops);
  /// Whether `binding` instantiates every variable of `asked` with an object (a target, a box):
  /// the instantiations a helper sends besides its best (Problem::own_instantiations).
  bool BindsObjectsOnly(const InformationInstance& asked, const std::map<std::string, std::string>& binding) const;

  const AgentConfig& config_;
  const SolutionSpaceBuilder& builder_;
  const InfoStore& store_;
  Transport& out_;
  AgentCounters& counters_;
  RefusedFn refused_;
  std::map<std::string, OutstandingRequest> outstanding_;  // key: instance text
  DistinctRequests distinct_;
  int32_t next_request_id_{1};
};

}  // namespace iq::agent

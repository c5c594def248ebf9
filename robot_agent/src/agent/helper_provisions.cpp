#include "helper_provisions.hpp"

#include <algorithm>

#include "setup_negotiation.hpp"

namespace iq::agent {

void HelperProvisions::OnRequest(const RequestMessage& m, double now_s) {
  if (m.requester == config_.robot_id) return;
  if (!m.targets.empty() && std::find(m.targets.begin(), m.targets.end(), config_.robot_id) == m.targets.end())
    return;
  // The answer to our own outstanding request can not come from the requester's own need.
  for (const auto& asked : LocalizeRequest(RenameEntity(m.info, store_.goal_name(), kGoal), config_.robot_id)) {
    if (!asked.MentionsLocal()) continue;  // Localness: only what involves this robot
    const std::string key = m.requester + "|" + asked.ToString();
    auto it = provisions_.find(key);
    if (it != provisions_.end()) {
      it->second.expires_s = std::max(it->second.expires_s, now_s + m.expiry_s);
      it->second.request_id = m.request_id;
      continue;
    }
    Provision v;
    v.requester = m.requester;
    v.request_id = m.request_id;
    v.asked = asked;
    v.asked_key = asked.ToString();
    v.problem = search_.MakeProblem({asked}, true);
    v.expires_s = now_s + m.expiry_s;
    provisions_.emplace(key, std::move(v));
  }
}

void HelperProvisions::MarkDirty() {
  for (auto& [k, v] : provisions_) {
    v.dirty = true;
    v.new_all = true;
  }
}

void HelperProvisions::MarkDirty(const InformationInstance& info) {
  for (auto& [k, v] : provisions_) {
    if (!search_.MayUse(v.problem, info)) continue;
    v.dirty = true;
    if (v.new_all) continue;
    if (v.new_values.size() >= 32) {
      v.new_all = true;  // many at once: evaluate every PoS
      v.new_values.clear();
    } else if (std::find(v.new_values.begin(), v.new_values.end(), info) == v.new_values.end()) {
      v.new_values.push_back(info);
    }
  }
}

void HelperProvisions::Step(double now_s) {
  for (auto& [requester, u] : upstream_setups_) {
    if (now_s - u.sent_s < 0.5 * config_.request_expiry_s) continue;
    u.sent_s = now_s;
    for (auto r : u.requests) {
      r.utime_us = detail::Micros(now_s);
      out_.Send(r);
      ++stats_.messages_resent;
    }
  }
  // Every due provision is evaluated against the same information (nothing below changes the
  // store): one gathering of the observations per exclusion serves them all.
  search_.BeginBatch();
  struct EndBatch {
    CoalitionSearch& s;
    ~EndBatch() { s.EndBatch(); }
  } end_batch{search_};
  std::set<std::string> sent_now;  // one broadcast serves every requester of the same instance
  // One evaluation per instance asked, without excluding any requester, serves every requester
  // that is not a member of its best solution: the best of all solutions that does not build on
  // the requester is also the best of those that do not (issue 18: on one multicast group
  // every robot asks every other, and evaluating each requester's copy every provide period
  // made a helper's CPU grow with the team; at 20 robots the 2 cores were saturated).
  // A requester that is a member of it is evaluated on its own, with the exclusion.
  struct Unrestricted {
    std::optional<LocalCoalitionSolution> best;
    int best_pos{-1};
    size_t next{0};
  };
  std::map<std::string, Unrestricted> evaluated;
  // The instances due now: every provision of such an instance is evaluated with it (so that
  // they share one evaluation and stay in phase).
  std::set<std::string> due_now;
  // A provision without a solution is re-evaluated when new information arrives (dirty), else
  // every unsolved_period_s (0: every provide period). On chains of 20-30 robots re-evaluating
  // every unsolvable one (a requester that is the only way to the instance) at the providing
  // rate was most of a helper's CPU (agent_bench sets 0.5 s there); in Fig. 7.2 a teammate
  // sees the target for a second or two (docs/results/monitoring.md).
  const double unsolved_period = config_.unsolved_period_s > 0 ? config_.unsolved_period_s : config_.provide_period_s;
  // An instance that some requester set up streams at the providing rate; one only searched
  // with (temporary activations) at temporary_provide_period_s.
  std::set<std::string> set_up;
  for (const auto& [k, v] : provisions_)
    if (v.committed) set_up.insert(v.asked_key);
  const double temporary_period =
      config_.temporary_provide_period_s > 0 ? config_.temporary_provide_period_s : config_.provide_period_s;
  for (const auto& [k, v] : provisions_) {
    const double solved_period = set_up.count(v.asked_key) ? config_.provide_period_s : temporary_period;
    const double period = v.problem.best ? solved_period : unsolved_period;
    if (now_s - v.last_sent_s >= period || (v.dirty && !v.problem.best)) due_now.insert(v.asked_key);
  }
  for (auto it = provisions_.begin(); it != provisions_.end();) {
    Provision& v = it->second;
    if (!v.committed && now_s > v.expires_s) {
      it = provisions_.erase(it);
      continue;
    }
    if (v.committed && members_.TimedOut(v.requester, now_s)) {
      const std::string requester = v.requester;
      detail::Debug(config_.robot_id, "requester " + requester + " silent: provision of " + v.asked.ToString() +
                                          " ended at " + std::to_string(now_s));
      it = provisions_.erase(it);
      ++timed_out_[requester];
      bool more = false;
      for (const auto& [k, w] : provisions_) more |= w.requester == requester;
      if (!more) ReleaseUpstream(requester, SetupMessage{}, now_s);
      continue;
    }
    // Helpers re-send at the providing rate, and at once when new information arrives
    // (event driven): a solution that becomes feasible is shared without waiting.
    const bool unsolved_due = v.dirty || now_s - v.last_sent_s >= unsolved_period;
    if (!due_now.count(v.asked_key) || (!v.problem.best && !unsolved_due)) {
      ++it;
      continue;
    }
    const bool was_dirty = v.dirty;
    v.dirty = false;
    v.last_sent_s = now_s;
    // Several requesters of the same instance share one evaluation per step.
    const std::string& share_key = v.asked_key;
    auto shared = evaluated.find(share_key);
    const bool had = v.problem.best.has_value();
    // A solved provision that no new information it may use reached (MarkDirty) has the same
    // solution as at its last evaluation: only its value is evaluated and sent again, from the
    // leaves as they are now, with a full evaluation every reevaluate_period_s (information
    // that expired, refusals that lapsed). Issue 18: on a column of 20 each helper held about
    // 30 instances asked, each instantiated every provide period against about 100 relative
    // positions composed along the column, which was most of the agents' CPU.
    const bool refresh_only = had && !was_dirty && shared == evaluated.end() && v.problem.next >= v.problem.pos.size() &&
                              now_s - v.evaluated_s < config_.reevaluate_period_s;
    bool own = true;
    // An unsolved provision woken by a few teammates' values instantiates only the PoSs that
    // one of them may complete (CoalitionSearch::Advance, `only_new`); every unsolved_period_s
    // it is evaluated in full. Its result is its own (not shared: another provision of the
    // instance may have been woken by other values).
    const bool only_new = !had && was_dirty && !v.new_all && now_s - v.evaluated_s < unsolved_period &&
                          shared == evaluated.end();
    if (!refresh_only && !only_new) v.evaluated_s = now_s;
    if (refresh_only) {
      own = false;
    } else if (only_new) {
      search_.Advance(v.problem, now_s, 1, false, nullptr, false, &v.new_values);
      own = v.problem.best && v.problem.best->members.count(v.requester);
    } else if (shared == evaluated.end()) {
      search_.Advance(v.problem, now_s, 1, false, nullptr);
      evaluated[share_key] = Unrestricted{v.problem.best, v.problem.best_pos, v.problem.next};
      own = v.problem.best && v.problem.best->members.count(v.requester);
    } else {
      const Unrestricted& u = shared->second;
      v.problem.next = std::max(v.problem.next, u.next);
      if (!u.best || !u.best->members.count(v.requester)) {
        v.problem.best = u.best;  // none at all, or one without the requester
        v.problem.best_pos = u.best_pos;
        own = false;
      }
    }
    if (own) {
      search_.Advance(v.problem, now_s, 1, false, &v.requester);
      // Information about an object (a target, a box) that nothing else provides may build on
      // what the requester senses itself (Fig. 7.2 with r6 localising: r1 alone sees target1,
      // and r6's F_R(target1, r6) is two of r1's sightings composed). No loop of Lemma 3.2.3:
      // the requester is never asked for what it requested, and nothing it derived comes back
      // to it. Not for teammates' positions: the column of 10 then took (and kept, once set up)
      // chains through the requester's relative sightings before its chain of global positions
      // closed, and finished later (docs/results/monitoring.md, "Who localises").
      if (!v.problem.best && search_.AboutObject(v.asked))
        search_.Advance(v.problem, now_s, 1, false, &v.requester, true);
    }
    v.new_values.clear();
    v.new_all = false;
    {
      if (!had && v.problem.best)
        detail::Debug(config_.robot_id,
                      "can provide " + v.asked.ToString() + " to " + v.requester + " at " + std::to_string(now_s));
      if (had && !v.problem.best && v.committed)
        detail::Debug(config_.robot_id,
                      "cannot provide " + v.asked.ToString() + " to " + v.requester + " any more at " + std::to_string(now_s));
    }
    if (v.problem.best) {
      v.recent_best = v.problem.best;
      v.recent_best_pos = v.problem.best_pos;
      v.recent_best_s = now_s;
      // The best solution, then every other instantiation with an object that this robot senses
      // itself (a request F_R(X, local) asks for each of its sightings; the requester may need
      // another one than the best; CoalitionSearch::Advance, Problem::own_instantiations).
      auto send = [&](const LocalCoalitionSolution& lcs, int pos) {
        const auto value = EvaluateSolution(v.problem, pos, lcs, v.asked, now_s, store_, conversions_, rules_);
        if (!value) return false;
        InfoMessage m;
        m.utime_us = detail::Micros(now_s);
        m.source = config_.robot_id;
        m.info = store_.ToNetwork(BindVariables(v.asked, lcs.binding));
        m.quality = value->quality;
        m.payload = Encode(value->value);
        m.request_id = v.request_id;
        double cost;
        std::set<std::string> members;
        store_.CoalitionOf(lcs, cost, members);
        m.cost = cost;
        m.members.assign(members.begin(), members.end());
        std::string sent_key = m.info.ToString();
        for (const auto& member : m.members) sent_key += "," + member;
        if (sent_now.insert(sent_key).second) out_.Send(m);
        return true;
      };
      // A leaf that is gone (expired, or no longer sensed): evaluated in full at the next step.
      if (!send(*v.problem.best, v.problem.best_pos) && refresh_only) v.dirty = true;
      for (const auto& [lcs, pos] : v.problem.own_instantiations) send(lcs, pos);
    }
    ++it;
  }
}

HelperProvisions::Held HelperProvisions::HeldBest(const Provision& v, double now_s) const {
  if (v.problem.best) return {&*v.problem.best, v.problem.best_pos};
  if (v.recent_best && now_s - v.recent_best_s <= config_.provision_hold_s) return {&*v.recent_best, v.recent_best_pos};
  return {nullptr, -1};
}

HelperProvisions::Held HelperProvisions::ActiveBest(const Provision& v, double now_s) const {
  if (!(v.committed || now_s <= v.expires_s)) return {nullptr, -1};
  return HeldBest(v, now_s);
}

void HelperProvisions::SetUpUpstream(const SetupMessage& m, const std::vector<std::string>& keys, double now_s) {
  std::map<std::string, std::vector<InformationInstance>> items;
  for (const auto& k : keys) AddProviders(provisions_[k].problem, m.sender, store_, items);
  for (const auto& [provider, list] : items) {
    // setup_id -1: not this robot's own set-up, so the answers are ignored
    SetupMessage r = MakeSetup(config_.robot_id, SetupMessage::Kind::kRequest, provider, -1, m.task_id, m.ms_name, now_s);
    r.items = list;
    out_.Send(r);
    auto& u = upstream_setups_[m.sender];
    u.requests.erase(std::remove_if(u.requests.begin(), u.requests.end(),
                                    [&r](const SetupMessage& x) { return x.receiver == r.receiver; }),
                     u.requests.end());
    u.requests.push_back(r);
    u.sent_s = now_s;
    upstream_[m.sender].insert(provider);
    detail::Debug(config_.robot_id, "nested set-up: " + provider + " commits to this robot for " + m.sender);
  }
}

void HelperProvisions::ReleaseUpstream(const std::string& requester, const SetupMessage& m, double now_s) {
  auto it = upstream_.find(requester);
  if (it == upstream_.end()) return;
  for (const auto& provider : it->second) {
    // Another requester's provision may use the same robot, or this robot's own coalition.
    bool still_needed = own_providers_.count(provider) > 0;
    for (const auto& [other, robots] : upstream_)
      if (other != requester && robots.count(provider)) still_needed = true;
    if (still_needed) continue;
    out_.Send(MakeSetup(config_.robot_id, SetupMessage::Kind::kRelease, provider, 0, m.task_id, m.ms_name, now_s));
  }
  upstream_.erase(it);
  upstream_setups_.erase(requester);
}

bool HelperProvisions::Wants(const std::string& key) const {
  for (const auto& [k, v] : provisions_)
    if (search_.Asks(v.problem, key)) return true;
  return false;
}

bool HelperProvisions::UsesUpstream(const std::string& provider) const {
  for (const auto& [requester, robots] : upstream_)
    if (robots.count(provider)) return true;
  return false;
}

void HelperProvisions::OnSetupRequest(const SetupMessage& m, double now_s) {
  bool ok = true;
  std::string missing;  // for the log
  std::vector<std::string> keys;
  for (const auto& item : m.items) {
    // (provisions are keyed by requester and the instance asked, in local naming)
    const std::string key = m.sender + "|" + store_.ToLocal(item).ToString();
    // The item was provided under its localised form; find the provision that produced it.
    // Any provision that yields the item now will do (the requester may have used an answer
    // this robot sent to someone else); it is kept for the requester from now on.
    const Provision* source = nullptr;
    Held held{nullptr, -1};
    for (auto& [k, v] : provisions_) {
      const auto h = HeldBest(v, now_s);
      if (!h.first) continue;
      if (BindVariables(v.asked, h.first->binding) == store_.ToLocal(item)) {
        source = &v;
        held = h;
      }
    }
    if (!source) {
      // Another instantiation this robot sent from its own sensing (Step): a provision of its own.
      bool own = false;
      for (const auto& [k, v] : provisions_)
        for (const auto& [lcs, pos] : v.problem.own_instantiations)
          own |= BindVariables(v.asked, lcs.binding) == store_.ToLocal(item);
      if (own && !provisions_.count(key)) {
        Provision p;
        p.requester = m.sender;
        p.asked = store_.ToLocal(item);
        p.asked_key = p.asked.ToString();
        p.problem = search_.MakeProblem({p.asked}, true);
        p.expires_s = now_s + config_.request_expiry_s;
        search_.Advance(p.problem, now_s, 1, false, &m.sender, true);
        if (p.problem.best) provisions_.emplace(key, std::move(p));
      }
      if (!provisions_.count(key) || !HeldBest(provisions_[key], now_s).first) {
        ok = false;
        missing += " " + item.ToString();
        continue;
      }
      keys.push_back(key);
      continue;
    }
    if (!provisions_.count(key) || !HeldBest(provisions_[key], now_s).first) {
      Provision copy = *source;
      copy.requester = m.sender;
      copy.problem.best = *held.first;  // the next evaluation recomputes it from what is sensed
      copy.problem.best_pos = held.second;
      provisions_[key] = std::move(copy);
    }
    keys.push_back(key);
  }
  if (ok) {
    for (const auto& k : keys) provisions_[k].committed = true;
    SetUpUpstream(m, keys, now_s);
  }
  detail::Debug(config_.robot_id,
                std::string(ok ? "accept " : "reject ") + m.sender + (ok ? "" : ": cannot provide" + missing));
  out_.Send(MakeSetup(config_.robot_id, ok ? SetupMessage::Kind::kAccept : SetupMessage::Kind::kReject, m.sender,
                      m.setup_id, m.task_id, m.ms_name, now_s));
}

void HelperProvisions::OnRelease(const SetupMessage& m, double now_s) {
  for (auto it = provisions_.begin(); it != provisions_.end();) {
    if (it->second.requester == m.sender) it = provisions_.erase(it);
    else ++it;
  }
  ReleaseUpstream(m.sender, m, now_s);
}

int HelperProvisions::OnRequesterRestarted(const std::string& requester, double now_s) {
  int ended = 0;
  for (auto it = provisions_.begin(); it != provisions_.end();) {
    if (it->second.requester == requester) {
      it = provisions_.erase(it);
      ++ended;
    } else {
      ++it;
    }
  }
  ReleaseUpstream(requester, SetupMessage{}, now_s);
  return ended;
}

int HelperProvisions::TakeTimedOut(const std::string& requester) {
  const auto it = timed_out_.find(requester);
  if (it == timed_out_.end()) return 0;
  const int n = it->second;
  timed_out_.erase(it);
  return n;
}

std::set<std::string> HelperProvisions::Helping(double now_s) const {
  std::set<std::string> out;
  for (const auto& [k, v] : provisions_)
    if (ActiveBest(v, now_s).first) out.insert(v.requester);
  return out;
}

std::vector<SensorConstraint> HelperProvisions::ProvidedSightings(double now_s) const {
  std::vector<SensorConstraint> out;
  for (const auto& [k, v] : provisions_) {
    const auto held = ActiveBest(v, now_s);
    if (!held.first) continue;
    ForEachLeaf(v.problem, *held.first, held.second, [&](const SchemaNode& n, const InformationInstance& inst) {
      if (n.kind != SchemaKind::kEsEps) return;
      for (const auto& c : out) {
        if (c.info == inst && c.sensor == n.name) return;
      }
      out.push_back(SensorConstraint{n.name, inst});
    });
  }
  return out;
}

}  // namespace iq::agent

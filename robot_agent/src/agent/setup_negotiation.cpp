#include "setup_negotiation.hpp"

#include <algorithm>

#include "agent_util.hpp"

namespace iq::agent {

SetupMessage MakeSetup(const std::string& sender, SetupMessage::Kind kind, const std::string& receiver,
                       int32_t setup_id, const std::string& task, const std::string& ms, double now_s) {
  SetupMessage m;
  m.utime_us = detail::Micros(now_s);
  m.sender = sender;
  m.receiver = receiver;
  m.setup_id = setup_id;
  m.kind = kind;
  m.task_id = task;
  m.ms_name = ms;
  return m;
}

void SetupNegotiation::Begin(const std::map<std::string, std::vector<InformationInstance>>& items,
                             const std::vector<SolutionTree>& solution, const std::string& task_id,
                             const std::string& ms_name, double now_s) {
  pending_ = next_setup_id_++;
  awaiting_.clear();
  sent_.clear();
  for (const auto& [member, list] : items) {
    SetupMessage m = MakeSetup(config_.robot_id, SetupMessage::Kind::kRequest, member, pending_, task_id, ms_name, now_s);
    m.items = list;
    m.solution = solution;
    out_.Send(m);
    sent_.push_back(m);
    awaiting_.insert(member);
  }
  resend_s_ = now_s + config_.resend_initial_s / 2;
  deadline_s_ = now_s + 3.0 * std::max(config_.resend_initial_s, config_.t_c + 0.2);
  detail::Debug(config_.robot_id,
                "set-up " + std::to_string(pending_) + " with " + std::to_string(awaiting_.size()) + " members");
}

SetupNegotiation::Progress SetupNegotiation::Step(double now_s) {
  // Request-and-wait over a lossy network: re-send to whoever has not answered.
  if (!awaiting_.empty() && now_s >= resend_s_) {
    for (auto& m : sent_)
      if (awaiting_.count(m.receiver)) {
        m.utime_us = detail::Micros(now_s);
        out_.Send(m);
      }
    resend_s_ = now_s + config_.resend_initial_s / 2;
  }
  if (awaiting_.empty()) return Progress::kAccepted;
  if (now_s > deadline_s_) {
    detail::Debug(config_.robot_id, "set-up timed out");
    for (const auto& r : awaiting_) Refuse(r, now_s);
    return Progress::kFailed;
  }
  return Progress::kWaiting;
}

SetupNegotiation::Progress SetupNegotiation::OnAnswer(const SetupMessage& m, double now_s) {
  if (m.setup_id != pending_) return Progress::kWaiting;
  if (m.kind == SetupMessage::Kind::kAccept) {
    awaiting_.erase(m.sender);
    return Progress::kWaiting;
  }
  detail::Debug(config_.robot_id, "rejected by " + m.sender);
  Refuse(m.sender, now_s);
  awaiting_.clear();
  return Progress::kFailed;
}

bool SetupNegotiation::RefusedAny(const std::set<std::string>& members, double now_s) const {
  for (const auto& m : members) {
    auto it = refused_.find(m);
    if (it != refused_.end() && it->second > now_s) return true;
  }
  return false;
}

}  // namespace iq::agent

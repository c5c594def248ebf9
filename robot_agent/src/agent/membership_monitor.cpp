#include "membership_monitor.hpp"

#include <algorithm>

#include "agent_util.hpp"

namespace iq::agent {

MembershipMonitor::Run MembershipMonitor::OnHeartbeat(const HeartbeatMessage& m, double now_s,
                                                      int64_t* old_incarnation) {
  Run run = Run::kSame;
  if (m.incarnation > 0) {
    auto [it, first] = incarnations_.emplace(m.robot, m.incarnation);
    if (!first && m.incarnation < it->second) return Run::kStale;
    if (!first && m.incarnation > it->second) {
      if (old_incarnation) *old_incarnation = it->second;
      it->second = m.incarnation;
      run = Run::kRestarted;
    }
  }
  auto& t = last_heard_s_[m.robot];
  t = std::max(t, now_s);
  heartbeats_[m.robot] = m;
  return run;
}

std::optional<HeartbeatMessage> MembershipMonitor::LastHeartbeat(const std::string& robot) const {
  auto it = heartbeats_.find(robot);
  if (it == heartbeats_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> MembershipMonitor::LastHeard(const std::string& robot) const {
  auto it = last_heard_s_.find(robot);
  if (it == last_heard_s_.end()) return std::nullopt;
  return it->second;
}

bool MembershipMonitor::TimedOut(const std::string& robot, double now_s) const {
  const auto heard = LastHeard(robot);
  return heard && now_s - *heard > timeout_s_;
}

std::optional<std::string> MembershipMonitor::LostMember(const std::set<std::string>& members, double formed_at_s,
                                                         double now_s) const {
  for (const auto& m : members) {
    if (m == robot_id_) continue;
    const double last = LastHeard(m).value_or(formed_at_s);
    if (now_s - std::max(last, formed_at_s) > timeout_s_) return m;
  }
  return std::nullopt;
}

void MembershipMonitor::SetPose(double x, double y, double yaw, bool localized) {
  x_ = x;
  y_ = y;
  yaw_ = yaw;
  localized_ = localized;
}

std::optional<HeartbeatMessage> MembershipMonitor::Heartbeat(double now_s, const std::string& own_state,
                                                             const std::string& task_id,
                                                             const std::set<std::string>* members,
                                                             const AgentStats& stats) {
  if (now_s - last_sent_s_ < period_s_) return std::nullopt;
  last_sent_s_ = now_s;
  HeartbeatMessage h;
  h.utime_us = detail::Micros(now_s);
  h.robot = robot_id_;
  h.state = !status_override_.empty() ? status_override_ : own_state;
  h.task_id = task_id;
  if (members) h.members.assign(members->begin(), members->end());
  h.x = x_;
  h.y = y_;
  h.yaw = yaw_;
  h.localized = localized_;
  h.messages_sent = static_cast<int32_t>(stats.messages_sent + 1);
  h.messages_received = static_cast<int32_t>(stats.messages_received);
  h.messages_dropped = static_cast<int32_t>(stats.messages_dropped);
  h.messages_resent = static_cast<int32_t>(stats.messages_resent);
  h.incarnation = incarnation_;
  return h;
}

}  // namespace iq::agent

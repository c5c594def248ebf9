#include "info_store.hpp"

#include <algorithm>
#include <cmath>

#include "agent_util.hpp"

namespace iq::agent {

InfoStore::InfoStore(std::string robot_id, Iis a_priori, double info_ttl_s, double communication_scale)
    : robot_id_(std::move(robot_id)), goal_name_(kGoalPrefix + robot_id_), a_priori_(std::move(a_priori)),
      info_ttl_s_(info_ttl_s), communication_scale_(communication_scale), sensed_at_s_(-detail::kNever) {}

InformationInstance InfoStore::ToLocal(const InformationInstance& info) const {
  return RenameEntity(RenameEntity(info, robot_id_, kLocal), goal_name_, kGoal);
}

InformationInstance InfoStore::ToNetwork(const InformationInstance& info) const {
  return RenameEntity(RenameEntity(info, kLocal, robot_id_), kGoal, goal_name_);
}

SolutionTree InfoStore::ToNetwork(const SolutionTree& tree) const {
  return RenameEntities(RenameEntities(tree, kLocal, robot_id_), kGoal, goal_name_);
}

bool InfoStore::UpdateSensed(std::vector<SensedValue> values, double now_s) {
  const bool had = now_s - sensed_at_s_ <= info_ttl_s_;
  bool appeared = false;
  for (const auto& v : values) {
    bool before = false;
    for (const auto& o : sensed_) before |= had && o.sensor == v.sensor && o.info == v.info;
    appeared |= !before;
  }
  sensed_ = std::move(values);
  sensed_at_s_ = now_s;
  return appeared;
}

void InfoStore::SetAPrioriValue(const InformationInstance& info, std::vector<double> payload) {
  a_priori_values_[info.ToString()] = std::move(payload);
}

bool InfoStore::Receive(const InfoMessage& m, double now_s) {
  const std::string key = Key(m.info, m.source);
  auto it = received_.find(key);
  const bool is_new = it == received_.end();
  // New, or the coalition behind it changed (which can make a solution acyclic or not), or its
  // cost (which decides between solutions).
  // A value of quality 0 is no observation (Observations): one that gains a quality is new too.
  const bool changed = is_new || it->second.msg.members != m.members || it->second.msg.cost != m.cost ||
                       (it->second.msg.quality <= 0.0) != (m.quality <= 0.0);
  std::vector<std::array<double, 4>> poses;
  if (!is_new) poses = std::move(it->second.poses);
  if (changed) poses.clear();  // another coalition behind it
  const double sent_s = static_cast<double>(m.utime_us) * 1e-6;
  const auto v = kinds_.Of(m.info.type) == ValueKind::kPose ? Decode(ValueKind::kPose, m.payload) : std::nullopt;
  if (!v) {
    poses.clear();
  } else if (poses.empty() || sent_s > poses.back()[0]) {
    // (a duplicated or reordered value, sent no later than the last, says nothing about the rate)
    const Pose2& p = v->pose.pose;
    if (!poses.empty()) {
      const auto& last = poses.back();
      const double dt = sent_s - last[0];
      // Faster than any robot here drives (2 m/s, 3 rad/s): a new estimate, not motion.
      if (std::hypot(p.x - last[1], p.y - last[2]) > 2.0 * dt + 0.05 ||
          std::abs(WrapAngle(p.theta - last[3])) > 3.0 * dt + 0.05)
        poses.clear();
    }
    poses.push_back({sent_s, p.x, p.y, p.theta});
    while (poses.size() > 2 && poses.back()[0] - poses[1][0] >= predict_window_s_) poses.erase(poses.begin());
  }
  received_[key] = Received{m, now_s, std::move(poses)};
  return changed;
}

std::optional<Pose2> InfoStore::Predicted(const Received& r, double now_s) const {
  if (predict_horizon_s_ <= 0.0 || r.poses.size() < 2) return std::nullopt;
  const auto& a = r.poses.front();
  const auto& b = r.poses.back();
  if (static_cast<double>(r.msg.utime_us) * 1e-6 != b[0]) return std::nullopt;  // an older value came last
  const double span = b[0] - a[0];
  if (span < 0.5 * predict_window_s_) return std::nullopt;  // too short to tell a rate from noise
  const double ahead = std::clamp(now_s - b[0], 0.0, predict_horizon_s_);
  const double k = ahead / span;
  return Pose2{b[1] + k * (b[1] - a[1]), b[2] + k * (b[2] - a[2]), WrapAngle(b[3] + k * WrapAngle(b[3] - a[3]))};
}

int InfoStore::Forget(const std::string& source) {
  int n = 0;
  for (auto it = received_.begin(); it != received_.end();) {
    if (it->second.msg.source == source) {
      it = received_.erase(it);
      ++n;
    } else {
      ++it;
    }
  }
  return n;
}

std::vector<Observation> InfoStore::Observations(double now_s, const std::set<std::string>& restrict_to) const {
  return Observations(now_s, restrict_to, nullptr);
}

std::vector<Observation> InfoStore::Observations(double now_s, const std::set<std::string>& restrict_to,
                                                 const std::function<bool(const InfoMessage&)>& keep) const {
  std::vector<Observation> out;
  if (now_s - sensed_at_s_ <= info_ttl_s_)
    for (const auto& s : sensed_)
      out.push_back(Observation{s.info, Observation::Source::kSensor, s.sensor, "", s.quality});
  for (const auto& [key, r] : received_) {
    if (now_s - r.at_s > info_ttl_s_) continue;
    if (!restrict_to.empty() && !restrict_to.count(r.msg.source)) continue;
    // A value of IQ 0 (Def. 4.1.1: its sensor model gives it no chance of being right, e.g. a
    // sighting beyond the model's range or outside its view) is no information: a solution
    // built on it is not executable. Before, a requester formed coalitions of quality 0 with
    // it (a monitor robot of Fig. 7.2 on a teammate's sighting of the target at the edge of its
    // range), Alg. 7 relaxed them at once, and the search for a coalition that works restarted
    // after each. This robot's own sensed values stay: Alg. 7 improves or relaxes those.
    if (r.msg.quality <= 0.0) continue;
    if (keep && !keep(r.msg)) continue;
    out.push_back(Observation{ToLocal(r.msg.info), Observation::Source::kCommunicated, "", r.msg.source,
                              r.msg.quality, r.msg.cost});
  }
  for (const auto& a : a_priori_) out.push_back(Observation{a, Observation::Source::kAPriori, "", "", 1.0});
  return out;
}

const std::vector<double>* InfoStore::PayloadOf(const Observation& o, double now_s) const {
  if (o.source == Observation::Source::kSensor) {
    if (now_s - sensed_at_s_ > info_ttl_s_) return nullptr;
    for (const auto& s : sensed_)
      if (s.sensor == o.sensor && s.info == o.info) return &s.payload;
    return nullptr;
  }
  if (o.source == Observation::Source::kCommunicated) {
    auto it = received_.find(Key(ToNetwork(o.info), o.robot));
    if (it == received_.end() || now_s - it->second.at_s > info_ttl_s_) return nullptr;
    return &it->second.msg.payload;
  }
  auto it = a_priori_values_.find(o.info.ToString());
  if (it != a_priori_values_.end()) return &it->second;
  static const std::vector<double> kEmpty;
  return &kEmpty;
}

std::optional<EvaluatedInfo> InfoStore::LeafNow(const Observation& o, double now_s) const {
  const std::vector<double>* payload = PayloadOf(o, now_s);
  if (!payload) return std::nullopt;
  auto v = Decode(kinds_.Of(o.info.type), *payload);
  if (!v) return std::nullopt;
  double q = 1.0;
  if (o.source == Observation::Source::kSensor) {
    for (const auto& s : sensed_)
      if (s.sensor == o.sensor && s.info == o.info) q = s.quality;
  } else if (o.source == Observation::Source::kCommunicated) {
    auto it = received_.find(Key(ToNetwork(o.info), o.robot));  // found: PayloadOf found it
    q = it->second.msg.quality * communication_scale_;
    if (v->kind == ValueKind::kPose)
      if (const auto p = Predicted(it->second, now_s)) v->pose.pose = *p;
  }
  return EvaluatedInfo{std::move(*v), q};
}

bool InfoStore::CoalitionOf(const LocalCoalitionSolution& lcs, double& cost, std::set<std::string>& members,
                            bool* through_self, const std::function<bool(const InformationInstance&)>& may_pass) const {
  cost = lcs.cost;
  members = lcs.members;
  if (through_self) *through_self = false;
  std::set<std::string> counted;
  bool acyclic = true;
  for (const Observation& o : lcs.used) {
    if (o.source != Observation::Source::kCommunicated) continue;
    auto it = received_.find(Key(ToNetwork(o.info), o.robot));
    if (it == received_.end()) continue;
    if (counted.insert(it->first).second) cost += it->second.msg.cost;
    for (const auto& m : it->second.msg.members) {
      if (m == robot_id_) {
        if (may_pass && may_pass(o.info)) {
          if (through_self) *through_self = true;
        } else {
          acyclic = false;
        }
      }
      members.insert(m);
    }
  }
  return acyclic;
}

bool InfoStore::BuildsOnDerived(const LocalCoalitionSolution& lcs, const std::string& requester) const {
  for (const Observation& o : lcs.used) {
    if (o.source != Observation::Source::kCommunicated) continue;
    auto it = received_.find(Key(ToNetwork(o.info), o.robot));
    if (it == received_.end()) continue;
    for (const auto& m : it->second.msg.members) {
      if (o.robot == requester ? m != requester : m == requester) return true;
    }
  }
  return false;
}

}  // namespace iq::agent

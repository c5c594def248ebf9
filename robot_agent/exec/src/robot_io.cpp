#include "iq/exec/robot_io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace iq::exec {

FiducialSightings::FiducialSightings(MarkerCatalog markers, std::string self, const ExecutionParams& params,
                                     double quality_filter_s, uint64_t seed, double hold_s, double stale_s)
    : markers_(std::move(markers)), self_(std::move(self)), params_(params), filter_(quality_filter_s, 0.5),
      rng_(seed), hold_s_(hold_s), stale_s_(stale_s) {}

void FiducialSightings::AddFrame(double stamp, const std::vector<TagDetection>& detections,
                                 const std::vector<Eigen::Vector2d>& env_samples, const std::string& goal_entity) {
  std::map<std::string, std::pair<double, Pose2>> best;  // entity -> (margin, body pose)
  for (const auto& d : detections) {
    const TagMount* mount = markers_.Find(d.tag_id);
    if (!mount || mount->entity == self_) continue;
    const Pose2 body = BodyPoseFromTag(*mount, d.xy, d.normal_yaw);
    const std::string entity = !goal_entity.empty() && mount->entity == goal_entity ? "goal" : mount->entity;
    auto it = best.find(entity);
    if (it == best.end() || d.margin > it->second.first) best[entity] = {d.margin, body};
  }
  for (auto it = held_.begin(); it != held_.end();) {
    it = stamp - it->second.first > hold_s_ ? held_.erase(it) : std::next(it);
  }
  for (const auto& [entity, mp] : best) {
    const Pose2& p = mp.second;
    agent::SensedValue v;
    v.info = ParseInstance("F_R(" + entity + ", local)");
    v.sensor = "fiducial";
    v.payload = {p.x, p.y, p.theta};
    // Environment samples on the target's own body carry little risk: PrepareTargetSamples gives
    // them a likelihood ~1 of being the target (Sec. 4.1.2).
    const double q = MeasureRelativeIq(params_.fiducial, Eigen::Vector2d(p.x, p.y), env_samples, params_.risk,
                                       params_.uncertainty_samples, rng_, params_.target_radius);
    v.quality = filter_.Update(entity, q, stamp);
    held_[entity] = {stamp, v};
  }
  last_frame_s_ = stamp;
}

std::vector<agent::SensedValue> FiducialSightings::Current(double now_s) const {
  std::vector<agent::SensedValue> out;
  if (now_s - last_frame_s_ > stale_s_) return out;
  for (const auto& [entity, tv] : held_) {
    if (now_s - tv.first <= hold_s_) out.push_back(tv.second);
  }
  return out;
}

void TeammateRelay::OnInfo(const agent::InfoMessage& m, double now_s) {
  agent_.OnInfo(m, now_s);
  if (m.source == self_) return;
  received_[m.info.ToString() + "@" + m.source] = ReceivedValue{m.source, m.info, m.payload, m.quality, now_s};
  if (m.info.type == "F_R" && m.info.referents.size() == 2 && m.info.referents[0].name == self_ &&
      m.info.referents[1].name == m.source && m.payload.size() >= 3) {
    seen_by_[m.source] = {now_s, Pose2{m.payload[0], m.payload[1], m.payload[2]}};
  }
}

void TeammateRelay::OnHeartbeat(const agent::HeartbeatMessage& m, double now_s) {
  agent_.OnHeartbeat(m, now_s);
  heartbeats_[m.robot] = m;
}

std::optional<Pose2> TeammateRelay::SeenBy(const std::string& other, double now_s, double ttl) const {
  const auto it = seen_by_.find(other);
  if (it == seen_by_.end() || now_s - it->second.first > ttl) return std::nullopt;
  return it->second.second;
}

std::vector<ReceivedValue> TeammateRelay::Received(double now_s, double ttl) const {
  std::vector<ReceivedValue> out;
  for (const auto& [k, r] : received_) {
    if (now_s - r.at_s <= ttl) out.push_back(r);
  }
  return out;
}

const agent::HeartbeatMessage* TeammateRelay::Heartbeat(const std::string& robot) const {
  const auto it = heartbeats_.find(robot);
  return it == heartbeats_.end() ? nullptr : &it->second;
}

MsDeltaDriver::MsDeltaDriver(const ExecutionParams& params, double helper_v_max, uint64_t seed)
    : keep_(params),
      grid_(SampleCommands(helper_v_max, params.schemas.omega_max, params.command_speeds, params.command_turns)),
      helper_([&] {
        MotorSchemaParams m = params.schemas;
        m.v_max = helper_v_max;
        return m;
      }(), params.follow_min_range + params.helper_place_margin),
      rng_(seed) {
  keep_.schemas.v_max = helper_v_max;
}

MsDeltaDriver::Step MsDeltaDriver::Run(const agent::CoalitionAgent& agent, const TeammateRelay& relay,
                                       const Perception& p, const std::string& self, double now_s) {
  Step out;
  // The pose of robot r relative to this one: this robot sees it, or r sends what it sees of this
  // robot (the other direction of the sensor constraint).
  const auto pose_of = [&](const std::string& r) -> std::optional<Pose2> {
    for (const auto& v : p.sensed) {
      if (v.info.type == "F_R" && v.info.referents[0].name == r && v.payload.size() >= 3) {
        return Pose2{v.payload[0], v.payload[1], v.payload[2]};
      }
    }
    if (const auto seen = relay.SeenBy(r, now_s, 1.0)) return InversePose(*seen);
    return std::nullopt;
  };
  const auto range = [](const std::optional<Pose2>& q) {
    return q ? std::hypot(q->x, q->y) : std::numeric_limits<double>::infinity();
  };
  for (const auto& r : agent.Helping(now_s)) {
    const auto hb = agent.LastHeartbeat(r);
    if (!hb || hb->state != "executing" ||
        std::find(hb->members.begin(), hb->members.end(), self) == hb->members.end())
      continue;
    const auto pose = pose_of(r);
    if (out.helped.empty() || range(pose) < range(out.helped_pose)) {
      out.helped = r;
      out.helped_pose = pose;
    }
  }
  if (out.helped.empty()) {
    helper_.Reset();
    return out;
  }
  const Command u = helper_.Step(out.helped, out.helped_pose, p.laser_points, now_s);
  out.command = KeepProvidedViews(u, agent, now_s, p, keep_, grid_, rng_);
  out.kept_views = out.command.v != u.v || out.command.omega != u.omega;
  helper_.Executed(out.command);
  return out;
}

}  // namespace iq::exec

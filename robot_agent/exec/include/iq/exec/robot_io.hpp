#pragma once
/// @file
/// What a robot_agent node does between its ROS topics and the agent, as classes without ROS so
/// that they are unit-tested: the fiducial EPS's detections turned into information instances
/// (FiducialSightings), the teammates' messages kept for the execution layer (TeammateRelay), and
/// MS^Delta on a robot that helps without an MS of its own (MsDeltaDriver, Alg. 3).

#include <Eigen/Core>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "iq/agent/coalition_agent.hpp"
#include "iq/exec/iq_execution.hpp"
#include "iq/exec/localization.hpp"

namespace iq::exec {

/// One tag seen in a frame of the fiducial sensor, in base_link.
struct TagDetection {
  int tag_id{0};
  Eigen::Vector2d xy{Eigen::Vector2d::Zero()};  ///< the tag's centre
  double normal_yaw{0.0};                        ///< direction of its outward normal
  double margin{0.0};                            ///< the detector's decision margin
};

/// The fiducial EPS as information: per frame, one F_R(entity, local) for each entity seen (the
/// tag with the best decision margin), the body pose from where its tag is mounted, and its IQ
/// measure from the sensor model and the laser's environment samples (Sec. 4.1.2), low-passed per
/// entity. A sighting is held `hold_s` across missed frames; none is given when no frame came for
/// `stale_s`. Tags of this robot itself and tags not in the marker catalogue are ignored.
class FiducialSightings {
 public:
  FiducialSightings(MarkerCatalog markers, std::string self, const ExecutionParams& params,
                    double quality_filter_s, uint64_t seed, double hold_s = 0.4, double stale_s = 0.5);
  /// A frame at `stamp`; the marker entity `goal_entity` is named "goal" (the task's goal).
  void AddFrame(double stamp, const std::vector<TagDetection>& detections,
                const std::vector<Eigen::Vector2d>& env_samples, const std::string& goal_entity);
  /// The sightings in force at `now_s`.
  std::vector<agent::SensedValue> Current(double now_s) const;

 private:
  MarkerCatalog markers_;
  std::string self_;
  ExecutionParams params_;
  QualityFilter filter_;
  std::mt19937_64 rng_;
  double hold_s_, stale_s_;
  double last_frame_s_{-1e9};
  std::map<std::string, std::pair<double, agent::SensedValue>> held_;  ///< entity -> (stamp, value)
};

/// Passes every message to the agent and keeps what the execution layer needs besides: the
/// information teammates sent (Perception::received), what each teammate sees of this robot
/// (F_R(self, X) sent by X, for MS^Delta) and their last heartbeats.
class TeammateRelay : public agent::MessageSink {
 public:
  TeammateRelay(agent::CoalitionAgent& agent, std::string self) : agent_(agent), self_(std::move(self)) {}
  void OnInfo(const agent::InfoMessage& m, double now_s) override;
  void OnRequest(const agent::RequestMessage& m, double now_s) override { agent_.OnRequest(m, now_s); }
  void OnSetup(const agent::SetupMessage& m, double now_s) override { agent_.OnSetup(m, now_s); }
  void OnHeartbeat(const agent::HeartbeatMessage& m, double now_s) override;
  /// This robot's pose in `other`'s frame as `other` last saw it, if within `ttl` seconds.
  std::optional<Pose2> SeenBy(const std::string& other, double now_s, double ttl) const;
  /// Information teammates sent within `ttl` seconds.
  std::vector<ReceivedValue> Received(double now_s, double ttl) const;
  const agent::HeartbeatMessage* Heartbeat(const std::string& robot) const;

 private:
  agent::CoalitionAgent& agent_;
  std::string self_;
  std::map<std::string, std::pair<double, Pose2>> seen_by_;
  std::map<std::string, ReceivedValue> received_;
  std::map<std::string, agent::HeartbeatMessage> heartbeats_;
};

/// MS^Delta on a robot without an MS of its own (Alg. 3). It moves only for a robot whose
/// coalition it is committed to (that robot's heartbeat names it among the members of what it
/// executes), and holds its place relative to the nearest such robot whose pose it knows, in
/// either direction of the sensing constraint: from its own sighting of it, or from what that
/// robot sees of it (TeammateRelay::SeenBy). Every sighting it provides stays in view
/// (KeepProvidedViews).
class MsDeltaDriver {
 public:
  MsDeltaDriver(const ExecutionParams& params, double helper_v_max, uint64_t seed);
  struct Step {
    Command command;
    std::string helped;               ///< "" when it helps nobody in motion
    std::optional<Pose2> helped_pose;  ///< the helped robot in base_link
    bool kept_views{false};            ///< KeepProvidedViews changed the command
  };
  Step Run(const agent::CoalitionAgent& agent, const TeammateRelay& relay, const Perception& p,
           const std::string& self, double now_s);

 private:
  ExecutionParams keep_;  ///< the execution parameters at the helper's speed
  std::vector<Command> grid_;
  FormationHelper helper_;
  std::mt19937_64 rng_;
};

}  // namespace iq::exec

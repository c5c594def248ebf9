// robot_agent: one robot's IQ-ASyMTRe / IQ-ASyMTRe+ agent as a roscpp node. Sensors in (camera
// or a rig of cameras camera_<i>, scan, gps, odom) through the perception EPSs, LCM between
// robots, cmd_vel out. It knows only what its sensors and teammates tell it: no ground truth.
#include <CLI/CLI.hpp>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/Twist.h>
#include <lcm/lcm-cpp.hpp>
#include <nav_msgs/Odometry.h>
#include <nlohmann/json.hpp>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Bool.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "iq_lcm/channels.hpp"
#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/lcm_transport.hpp"
#ifdef IQ_HAVE_BIDDER
#include "iq/agent/task_bidder.hpp"
#include "iq/auction/auction_client.hpp"
#endif
#include "iq/exec/iq_execution.hpp"
#include "iq/exec/localization.hpp"
#include "iq/exec/push_box.hpp"
#include "iq/exec/robot_io.hpp"
#include "iq/exec/task_session.hpp"
#include "iq/exec/track.hpp"
#ifdef IQ_HAVE_BIDDER
#include "iq/exec/auction_session.hpp"
#endif
#include "iq/perception/fiducial_rig.h"
#include "iq/perception/laser_eps.h"
#include "iq_lcm/task_status_t.hpp"
#include "robot_config.hpp"

namespace {

using iq::InformationInstance;
using iq::ParseInstance;
using iq::Pose2;
namespace agent = iq::agent;
namespace exec = iq::exec;

struct Options {
  std::string config;
  std::string id;
  std::string lcm_url{agent::kDefaultLcmUrl};
  std::string task_id;
  std::string ms_class;
  std::vector<double> goal;
  std::vector<double> goal_offset;
  std::string goal_entity{"goal"};
  std::string reference;
  std::vector<double> offset;
  std::string box;
  double push_heading_deg{0.0};
  double push_distance{0.0};
  double push_offset{0.0};
  double goal_clearance{0.0};
  std::string target;
  std::string tracker{"iq"};
  std::string strategy{"miniis"};
  double target_memory_s{20.0};
  long long seed{-1};
  double start_yaw_deg{0.0};
  double start_delay{2.0};
  double rate{20.0};
  bool auction{false};
  bool check{false};
  double decide_after{0.6};
  double release_after{12.0};
  double search_time{30.0};
  double v_max{-1.0};
  double net_loss{0.0}, net_duplicate{0.0}, net_reorder{0.0};
  std::vector<double> net_delay_ms;
  uint64_t net_seed{1};
  std::string auth_key;
  double auth_window{-1};
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"robot_agent: one robot's IQ-ASyMTRe+ agent (roscpp node, LCM between robots). "
               "Topics are relative to the robot's namespace /<id>/."};
  app.add_option("--config", o.config, "robot config YAML (config/robots/*.yaml)")->required();
  app.add_option("--id", o.id, "robot id (also the ROS namespace); default: robot.id of the config");
  app.add_option("--lcm-url", o.lcm_url, "LCM URL")->capture_default_str();
  app.add_option("--task-id", o.task_id, "task id of the assigned MS class");
  app.add_option("--ms-class", o.ms_class, "assigned MS class: goto-global, goto-relative, maintain-formation");
  app.add_option("--goal", o.goal, "goal x y in map (goto-*)")->expected(2);
  app.add_option("--goal-offset", o.goal_offset,
                 "goto-*: this robot's place at the goal, x y relative to it in map axes (a team sent to one goal)")
      ->expected(2);
  app.add_option("--goal-entity", o.goal_entity, "the marker entity that stands for 'goal'")->capture_default_str();
  app.add_option("--reference", o.reference, "reference robot (maintain-formation)");
  app.add_option("--offset", o.offset, "place x y in the reference's frame (maintain-formation)")->expected(2);
  app.add_option("--box", o.box, "push-box-to-goal: the box entity to push (a body of the marker file)");
  app.add_option("--push-heading-deg", o.push_heading_deg,
                 "push-box-in-line: the direction to push the box in, map frame, degrees")
      ->capture_default_str();
  app.add_option("--push-distance", o.push_distance, "push-box-in-line: how far to push the box, m")
      ->check(CLI::PositiveNumber);
  app.add_option("--push-offset", o.push_offset,
                 "push-box-to-goal: this robot's place on the box's face, m left of the line of pushing through its "
                 "centre (two pushers take a place each)")
      ->capture_default_str();
  app.add_option("--goal-clearance", o.goal_clearance,
                 "push-box-to-goal: the box stops this far short of the goal, on the line from the box, m")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--strategy", o.strategy,
                 "the required information of the task's MS: miniis (the approximated MinIIS, Alg. 5) or "
                 "select-one (the first MS implementation only, Sec. 7.2.2)")
      ->capture_default_str();
  app.add_option("--target", o.target, "track: the target entity to keep in view (a tagged marker)");
  app.add_option("--tracker", o.tracker, "track: the tracker, iq (Algorithm 4) or vfh (the VFH baseline)")
      ->capture_default_str();
  app.add_option("--target-memory", o.target_memory_s,
                 "track: seconds the last seen position of a lost target is gone to")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", o.seed, "execution seed instead of the config's execution.seed (repeated runs)");
  app.add_option("--start-yaw-deg", o.start_yaw_deg,
                 "start heading prior of a GPS robot (operator-supplied; refined from the GPS track)")
      ->capture_default_str();
  app.add_option("--start-delay", o.start_delay, "seconds of sensing before the MS class starts")->capture_default_str();
  app.add_option("--rate", o.rate, "control rate, Hz")->capture_default_str();
  app.add_flag("--auction", o.auction,
               "take tasks from the auctioneer (Alg. 12): search for an executable coalition for each "
               "announced task this robot can lead, bid it, execute what it wins; excludes --ms-class");
  app.add_option("--net-loss", o.net_loss, "injected on receive: probability a message is lost")->check(CLI::Range(0.0, 1.0));
  app.add_option("--net-delay-ms", o.net_delay_ms, "injected on receive: delay mean and sd, ms")->expected(2);
  app.add_option("--net-duplicate", o.net_duplicate, "injected on receive: probability a message arrives twice")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--net-reorder", o.net_reorder, "injected on receive: probability a message is overtaken by later ones")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--net-seed", o.net_seed, "seed of the injected message faults")->capture_default_str();
  app.add_option("--auth-key", o.auth_key,
                 "team key file of authenticated messages (instead of the config's auth.key; docs/robot_config.md)");
  app.add_option("--auth-window", o.auth_window,
                 "seconds a message's timestamp may differ from now (instead of the config's auth.window_s, 30)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--check", o.check, "load and validate the robot config and the task options, then exit (no ROS, no LCM)");
  app.add_option("--v-max", o.v_max, "top speed of this robot's own MS, m/s (overrides execution.v_max of the config)")
      ->check(CLI::PositiveNumber);
  app.add_option("--release-after", o.release_after,
                 "--auction: give a won task back (RELEASED) after this many seconds without a coalition")
      ->capture_default_str();
  app.add_option("--search-time", o.search_time,
                 "--auction: a find-entity IMS task fails after this many seconds without its entity in view")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--decide-after", o.decide_after,
                 "--auction: seconds of search before bidding (capped by the bid deadline)")
      ->capture_default_str();
  app.allow_extras();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  iq::node::RobotConfig cfg;
  try {
    cfg = iq::node::LoadRobotConfig(o.config, o.id);
  } catch (const std::exception& e) {
    std::cerr << "robot_agent: " << e.what() << "\n";
    return 2;
  }
  const std::string self = cfg.robot.id;
  if (!o.auth_key.empty()) {
    try {
      cfg.auth_key = iq::net::LoadAuthKey(o.auth_key);
      cfg.auth_key_file = o.auth_key;
    } catch (const std::exception& e) {
      std::cerr << "robot_agent: --auth-key: " << e.what() << "\n";
      return 2;
    }
  }
  if (o.auth_window > 0) cfg.auth_window_s = o.auth_window;
  const iq::net::Authenticator::Options auth_options{cfg.auth_key, self, cfg.auth_window_s};
  if (o.seed >= 0) cfg.execution.seed = static_cast<uint64_t>(o.seed);
  if (o.v_max > 0) cfg.execution.schemas.v_max = o.v_max;
  std::optional<exec::MsTask> task;
  if (o.auction && !o.ms_class.empty()) {
    std::cerr << "robot_agent: --auction and --ms-class exclude each other (an auction robot's tasks come from the auctioneer)\n";
    return 2;
  }
#ifndef IQ_HAVE_BIDDER
  if (o.auction) {
    std::cerr << "robot_agent: built without the allocation library (IQ_BUILD_ALLOCATION=OFF): no --auction\n";
    return 2;
  }
#endif
  if (!o.ms_class.empty()) {
    exec::MsTask t;
    t.task_id = o.task_id.empty() ? self + "_task" : o.task_id;
    t.ms_class = o.ms_class;
    if (o.goal.size() == 2) t.goal = Eigen::Vector2d(o.goal[0], o.goal[1]);
    if (o.goal_offset.size() == 2) t.goal_offset = Eigen::Vector2d(o.goal_offset[0], o.goal_offset[1]);
    t.goal_entity = o.goal_entity;
    t.reference = o.reference;
    if (o.offset.size() == 2) t.offset = Eigen::Vector2d(o.offset[0], o.offset[1]);
    t.tolerance = cfg.goal_tolerance;
    const bool pushes = t.ms_class == "push-box-to-goal" || t.ms_class == "push-box-in-line";
    if (pushes) {
      // F_O of the box and of this robot from the marker file (config).
      const auto box_half = o.box.empty() ? std::nullopt : cfg.markers.HalfExtents(o.box);
      if (!box_half) {
        std::cerr << "robot_agent: " << o.config << ": " << t.ms_class << " needs --box naming a body of the marker file"
                  << (o.box.empty() ? "" : " ('" + o.box + "' has no body with front/back and left/right tags there)")
                  << "\n";
        return 2;
      }
      t.box = o.box;
      t.box_half = *box_half;
      if (const auto self_half = cfg.markers.HalfExtents(self)) t.robot_half = self_half->x();
      t.goal_clearance = o.goal_clearance;
      t.push_offset = o.push_offset;
      if (std::abs(o.push_offset) > t.box_half.y() + t.box_half.x()) {
        std::cerr << "robot_agent: --push-offset " << o.push_offset << " is off the box (" << o.box << ")\n";
        return 2;
      }
      if (t.ms_class == "push-box-in-line") {
        if (o.push_distance <= 0) {
          std::cerr << "robot_agent: push-box-in-line needs --push-distance (how far to push the box, m)\n";
          return 2;
        }
        t.push_heading = o.push_heading_deg * M_PI / 180.0;
        t.push_distance = o.push_distance;
      }
    } else if (!o.box.empty()) {
      std::cerr << "robot_agent: --box is for push-box-to-goal and push-box-in-line\n";
      return 2;
    }
    if (!pushes && o.push_distance > 0) {
      std::cerr << "robot_agent: --push-distance is for push-box-in-line\n";
      return 2;
    }
    try {
      exec::CheckStrategy(o.strategy);
    } catch (const std::exception& e) {
      std::cerr << "robot_agent: --strategy: " << e.what() << "\n";
      return 2;
    }
    t.strategy = o.strategy;
    if (t.ms_class == "track") {
      if (o.target.empty()) {
        std::cerr << "robot_agent: track needs --target naming the target entity\n";
        return 2;
      }
      try {
        exec::CheckTracker(o.tracker);
      } catch (const std::exception& e) {
        std::cerr << "robot_agent: --tracker: " << e.what() << "\n";
        return 2;
      }
      t.track.target = o.target;
      t.track.tracker = o.tracker;
    } else if (t.ms_class == "monitor") {
      if (o.target.empty()) {
        std::cerr << "robot_agent: monitor needs --target naming the target entity\n";
        return 2;
      }
      t.track.target = o.target;  // the placeholder `target` of the robot config's implementations
    } else if (!o.target.empty()) {
      std::cerr << "robot_agent: --target is for track and monitor\n";
      return 2;
    }
    // explore and monitor: the sensed entities that are not teammates.
    t.explore.objects = cfg.entities.objects;
    try {
      exec::CheckMsClass(t.ms_class);
    } catch (const std::exception& e) {
      std::cerr << "robot_agent: " << e.what() << "\n";
      return 2;
    }
    if (t.ms_class == "maintain-formation" && (t.reference.empty() || o.offset.size() != 2)) {
      std::cerr << "robot_agent: maintain-formation needs --reference and --offset\n";
      return 2;
    }
    if (t.ms_class == "maintain-formation" && o.goal_offset.size() == 2) {
      std::cerr << "robot_agent: --goal-offset is for goto-* (maintain-formation has --offset)\n";
      return 2;
    }
    if (t.ms_class != "maintain-formation" && t.ms_class != "track" && t.ms_class != "explore" &&
        t.ms_class != "monitor" && t.ms_class != "push-box-in-line" && o.goal.size() != 2) {
      std::cerr << "robot_agent: " << t.ms_class << " needs --goal X Y\n";
      return 2;
    }
    task = t;
  }

  if (o.check) {
    try {
      if (task)
        exec::RequiredInformation(cfg.robot, task->ms_class, task->reference, task->box, task->track.target,
                                  task->strategy);
    } catch (const std::exception& e) {
      std::cerr << "robot_agent: " << o.config << ": " << e.what() << "\n";
      return 2;
    }
    std::cout << o.config << ": robot " << self << " ok" << (task ? ", task " + task->task_id + " (" + task->ms_class + ")" : "")
              << (o.auction ? ", bids in auctions" : "") << "\n";
    return 0;
  }

  ros::init(argc, argv, "robot_agent_" + self, ros::init_options::NoRosout);
  ros::NodeHandle nh("/" + self);
  ros::NodeHandle pnh("~");

  agent::LcmTransport transport(o.lcm_url, self, cfg.types);
  if (!transport.good()) {
    std::cerr << "robot_agent: cannot open LCM at " << o.lcm_url << "\n";
    return 3;
  }
  iq::net::NetFaults faults;
  faults.loss = o.net_loss;
  faults.duplicate = o.net_duplicate;
  faults.reorder = o.net_reorder;
  faults.seed = o.net_seed;
  if (o.net_delay_ms.size() == 2) {
    faults.delay_mean_ms = o.net_delay_ms[0];
    faults.delay_sd_ms = o.net_delay_ms[1];
  }
  try {
    transport.SetFaults(faults);
  } catch (const std::exception& e) {
    std::cerr << "robot_agent: --net-*: " << e.what() << "\n";
    return 2;
  }
  if (faults.active())
    std::cerr << "robot_agent: injecting message faults on receive: loss " << faults.loss << ", delay "
              << faults.delay_mean_ms << " +- " << faults.delay_sd_ms << " ms, duplicate " << faults.duplicate
              << ", reorder " << faults.reorder << ", seed " << faults.seed << "\n";
  try {
    transport.SetAuth(auth_options);
  } catch (const std::exception& e) {
    std::cerr << "robot_agent: authentication: " << e.what() << "\n";
    return 2;
  }
  if (cfg.auth_key)
    std::cerr << "robot_agent: authenticated messages: team key " << cfg.auth_key_file << ", window "
              << cfg.auth_window_s << " s\n";
  else
    std::cerr << "robot_agent: warning: no team key (auth.key / --auth-key): messages are sent bare and "
                 "accepted unverified\n";
  lcm::LCM status_lcm(o.lcm_url);
  iq::net::Authenticator status_auth(auth_options);  // the task status this node sends itself
  // This run of the process, announced in every heartbeat (issue 15, item 5): wall-clock
  // microseconds at start, so a robot restarted after kill -9 announces a larger one and its
  // teammates release what they held with the dead run.
  cfg.agent.incarnation = std::chrono::duration_cast<std::chrono::microseconds>(
                              std::chrono::system_clock::now().time_since_epoch())
                              .count();
  std::cerr << "robot_agent: " << self << " incarnation " << cfg.agent.incarnation << "\n";
  agent::CoalitionAgent ag(cfg.robot, cfg.costs, cfg.entities, cfg.options, cfg.agent, transport);
  exec::TeammateRelay tee(ag, self);
  transport.SetSink(&tee);

#ifdef IQ_HAVE_BIDDER
  // Alg. 12: the robot side of the auction; one bidder per robot, for the MS classes it has
  // that lead a task on their own (goto-*; maintain-formation needs a reference robot).
  std::unique_ptr<iq::auction::AuctionClient> auction_client;
  std::unique_ptr<agent::TaskBidder> bidder;
  if (o.auction) {
    iq::auction::AuctionClient::Options ao;
    ao.robot_id = self;
    ao.faults = faults;  // the same radio; a random stream of its own
    ao.faults.seed = faults.seed * 2654435761u + 1;
    ao.auth_key = cfg.auth_key;
    ao.auth_window_s = cfg.auth_window_s;
    auction_client = std::make_unique<iq::auction::AuctionClient>(o.lcm_url, ao);
    if (!auction_client->good()) {
      std::cerr << "robot_agent: cannot open the auction's LCM at " << o.lcm_url << "\n";
      return 3;
    }
    agent::TaskBidder::Config bc;
    bc.decide_after_s = o.decide_after;
    bc.ims_cost = cfg.costs.ms + cfg.costs.es_eps;  // find-entity: its MS and its fiducial EPS
    bc.cs_cost = cfg.costs.cs;
    for (const auto& c : cfg.robot.ms_classes) {
      if (c.name == "maintain-formation") continue;
      try {
        bc.requirements[c.name] = exec::RequiredInformation(cfg.robot, c.name);
        std::cerr << "[" << self << "] bids for " << c.name << " tasks, requiring "
                  << iq::ToString(bc.requirements[c.name]) << "\n";
      } catch (const std::exception& e) {
        std::cerr << "[" << self << "] cannot bid for " << c.name << ": " << e.what() << "\n";
      }
    }
    bidder = std::make_unique<agent::TaskBidder>(ag, *auction_client, bc);
  }
#endif

  // MS^Delta when this robot helps without an MS of its own (Alg. 3).
  exec::MsDeltaDriver ms_delta(cfg.execution, cfg.helper_v_max, cfg.execution.seed + 29);

  // --- perception --------------------------------------------------------------------------
  // The fiducial sensor: one camera, or a rig of several (hardware.camera.rig) whose images
  // of one instant are merged into one sighting per tag (FiducialRig).
  iq::perception::FiducialConfig fc;
  fc.max_range = cfg.fiducial_range;
  std::vector<iq::perception::RigCamera> rig_cameras;
  for (const auto& c : cfg.fiducial_cameras) rig_cameras.push_back({c.InBase(), c.fov});
  iq::perception::FiducialRig fiducial(cfg.tag_map, fc, rig_cameras);
  iq::perception::LaserEpsConfig lc;
  lc.seed = static_cast<unsigned>(cfg.execution.seed);
  iq::perception::LaserEps laser(lc);
  exec::FiducialSightings sightings(cfg.markers, self, cfg.execution, cfg.quality_filter_s, cfg.execution.seed + 17);

  std::vector<std::optional<iq::perception::CameraIntrinsics>> intrinsics(cfg.fiducial_cameras.size());
  double laser_at = -1e9;
  std::vector<Eigen::Vector2d> laser_points, env_samples;
  bool has_gps = false;
  for (const auto& s : cfg.robot.sensors) has_gps |= s.name == "gps";
  exec::GpsOdomLocalizer localizer(o.start_yaw_deg * M_PI / 180.0, 0.5);
  bool have_odom = false;
  Pose2 odom_pose;
  // push-box-to-goal: the box EPS (camera-seeded laser scan matching, push_box.hpp) and the bumper.
  std::optional<exec::BoxTracker> box_tracker;
  if (task && !task->box.empty()) box_tracker.emplace(task->box_half);
  bool has_bumper = false;
  for (const auto& s : cfg.robot.sensors) has_bumper |= s.name == "bumper";
  // track: the last seen position of the target, carried by odometry (track.hpp).
  std::optional<exec::TargetMemory> target_memory;
  if (task && task->ms_class == "track") target_memory.emplace(o.target_memory_s);
  double bumper_at = -1e9;
  bool bumper_contact = false;

  // The lowest camera of the fiducial sensor: bodies lower than it are seen over.
  double lowest_camera_z = 1e9;
  for (const auto& c : cfg.fiducial_cameras) lowest_camera_z = std::min(lowest_camera_z, c.mount.z());
  // The marker entity this robot's sightings name "goal" (its task's, or its auction tasks').
  const std::string sighting_goal_entity = task ? task->goal_entity : (o.auction ? o.goal_entity : "");
  // One merged frame of the fiducial sensor: its tags in base_link, to F_R(entity, local).
  auto on_fiducial_frame = [&](const iq::perception::RigFrame& frame) {
    std::vector<exec::TagDetection> tags;
    for (const auto& d : frame.detections) {
      const Eigen::Vector3d nx = d.tag_in_base.rotation().col(0);
      tags.push_back(exec::TagDetection{d.tag_id, d.tag_in_base.translation().head<2>(), std::atan2(nx.y(), nx.x()),
                                        d.decision_margin});
    }
    // Bodies lower than the camera are seen over: the laser's returns from them are no occluders
    // of its sightings (Sec. 4.1.2's environment samples). A pusher's box (Fig. 7.9, lower than
    // its camera), by the box EPS; and every body sighted in this frame whose marker-file height
    // is below the camera (a teammate pushing beside it, Fig. 7.9 with two pushers).
    std::vector<std::pair<Pose2, Eigen::Vector2d>> low;  // pose in base_link, half extents
    if (box_tracker)
      if (const auto b = box_tracker->Estimate(frame.stamp)) low.emplace_back(*b, task->box_half);
    for (const auto& t : tags) {
      const auto* m = cfg.markers.Find(t.tag_id);
      if (!m || m->height <= 0 || m->height >= lowest_camera_z - 0.03) continue;
      if (const auto half = cfg.markers.HalfExtents(m->entity))
        low.emplace_back(exec::BodyPoseFromTag(*m, t.xy, t.normal_yaw), *half);
    }
    if (!low.empty()) {
      std::vector<Eigen::Vector2d> others;
      for (const auto& e : env_samples) {
        bool on_low = false;
        for (const auto& [pose, half] : low) {
          const Pose2 q = iq::ComposePose(iq::InversePose(pose), Pose2{e.x(), e.y(), 0.0});
          on_low |= std::abs(q.x) <= half.x() + 0.15 && std::abs(q.y) <= half.y() + 0.15;
        }
        if (!on_low) others.push_back(e);
      }
      sightings.AddFrame(frame.stamp, tags, others, sighting_goal_entity);
      return;
    }
    sightings.AddFrame(frame.stamp, tags, env_samples, sighting_goal_entity);
  };

  std::vector<ros::Subscriber> camera_subs;
  for (int cam = 0; cam < fiducial.size(); ++cam) {
    const std::string& topic = cfg.fiducial_cameras[cam].topic;
    camera_subs.push_back(nh.subscribe<sensor_msgs::CameraInfo>(
        topic + "/camera_info", 2, [&, cam](const sensor_msgs::CameraInfo::ConstPtr& m) {
          iq::perception::CameraIntrinsics k;
          k.width = static_cast<int>(m->width);
          k.height = static_cast<int>(m->height);
          k.fx = m->K[0];
          k.fy = m->K[4];
          k.cx = m->K[2];
          k.cy = m->K[5];
          if (k.width > 0 && k.fx > 0) intrinsics[cam] = k;
        }));
    camera_subs.push_back(nh.subscribe<sensor_msgs::Image>(
        topic + "/image_raw", 1, [&, cam](const sensor_msgs::Image::ConstPtr& m) {
          if (!intrinsics[cam] || m->encoding != "rgb8" || m->step < 3 * m->width ||
              m->data.size() < static_cast<size_t>(m->step) * m->height) {
            return;  // garbage frames are ignored
          }
          std::vector<uint8_t> grey(static_cast<size_t>(m->width) * m->height);
          for (uint32_t r = 0; r < m->height; ++r) {
            const uint8_t* row = &m->data[static_cast<size_t>(r) * m->step];
            for (uint32_t c = 0; c < m->width; ++c) {
              grey[r * m->width + c] = static_cast<uint8_t>(
                  (77 * row[3 * c] + 150 * row[3 * c + 1] + 29 * row[3 * c + 2]) >> 8);
            }
          }
          iq::perception::GrayImageView view{static_cast<int>(m->width), static_cast<int>(m->height),
                                             static_cast<int>(m->width), grey.data()};
          auto dets = fiducial.Detect(cam, view, *intrinsics[cam]);
          if (const auto frame = fiducial.Add(cam, m->header.stamp.toSec(), std::move(dets))) {
            on_fiducial_frame(*frame);
          }
        }));
  }
  ros::Subscriber scan_sub = nh.subscribe<sensor_msgs::LaserScan>(
      "scan", 2, [&](const sensor_msgs::LaserScan::ConstPtr& m) {
        std::vector<Eigen::Vector3d> pts;
        laser_points.clear();
        for (size_t i = 0; i < m->ranges.size(); ++i) {
          const double r = m->ranges[i];
          if (!std::isfinite(r) || r < m->range_min || r > m->range_max) continue;
          const double a = m->angle_min + static_cast<double>(i) * m->angle_increment;
          pts.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
          laser_points.emplace_back(cfg.laser_mount.x() + r * std::cos(a), cfg.laser_mount.y() + r * std::sin(a));
        }
        const auto perc = laser.Process(pts);
        env_samples.clear();
        for (const auto& s : perc.samples) env_samples.push_back(s.position + cfg.laser_mount.head<2>());
        laser_at = m->header.stamp.toSec();
      });
  ros::Subscriber odom_sub = nh.subscribe<nav_msgs::Odometry>("odom", 5, [&](const nav_msgs::Odometry::ConstPtr& m) {
    const auto& q = m->pose.pose.orientation;
    const double yaw = std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
    odom_pose = Pose2{m->pose.pose.position.x, m->pose.pose.position.y, yaw};
    localizer.AddOdom(m->header.stamp.toSec(), odom_pose);
    have_odom = true;
  });
  ros::Subscriber gps_sub;
  if (has_gps) {
    gps_sub = nh.subscribe<geometry_msgs::PointStamped>("gps", 5, [&](const geometry_msgs::PointStamped::ConstPtr& m) {
      localizer.AddGps(m->header.stamp.toSec(), m->point.x, m->point.y);
    });
  }
  ros::Subscriber bumper_sub;
  if (has_bumper) {
    bumper_sub = nh.subscribe<std_msgs::Bool>("bumper", 5, [&](const std_msgs::Bool::ConstPtr& m) {
      bumper_contact = m->data;
      bumper_at = ros::Time::now().toSec();
    });
  }
  ros::Publisher cmd_pub = nh.advertise<geometry_msgs::Twist>("cmd_vel", 2);

  auto publish_status = [&](const std::string& task_id, int8_t status, double progress, const nlohmann::json& detail,
                            double now) {
    iq_lcm::task_status_t s{};
    s.utime = static_cast<int64_t>(now * 1e6);
    s.task_id = task_id;
    s.robot = self;
    s.status = status;
    s.progress = progress;
    s.detail = detail.dump();
    std::vector<uint8_t> bytes(static_cast<std::size_t>(s.getEncodedSize()));
    s.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    if (status_auth.keyed()) bytes = status_auth.Wrap(iq::kStatusChannel, bytes.data(), bytes.size());
    status_lcm.publish(iq::kStatusChannel, bytes.data(), static_cast<unsigned int>(bytes.size()));
  };
  // The task this robot executes, from assignment to its end (Alg. 7, its status reports).
  const bool debug = std::getenv("IQ_AGENT_DEBUG") != nullptr;
  exec::TaskSession session(
      ag, transport, cfg.robot, cfg.entities, cfg.execution,
      [&](const exec::StatusReport& r) {
        static constexpr int8_t kCode[] = {iq_lcm::task_status_t::STARTED, iq_lcm::task_status_t::DONE,
                                           iq_lcm::task_status_t::FAILED, iq_lcm::task_status_t::RELEASED};
        nlohmann::json d = r.detail;
        if (d.value("event", "") == "progress") {
          d["dropped"] = transport.dropped();
          if (transport.authenticated()) d["auth_rejected"] = transport.auth_counts().rejected;
          if (faults.active()) {
            const auto c = transport.fault_counts();
            d["net_faults"] = {{"arrived", c.arrived}, {"lost", c.lost}, {"duplicated", c.duplicated},
                               {"reordered", c.reordered}, {"delivered", c.delivered}};
          }
        }
        publish_status(r.task_id, kCode[static_cast<int>(r.status)], r.progress, d, r.now_s);
      },
      &std::cerr, debug);
  if (task) {
    try {
      session.Assign(*task);
    } catch (const std::exception& e) {
      std::cerr << "robot_agent: " << e.what() << "\n";
      return 2;
    }
  }
#ifdef IQ_HAVE_BIDDER
  std::unique_ptr<exec::AuctionSession> auction;
  if (bidder) {
    exec::AuctionSession::Options ao;
    ao.start_delay_s = o.start_delay;
    ao.release_after_s = o.release_after;
    ao.goal_entity = o.goal_entity;
    ao.goal_tolerance = cfg.goal_tolerance;
    ao.search_time_s = o.search_time;
    auction = std::make_unique<exec::AuctionSession>(*bidder, session, ao, &std::cerr);
  }
#endif

  // Wait for the clock.
  while (ros::ok() && ros::Time::now().toSec() <= 0.0) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  const double t0 = ros::Time::now().toSec();
  double last_helper_debug = -1e9;
  double last_sensed_debug = -1e9;
  const double period = 1.0 / o.rate;
  double next_tick = t0;

  while (ros::ok()) {
    ros::spinOnce();
    const double now = ros::Time::now().toSec();
    while (transport.Handle(0, now) > 0) {
    }
    if (now < next_tick) {
      transport.Handle(3, now);
      continue;
    }
    next_tick = now + period;

    // What the EPSs yield now.
    // Sensors that always yield come first and the varying fiducial sightings last, so that a
    // sighting that comes or goes moves as few entries of the list as possible.
    exec::Perception p;
    if (now - laser_at <= 0.5) {
      p.sensed.push_back(agent::SensedValue{ParseInstance("F_A(local)"), "laser", {}, 1.0});
      p.laser_points = laser_points;
      p.env_samples = env_samples;
    }
    if (has_gps && have_odom && localizer.FixAge(now) <= 1.0) {
      const Pose2 g = *localizer.Pose();
      p.self_in_map = g;
      p.sensed.push_back(agent::SensedValue{ParseInstance("F_G(local)"), "gps", {g.x, g.y, g.theta}, 1.0});
    }
    std::optional<Pose2> box_seen;
    std::optional<agent::SensedValue> target_seen;
    for (auto& v : sightings.Current(now)) {
      if (target_memory && v.info.type == "F_R" && v.info.referents[0].name == task->track.target &&
          v.payload.size() >= 2) {
        target_seen = v;
        continue;
      }
      // The camera's sighting of the box seeds the box EPS, which yields F_R(box, local).
      if (box_tracker && v.info.type == "F_R" && v.info.referents[0].name == task->box && v.payload.size() >= 3) {
        box_seen = Pose2{v.payload[0], v.payload[1], v.payload[2]};
        continue;
      }
      p.sensed.push_back(std::move(v));
    }
    if (box_tracker && have_odom) {
      static const std::vector<Eigen::Vector2d> kNoPoints;
      box_tracker->Update(now, odom_pose, box_seen, now - laser_at <= 0.5 ? laser_points : kNoPoints);
      if (const auto b = box_tracker->Estimate(now)) {
        // The fiducial EPS's sighting of the box, kept by laser scan matching (push_box.hpp).
        p.sensed.push_back(agent::SensedValue{ParseInstance("F_R(" + task->box + ", local)"), "fiducial",
                                              {b->x, b->y, b->theta}, box_tracker->laser_fitted() || box_seen ? 1.0 : 0.5});
      }
    }
    if (target_memory && have_odom) {
      target_memory->Update(now, odom_pose,
                            target_seen ? std::optional<Eigen::Vector2d>(Eigen::Vector2d(target_seen->payload[0], target_seen->payload[1]))
                                        : std::nullopt);
      if (target_seen) {
        p.sensed.push_back(*target_seen);
      } else if (const auto m = target_memory->Remembered(now, odom_pose)) {
        // The fiducial EPS's last sighting, where the target was last seen (track.hpp).
        p.sensed.push_back(agent::SensedValue{ParseInstance("F_R(" + task->track.target + ", local)"), "fiducial",
                                              {m->x(), m->y(), 0.0}, exec::TargetMemory::kQuality});
      }
    } else if (target_seen) {
      p.sensed.push_back(*target_seen);
    }
    // The bumper EPS: F_B(box, local), contact anywhere on the body (sim_ode's ODE contacts),
    // taken as contact with the box being pushed; the contact point is the robot's front.
    if (box_tracker && has_bumper && now - bumper_at <= 0.5) {
      p.sensed.push_back(agent::SensedValue{ParseInstance("F_B(" + task->box + ", local)"), "bumper",
                                            iq::Encode(iq::InfoValue::Contact(bumper_contact, {task->robot_half, 0.0})), 1.0});
    }
    p.received = tee.Received(now, cfg.agent.info_ttl_s);
    if (debug && now - last_sensed_debug >= 1.0) {
      // What this robot's own EPSs yield (IQ_AGENT_DEBUG): which teammates and objects it sees.
      last_sensed_debug = now;
      std::cerr << "[" << self << "] t=" << now << " sensed";
      for (const auto& v : p.sensed) std::cerr << " " << v.info.ToString();
      std::cerr << "\n";
    }
    ag.UpdateSensed(p.sensed, now);
    if (p.self_in_map) {
      ag.SetPose(p.self_in_map->x, p.self_in_map->y, p.self_in_map->theta, true);
    } else if (session.executor() && session.executor()->OwnLeavesPresent(p)) {
      if (const auto v = ag.Value(ParseInstance("F_G(local)"), now); v && v->size() >= 3) {
        ag.SetPose((*v)[0], (*v)[1], (*v)[2], true);
      }
    }
    if (session.assigned() && !session.started() && !o.auction && now - t0 >= o.start_delay) session.Start(now);
    ag.Step(now);
    for (const auto& r : ag.TakeRestarts())
      std::cerr << "robot_agent: t=" << now << " s: teammate " << r.robot << " restarted (incarnation "
                << r.old_incarnation << " -> " << r.new_incarnation << ", silent " << r.silent_s << " s): "
                << r.provisions_released << " provision(s) to its dead run ended (" << r.provisions_timed_out
                << " committed ones ended before by the helper timeout)"
                << (r.coalition_released ? ", own coalition released and searched again" : "") << "\n";
#ifdef IQ_HAVE_BIDDER
    if (auction) {
      while (auction_client->Handle(0) > 0) {
      }
      auction->BeforeStep(now, t0);
    }
#endif

    iq::Command u;
    if (session.started()) {
      const auto* ref = session.task()->reference.empty() ? nullptr : tee.Heartbeat(session.task()->reference);
      const exec::ExecutionStep s = session.Step(now, p, ref && ref->state == "done");
      u = s.command;
#ifdef IQ_HAVE_BIDDER
      if (auction) auction->AfterStep(now, s);
#endif
    } else {
      // MS^Delta on a helper without an MS of its own (Alg. 3).
      const exec::MsDeltaDriver::Step h = ms_delta.Run(ag, tee, p, self, now);
      u = h.command;
      if (h.kept_views) session.CountKeptView();
      if (debug && now - last_helper_debug >= 1.0) {
        last_helper_debug = now;
        std::cerr << "[" << self << "] t=" << now << " helping";
        for (const auto& r : ag.Helping(now)) std::cerr << " " << r;
        std::cerr << "; MS-delta for '" << h.helped << "'";
        if (h.helped_pose) std::cerr << " at " << h.helped_pose->x << "," << h.helped_pose->y << "," << h.helped_pose->theta;
        std::cerr << " cmd " << u.v << "," << u.omega << "\n";
      }
    }
    geometry_msgs::Twist tw;
    tw.linear.x = u.v;
    tw.angular.z = u.omega;
    cmd_pub.publish(tw);
  }
  geometry_msgs::Twist stop;
  cmd_pub.publish(stop);
  // What the authentication accepted and rejected, on exit (for logs and the e2e test).
  std::cerr << "robot_agent: auth transport " << iq::net::AuthCountsJson(transport.auth_counts(), transport.authenticated());
#ifdef IQ_HAVE_BIDDER
  if (auction_client)
    std::cerr << " auction " << iq::net::AuthCountsJson(auction_client->auth_counts(), auction_client->authenticated());
#endif
  std::cerr << "\n";
  return 0;
}

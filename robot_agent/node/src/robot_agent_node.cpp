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

#include <algorithm>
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
#include "iq/exec/robot_io.hpp"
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

/// The coalition's solution trees as one line each, for logs and report.json.
std::vector<std::string> SolutionText(const agent::Coalition& c) {
  std::vector<std::string> out;
  for (const auto& t : c.solutions) out.push_back(t.ToString());
  return out;
}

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
  double start_yaw_deg{0.0};
  double start_delay{2.0};
  double rate{20.0};
  bool auction{false};
  bool check{false};
  double decide_after{0.6};
  double release_after{12.0};
  double v_max{-1.0};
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
  app.add_option("--start-yaw-deg", o.start_yaw_deg,
                 "start heading prior of a GPS robot (operator-supplied; refined from the GPS track)")
      ->capture_default_str();
  app.add_option("--start-delay", o.start_delay, "seconds of sensing before the MS class starts")->capture_default_str();
  app.add_option("--rate", o.rate, "control rate, Hz")->capture_default_str();
  app.add_flag("--auction", o.auction,
               "take tasks from the auctioneer (Alg. 12): search for an executable coalition for each "
               "announced task this robot can lead, bid it, execute what it wins; excludes --ms-class");
  app.add_flag("--check", o.check, "load and validate the robot config and the task options, then exit (no ROS, no LCM)");
  app.add_option("--v-max", o.v_max, "top speed of this robot's own MS, m/s (overrides execution.v_max of the config)")
      ->check(CLI::PositiveNumber);
  app.add_option("--release-after", o.release_after,
                 "--auction: give a won task back (RELEASED) after this many seconds without a coalition")
      ->capture_default_str();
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
    if (t.ms_class != "maintain-formation" && o.goal.size() != 2) {
      std::cerr << "robot_agent: " << t.ms_class << " needs --goal X Y\n";
      return 2;
    }
    task = t;
  }

  if (o.check) {
    try {
      if (task) exec::RequiredInformation(cfg.robot, task->ms_class, task->reference);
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
  lcm::LCM status_lcm(o.lcm_url);
  agent::CoalitionAgent ag(cfg.robot, cfg.costs, cfg.entities, cfg.options, cfg.agent, transport);
  exec::TeammateRelay tee(ag, self);
  transport.SetSink(&tee);

#ifdef IQ_HAVE_BIDDER
  // Alg. 12: the robot side of the auction; one bidder per robot, for the MS classes it has
  // that lead a task on their own (goto-*; maintain-formation needs a reference robot).
  std::unique_ptr<iq::auction::AuctionClient> auction_client;
  std::unique_ptr<agent::TaskBidder> bidder;
  bool bid_done_reported = false;
  double waiting_since = -1.0;  // --auction: since when the won task has had no coalition
  bool release_now = false;
  if (o.auction) {
    iq::auction::AuctionClient::Options ao;
    ao.robot_id = self;
    auction_client = std::make_unique<iq::auction::AuctionClient>(o.lcm_url, ao);
    if (!auction_client->good()) {
      std::cerr << "robot_agent: cannot open the auction's LCM at " << o.lcm_url << "\n";
      return 3;
    }
    agent::TaskBidder::Config bc;
    bc.decide_after_s = o.decide_after;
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

  std::unique_ptr<exec::IqExecutor> executor;
  if (task) {
    try {
      executor = std::make_unique<exec::IqExecutor>(ag, cfg.robot, cfg.entities, *task, cfg.execution);
    } catch (const std::exception& e) {
      std::cerr << "robot_agent: " << e.what() << "\n";
      return 2;
    }
    std::cerr << "[" << self << "] " << task->ms_class << " requires " << iq::ToString(executor->required())
              << " (kernel of the approximated MinIIS, Alg. 5)\n";
  }
  // MS^Delta when this robot helps without an MS of its own (Alg. 3).
  exec::MsDeltaDriver ms_delta(cfg.execution, cfg.helper_v_max, cfg.execution.seed + 29);
  int64_t kept_view_steps = 0;  // control steps whose command KeepProvidedViews changed
  if (task && task->ms_class != "maintain-formation") {
    // F_G(goal) is a-priori information of the task (Sec. 7.1.1, Table 7.2).
    ag.SetAPrioriValue(ParseInstance("F_G(goal)"), {task->goal.x(), task->goal.y(), 0.0});
    if (task->goal_entity != iq::kGoal) ag.SetGoalName(task->goal_entity);  // a marker: one name for all
  }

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

  // One merged frame of the fiducial sensor: its tags in base_link, to F_R(entity, local).
  auto on_fiducial_frame = [&](const iq::perception::RigFrame& frame) {
    std::vector<exec::TagDetection> tags;
    for (const auto& d : frame.detections) {
      const Eigen::Vector3d nx = d.tag_in_base.rotation().col(0);
      tags.push_back(exec::TagDetection{d.tag_id, d.tag_in_base.translation().head<2>(), std::atan2(nx.y(), nx.x()),
                                        d.decision_margin});
    }
    sightings.AddFrame(frame.stamp, tags, env_samples, task ? task->goal_entity : "");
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
    localizer.AddOdom(m->header.stamp.toSec(), Pose2{m->pose.pose.position.x, m->pose.pose.position.y, yaw});
    have_odom = true;
  });
  ros::Subscriber gps_sub;
  if (has_gps) {
    gps_sub = nh.subscribe<geometry_msgs::PointStamped>("gps", 5, [&](const geometry_msgs::PointStamped::ConstPtr& m) {
      localizer.AddGps(m->header.stamp.toSec(), m->point.x, m->point.y);
    });
  }
  ros::Publisher cmd_pub = nh.advertise<geometry_msgs::Twist>("cmd_vel", 2);

  auto publish_status = [&](int8_t status, double progress, const nlohmann::json& detail, double now) {
    iq_lcm::task_status_t s;
    s.utime = static_cast<int64_t>(now * 1e6);
    s.task_id = task ? task->task_id : "";
    s.robot = self;
    s.status = status;
    s.progress = progress;
    s.detail = detail.dump();
    status_lcm.publish(iq::kStatusChannel, &s);
  };

  // Wait for the clock.
  while (ros::ok() && ros::Time::now().toSec() <= 0.0) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  const double t0 = ros::Time::now().toSec();
  bool started = false;
  double last_formed = -1.0, last_status = -1e9, last_alg3_send = -1e9;
  bool done_reported = false;
  std::string last_action;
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
    for (auto& v : sightings.Current(now)) p.sensed.push_back(std::move(v));
    p.received = tee.Received(now, cfg.agent.info_ttl_s);
    ag.UpdateSensed(p.sensed, now);
    if (p.self_in_map) {
      ag.SetPose(p.self_in_map->x, p.self_in_map->y, p.self_in_map->theta, true);
    } else if (executor && executor->OwnLeavesPresent(p)) {
      if (const auto v = ag.Value(ParseInstance("F_G(local)"), now); v && v->size() >= 3) {
        ag.SetPose((*v)[0], (*v)[1], (*v)[2], true);
      }
    }
    if (executor && !started && now - t0 >= o.start_delay) {
      executor->Start(now);
      started = true;
      publish_status(iq_lcm::task_status_t::STARTED, -1.0, {{"event", "search"}, {"ms_class", task->ms_class}}, now);
    }
    ag.Step(now);
#ifdef IQ_HAVE_BIDDER
    if (bidder) {
      while (auction_client->Handle(0) > 0) {
      }
      if (now - t0 < o.start_delay) {
        auction_client->TakeAnnouncements();  // still warming up its sensing: the task comes again
      } else {
        bidder->Step(now);
      }
      const auto& lead = bidder->leading();
      if (lead && bidder->leading_announcement() && (!executor || executor->task().task_id != lead->task_id)) {
        // Won a task: execute it with the coalition it bid (Alg. 12, then Alg. 7).
        const auto& a = *bidder->leading_announcement();
        exec::MsTask t;
        t.task_id = a.task_id;
        t.ms_class = a.ms_class;
        t.goal = Eigen::Vector2d(a.goal_x, a.goal_y);
        t.goal_entity = o.goal_entity;
        t.tolerance = cfg.goal_tolerance;
        task = t;
        try {
          executor = std::make_unique<exec::IqExecutor>(ag, cfg.robot, cfg.entities, *task, cfg.execution);
        } catch (const std::exception& e) {
          std::cerr << "[" << self << "] cannot execute " << t.task_id << ": " << e.what() << "\n";
          bidder->ReportDone(now, std::string("cannot execute: ") + e.what());
          executor.reset();
          task.reset();
        }
        if (executor) {
          executor->StartWithCoalition(now);
          started = true;
          done_reported = false;
          bid_done_reported = false;
          last_action.clear();
          std::cerr << "[" << self << "] won " << t.task_id << " (" << t.ms_class << ") with";
          for (const auto& m : lead->members) std::cerr << " " << m;
          std::cerr << "\n";
          publish_status(iq_lcm::task_status_t::STARTED, -1.0,
                         {{"event", "search"}, {"ms_class", t.ms_class}, {"auction_id", lead->auction_id}}, now);
        }
      }
    }
#endif

    iq::Command u;
    if (executor && started) {
      if (const auto* hb = tee.Heartbeat(task->reference); hb && task->ms_class == "maintain-formation" &&
                                                        hb->state == "done") {
        executor->ReferenceFinished();
      }
      const exec::ExecutionStep s = executor->Step(now, p);
      u = s.command;
      if (s.kept_views) ++kept_view_steps;
      const std::string action = exec::Alg7ActionName(s.action);
      if (action != last_action) {
        std::cerr << "[" << self << "] t=" << now << " Alg. 7: " << action << " goal " << s.goal_distance;
        for (const auto& q : s.qualities) std::cerr << " " << q.info.ToString() << "=" << q.quality;
        std::cerr << "\n";
        last_action = action;
      }
      const auto& c = ag.coalition();
      if (c && c->formed_at_s != last_formed) {
        last_formed = c->formed_at_s;
        const auto& st = ag.stats();
        nlohmann::json d{{"event", "coalition"}, {"ms_class", task->ms_class},
                         {"members", std::vector<std::string>(c->members.begin(), c->members.end())},
                         {"cost", c->cost}, {"quality", c->quality}, {"leaves", c->LeafLabels()},
                         {"solution", SolutionText(*c)},
                         {"formed_at", c->formed_at_s}, {"search_started", st.search_started_s},
                         {"feasible", st.feasible_coalitions}, {"executable", st.executable_coalitions},
                         {"feasible_two", st.feasible_two_robot}, {"executable_two", st.executable_two_robot},
                         {"feasible_upto3", st.feasible_upto3}, {"executable_upto3", st.executable_upto3},
                         {"executable_sets", st.executable_sets},
                         {"relaxations", executor->relaxations()}};
        std::cerr << "[" << self << "] coalition " << d.dump() << "\n";
        publish_status(iq_lcm::task_status_t::STARTED, s.goal_distance, d, now);
      }
      // Alg. 3: the sensor robot sends its constrained information to robots that cannot
      // retrieve it (here: the robot it sees, so that it can hold its place).
      if (c && now - last_alg3_send >= 0.1) {
        last_alg3_send = now;
        for (const auto& a : s.activations) {
          if (a.info_from != self) continue;
          for (const auto& v : p.sensed) {
            if (v.info.type == "F_R" && v.info.referents[0].name == a.robot) {
              agent::InfoMessage m;
              m.utime_us = static_cast<int64_t>(now * 1e6);
              m.source = self;
              m.info = ag.ToNetwork(v.info);
              m.quality = v.quality;
              m.payload = v.payload;
              transport.Send(m);
            }
          }
        }
      }
      if (s.action == exec::Alg7Action::kFailed && !done_reported) {
        done_reported = true;  // nothing more is reported for this task
        ag.SetStatus("failed");
        std::cerr << "[" << self << "] task " << task->task_id << " FAILED at t=" << now << ": "
                  << executor->failure() << "\n";
        publish_status(iq_lcm::task_status_t::FAILED, s.goal_distance,
                       {{"event", "failed"}, {"reason", executor->failure()},
                        {"relaxations", executor->relaxations()}, {"livelocks", executor->livelocks()}},
                       now);
#ifdef IQ_HAVE_BIDDER
        if (bidder && bidder->leading()) bidder->Release(now, "failed: " + executor->failure());
        bid_done_reported = true;
#endif
      }
      if (s.action == exec::Alg7Action::kDone && !done_reported) {
        done_reported = true;
        ag.SetStatus("done");
        std::cerr << "[" << self << "] task " << task->task_id << " done at t=" << now << "\n";
        publish_status(iq_lcm::task_status_t::DONE, s.goal_distance,
                       {{"event", "done"}, {"relaxations", executor->relaxations()},
                        {"livelocks", executor->livelocks()}},
                       now);
      }
#ifdef IQ_HAVE_BIDDER
      if (bidder && done_reported && !bid_done_reported) {
        bid_done_reported = true;
        bidder->ReportDone(now, "at goal");  // frees the robot and its helpers for the next task
      }
      if (bidder && !done_reported) {
        if (s.action != exec::Alg7Action::kWaiting) {
          waiting_since = -1.0;
        } else if (waiting_since < 0) {
          waiting_since = now;
        } else if (now - waiting_since >= o.release_after && bidder->leading()) {
          // The coalition broke and neither relaxation nor a new search found another: give the
          // task back so that the auctioneer announces it again (Sec. 4.2, Alg. 11).
          std::cerr << "[" << self << "] t=" << now << " gives " << task->task_id << " back after "
                    << now - waiting_since << " s without a coalition\n";
          publish_status(iq_lcm::task_status_t::RELEASED, s.goal_distance,
                         {{"event", "released"}, {"relaxations", executor->relaxations()}}, now);
          bidder->Release(now, "no coalition");
          release_now = true;  // the executor goes at the end of this pass
        }
      }
#endif
      if (now - last_status >= 1.0) {
        last_status = now;
        if (std::getenv("IQ_AGENT_DEBUG")) {
          std::cerr << "[" << self << "] t=" << now << " " << action << " goal " << s.goal_distance
                    << " cmd " << u.v << "," << u.omega << " kept-views " << kept_view_steps;
          for (const auto& q : s.qualities) std::cerr << " " << q.info.ToString() << "=" << q.quality;
          std::cerr << "\n";
        }
        const auto& st = ag.stats();
        nlohmann::json pd = {{"event", "progress"}, {"action", action}, {"relaxations", executor->relaxations()},
                        {"livelocks", executor->livelocks()},
                        {"feasible", st.feasible_coalitions}, {"executable", st.executable_coalitions},
                        {"feasible_two", st.feasible_two_robot}, {"executable_two", st.executable_two_robot},
                        {"feasible_upto3", st.feasible_upto3}, {"executable_upto3", st.executable_upto3},
                        {"sent", st.messages_sent}, {"received", st.messages_received},
                        {"kept_views", kept_view_steps},
                        {"dropped", transport.dropped()}};
        // A follower that has not formed a coalition yet reports the member sets it counted
        // (Table 7.17 takes their union over the followers).
        if (last_formed < 0) pd["executable_sets"] = st.executable_sets;
        publish_status(executor->failed() ? iq_lcm::task_status_t::FAILED
                       : done_reported    ? iq_lcm::task_status_t::DONE
                                          : iq_lcm::task_status_t::STARTED,
                       s.goal_distance,
                       pd, now);
      }
    } else {
      // MS^Delta on a helper without an MS of its own (Alg. 3).
      const exec::MsDeltaDriver::Step h = ms_delta.Run(ag, tee, p, self, now);
      u = h.command;
      if (h.kept_views) ++kept_view_steps;
      if (std::getenv("IQ_AGENT_DEBUG") && now - last_status >= 1.0) {
        last_status = now;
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
#ifdef IQ_HAVE_BIDDER
    if (release_now) {
      release_now = false;
      executor.reset();
      started = false;
      waiting_since = -1.0;
      last_action.clear();
    }
#endif
  }
  geometry_msgs::Twist stop;
  cmd_pub.publish(stop);
  return 0;
}

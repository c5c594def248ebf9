// sim_ode: the simulator as a roscpp node. Per robot namespace /<id>: camera/image_raw,
// camera/camera_info (a rig of cameras: camera_<i>/image_raw, camera_<i>/camera_info), scan, points, gps (only robots with one), bumper, odom, cmd_vel (in);
// tf (odom -> base_link) and tf_static (base_link -> camera_link -> camera_optical, or
// camera_<i>_link -> camera_<i>_optical for each camera of a rig; laser).
// Global: /clock, /sim/ground_truth (tf2_msgs/TFMessage, map -> each body), /sim/faults,
// /sim/inject_fault (in), /sim/real_time_factor; ground truth also on LCM (SIM_GROUND_TRUTH).
// This is the only translation unit with ROS headers.
#include <CLI/CLI.hpp>
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <thread>

#include "iq_lcm/channels.hpp"
#include "ground_truth_lcm.h"
#include "iq/sim/simulator.h"

namespace iq::sim {
namespace {

geometry_msgs::Transform ToMsg(const Eigen::Isometry3d& t) {
  geometry_msgs::Transform m;
  m.translation.x = t.translation().x();
  m.translation.y = t.translation().y();
  m.translation.z = t.translation().z();
  const Eigen::Quaterniond q(t.linear());
  m.rotation.w = q.w();
  m.rotation.x = q.x();
  m.rotation.y = q.y();
  m.rotation.z = q.z();
  return m;
}

geometry_msgs::Quaternion YawToQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.w = std::cos(yaw / 2);
  q.z = std::sin(yaw / 2);
  return q;
}

/// Publishers of one robot.
struct RobotIo {
  std::string id;
  std::vector<std::string> camera_names;  ///< RobotSpec::CameraName of each camera
  std::vector<ros::Publisher> image, info;  ///< one per camera
  ros::Publisher scan, points, gps, bumper, odom;
  ros::Subscriber cmd_vel;
};

/// Turns simulator output into ROS messages.
class RosSink : public SensorSink {
 public:
  RosSink(Simulator* sim, std::vector<RobotIo>* io, tf2_ros::TransformBroadcaster* tf,
          ros::Publisher* faults)
      : sim_(sim), io_(io), tf_(tf), faults_(faults) {}

  void OnCamera(int r, const CameraFrame& f) override {
    const auto& io = (*io_)[r];
    const ros::Time stamp(f.stamp);
    sensor_msgs::Image img;
    img.header.stamp = stamp;
    img.header.frame_id = io.id + "/" + io.camera_names.at(f.camera) + "_optical";
    img.width = f.image.width;
    img.height = f.image.height;
    img.encoding = "rgb8";
    img.step = f.image.width * 3;
    img.data = f.image.rgb;
    io.image.at(f.camera).publish(img);
    sensor_msgs::CameraInfo info;
    info.header = img.header;
    info.width = f.model.width;
    info.height = f.model.height;
    info.distortion_model = "plumb_bob";
    info.D = {0, 0, 0, 0, 0};
    info.K = {f.model.fx, 0, f.model.cx, 0, f.model.fy, f.model.cy, 0, 0, 1};
    info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    info.P = {f.model.fx, 0, f.model.cx, 0, 0, f.model.fy, f.model.cy, 0, 0, 0, 1, 0};
    io.info.at(f.camera).publish(info);
  }

  void OnScan(int r, const Scan& s) override {
    const auto& io = (*io_)[r];
    const auto& spec = *sim_->world().robots[r].laser;
    sensor_msgs::LaserScan m;
    m.header.stamp = ros::Time(s.stamp);
    m.header.frame_id = io.id + "/laser";
    m.angle_min = static_cast<float>(s.angle_min);
    m.angle_increment = static_cast<float>(s.angle_increment);
    m.angle_max = static_cast<float>(s.angle_min + s.angle_increment * (s.ranges.size() - 1));
    m.range_min = static_cast<float>(s.range_min);
    m.range_max = static_cast<float>(s.range_max);
    m.scan_time = static_cast<float>(1.0 / spec.rate);
    m.time_increment = 0;
    m.ranges = s.ranges;
    io.scan.publish(m);

    const auto pts = ScanToPoints(s);
    sensor_msgs::PointCloud2 pc;
    pc.header = m.header;
    pc.height = 1;
    pc.width = static_cast<uint32_t>(pts.size());
    const char* names[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      sensor_msgs::PointField f;
      f.name = names[i];
      f.offset = 4 * i;
      f.datatype = sensor_msgs::PointField::FLOAT32;
      f.count = 1;
      pc.fields.push_back(f);
    }
    pc.point_step = 12;
    pc.row_step = 12 * pc.width;
    pc.is_dense = true;
    pc.is_bigendian = false;
    pc.data.resize(pc.row_step);
    for (size_t i = 0; i < pts.size(); ++i) {
      const float xyz[3] = {float(pts[i].x()), float(pts[i].y()), float(pts[i].z())};
      std::memcpy(&pc.data[12 * i], xyz, 12);
    }
    io.points.publish(pc);
  }

  void OnGps(int r, const GpsFix& g) override {
    geometry_msgs::PointStamped m;
    m.header.stamp = ros::Time(g.stamp);
    m.header.frame_id = "map";
    m.point.x = g.x;
    m.point.y = g.y;
    (*io_)[r].gps.publish(m);
  }

  void OnBumper(int r, const BumperState& b) override {
    std_msgs::Bool m;
    m.data = b.pressed;
    (*io_)[r].bumper.publish(m);
  }

  void OnOdom(int r, const OdomState& o) override {
    const auto& io = (*io_)[r];
    nav_msgs::Odometry m;
    m.header.stamp = ros::Time(o.stamp);
    m.header.frame_id = io.id + "/odom";
    m.child_frame_id = io.id + "/base_link";
    m.pose.pose.position.x = o.pose.x;
    m.pose.pose.position.y = o.pose.y;
    m.pose.pose.orientation = YawToQuaternion(o.pose.yaw);
    m.twist.twist.linear.x = o.v;
    m.twist.twist.angular.z = o.w;
    io.odom.publish(m);
    geometry_msgs::TransformStamped t;
    t.header = m.header;
    t.child_frame_id = m.child_frame_id;
    t.transform.translation.x = o.pose.x;
    t.transform.translation.y = o.pose.y;
    t.transform.rotation = m.pose.pose.orientation;
    tf_->sendTransform(t);
  }

  void OnFault(const FaultSpec& f) override {
    std::string what;
    switch (f.kind) {
      case FaultSpec::Kind::kSensorStops: what = f.robot + " " + f.sensor + " stops"; break;
      case FaultSpec::Kind::kSensorGarbage: what = f.robot + " " + f.sensor + " garbage"; break;
      case FaultSpec::Kind::kRobotDies: what = f.robot + " dies"; break;
      case FaultSpec::Kind::kObstacleAppears: what = "obstacle " + f.obstacle->name + " appears"; break;
    }
    ROS_WARN("fault at t=%.3f: %s", sim_->time(), what.c_str());
    std_msgs::String m;
    m.data = what;
    faults_->publish(m);
  }

 private:
  Simulator* sim_;
  std::vector<RobotIo>* io_;
  tf2_ros::TransformBroadcaster* tf_;
  ros::Publisher* faults_;
};

int Main(int argc, char** argv) {
  // ROS remappings (name:=value, __name:=, __log:=) go to ros::init, the rest to CLI11, so that
  // --help works without a master.
  std::vector<char*> ros_args{argv[0]}, cli_args{argv[0]};
  for (int i = 1; i < argc; ++i) {
    (std::strstr(argv[i], ":=") ? ros_args : cli_args).push_back(argv[i]);
  }
  CLI::App app{"sim_ode: ODE world with OSMesa cameras and ray-cast lasers, as a ROS 1 node."};
  std::string world_path;
  double rate_factor = 1.0, duration = 0.0, gt_rate = 20.0;
  const char* env_url = std::getenv("LCM_DEFAULT_URL");
  std::string lcm_url = env_url ? env_url : "udpm://239.255.76.67:7667?ttl=0";
  std::string lcm_channel = iq::kGroundTruthChannel;
  bool no_lcm = false, check_only = false;
  app.add_option("--world", world_path, "world YAML file")->required();
  app.add_flag("--check", check_only, "load and validate the world, print a summary and exit (no ROS)");
  app.add_option("--rate-factor", rate_factor,
                 "simulated seconds per wall second to keep to (0: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--duration", duration, "stop after this many simulated seconds (0: run on)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--ground-truth-rate", gt_rate, "ground truth messages per simulated second")
      ->check(CLI::PositiveNumber);
  app.add_option("--lcm-url", lcm_url, "LCM URL for ground truth");
  app.add_option("--lcm-channel", lcm_channel, "LCM channel for ground truth");
  app.add_flag("--no-lcm", no_lcm, "do not publish ground truth on LCM");
  long long seed = -1;
  app.add_option("--seed", seed, "seed of the sensor noise instead of the world's")->check(CLI::NonNegativeNumber);
  try {
    app.parse(static_cast<int>(cli_args.size()), cli_args.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  World world;
  try {
    world = LoadWorld(world_path);
    if (seed >= 0) world.seed = static_cast<unsigned>(seed);
  } catch (const WorldError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  if (check_only) {
    std::cout << world_path << ": world '" << world.name << "' ok (" << world.robots.size() << " robots)\n";
    return 0;
  }

  int ros_argc = static_cast<int>(ros_args.size());
  ros::init(ros_argc, ros_args.data(), "sim_ode");
  ros::NodeHandle nh;
  Simulator sim(world);
  std::unique_ptr<GroundTruthLcm> lcm;
  if (!no_lcm) {
    lcm = std::make_unique<GroundTruthLcm>(lcm_url, lcm_channel);
    if (!lcm->good()) {
      ROS_ERROR("cannot open LCM at %s; ground truth only on ROS", lcm_url.c_str());
      lcm.reset();
    }
  }

  std::vector<RobotIo> io(world.robots.size());
  tf2_ros::TransformBroadcaster tf;
  tf2_ros::StaticTransformBroadcaster tf_static;
  std::vector<geometry_msgs::TransformStamped> statics;
  for (size_t i = 0; i < world.robots.size(); ++i) {
    const auto& spec = world.robots[i];
    auto& r = io[i];
    r.id = spec.id;
    ros::NodeHandle rn("/" + spec.id);
    const int index = static_cast<int>(i);
    r.cmd_vel = rn.subscribe<geometry_msgs::Twist>(
        "cmd_vel", 10, [&sim, index](const geometry_msgs::Twist::ConstPtr& m) {
          sim.SetCmdVel(index, m->linear.x, m->angular.z);
        });
    r.odom = rn.advertise<nav_msgs::Odometry>("odom", 10);
    auto add_static = [&](const std::string& parent, const std::string& child,
                          const Eigen::Isometry3d& t) {
      geometry_msgs::TransformStamped s;
      s.header.stamp = ros::Time(0);
      s.header.frame_id = spec.id + "/" + parent;
      s.child_frame_id = spec.id + "/" + child;
      s.transform = ToMsg(t);
      statics.push_back(s);
    };
    const auto cameras = spec.Cameras();
    for (int c = 0; c < static_cast<int>(cameras.size()); ++c) {
      const std::string name = spec.CameraName(c);
      r.camera_names.push_back(name);
      r.image.push_back(rn.advertise<sensor_msgs::Image>(name + "/image_raw", 2));
      r.info.push_back(rn.advertise<sensor_msgs::CameraInfo>(name + "/camera_info", 2));
      add_static("base_link", name + "_link", Simulator::MountTransform(cameras[c].mount));
      Eigen::Isometry3d optical = Eigen::Isometry3d::Identity();
      optical.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // z forward, x right, y down
      add_static(name + "_link", name + "_optical", optical);
    }
    if (spec.laser) {
      r.scan = rn.advertise<sensor_msgs::LaserScan>("scan", 5);
      r.points = rn.advertise<sensor_msgs::PointCloud2>("points", 5);
      add_static("base_link", "laser", Simulator::MountTransform(spec.laser->mount));
    }
    if (spec.gps) r.gps = rn.advertise<geometry_msgs::PointStamped>("gps", 5);
    if (spec.bumper) r.bumper = rn.advertise<std_msgs::Bool>("bumper", 5);
  }
  tf_static.sendTransform(statics);
  ros::Publisher clock = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  ros::Publisher truth = nh.advertise<tf2_msgs::TFMessage>("/sim/ground_truth", 10);
  ros::Publisher faults = nh.advertise<std_msgs::String>("/sim/faults", 10, true);
  ros::Publisher rtf_pub = nh.advertise<std_msgs::Float64>("/sim/real_time_factor", 1, true);
  ros::Subscriber inject = nh.subscribe<std_msgs::String>(
      "/sim/inject_fault", 10, [&sim, &world](const std_msgs::String::ConstPtr& m) {
        try {
          FaultSpec f = ParseFault(m->data, world, "/sim/inject_fault");
          f.time = std::max(f.time, sim.time());
          sim.InjectFault(f);
        } catch (const WorldError& e) {
          ROS_ERROR("fault rejected: %s", e.what());
        }
      });
  RosSink sink(&sim, &io, &tf, &faults);

  ROS_INFO("sim_ode: world '%s' (%zu robots), step %.4f s, rate factor %.2f", world.name.c_str(),
           world.robots.size(), world.physics.step, rate_factor);
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  auto last_report = wall_start;
  double last_report_sim = 0.0, next_truth = 0.0;
  while (ros::ok() && (duration <= 0 || sim.time() < duration - 1e-9)) {
    ros::spinOnce();
    sim.Step(&sink);
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(sim.time());
    clock.publish(c);
    if (sim.time() + 1e-9 >= next_truth) {
      next_truth += 1.0 / gt_rate;
      const auto bodies = sim.GroundTruth();
      tf2_msgs::TFMessage gt;
      for (const auto& b : bodies) {
        geometry_msgs::TransformStamped t;
        t.header.stamp = c.clock;
        t.header.frame_id = "map";
        t.child_frame_id = b.name;
        t.transform = ToMsg(b.pose);
        gt.transforms.push_back(t);
      }
      truth.publish(gt);
      if (lcm) lcm->Publish(world.name, sim.time(), bodies);
    }
    const auto now = Clock::now();
    if (now - last_report > std::chrono::seconds(1)) {
      std_msgs::Float64 f;
      f.data = (sim.time() - last_report_sim) /
               std::chrono::duration<double>(now - last_report).count();
      rtf_pub.publish(f);
      last_report = now;
      last_report_sim = sim.time();
    }
    if (rate_factor > 0) {
      const auto target = wall_start + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(sim.time() / rate_factor));
      if (target > now) std::this_thread::sleep_until(target);
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
  std::printf("sim_ode: %.2f simulated s in %.2f wall s, real-time factor %.3f\n", sim.time(), wall,
              sim.time() / wall);
  return 0;
}

}  // namespace
}  // namespace iq::sim

int main(int argc, char** argv) { return iq::sim::Main(argc, argv); }

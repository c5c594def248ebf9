// rostest node for sim_ode (launched by sim_basic.test with a real roscore): sensor rates,
// odometry against commanded motion and ground truth, pushing a box, failed sensors.
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <map>
#include <mutex>
#include <vector>

#include "rostest_util.h"

namespace {

using iq::rostest_util::MeanRate;
using iq::rostest_util::SimNow;
using iq::rostest_util::Subscribe;
using iq::rostest_util::WaitUntilSim;

/// Everything the test listens to, recorded from the start.
struct Recorder {
  std::mutex mu;
  std::vector<double> r1_images, r1_scans, r3_scans;  // header stamps, simulated seconds
  int r1_width = 0, r1_height = 0;
  std::string r1_encoding;
  nav_msgs::Odometry r1_odom;
  bool have_odom = false;
  std::map<std::string, geometry_msgs::Transform> truth;
  std::vector<std::string> faults;
};

Recorder rec;
ros::Publisher r1_cmd, r2_cmd, inject;

/// Publishes a velocity for `seconds` of simulated time, at 20 Hz of wall time.
void Drive(ros::Publisher& pub, double v, double seconds) {
  const double end = SimNow() + seconds;
  geometry_msgs::Twist t;
  t.linear.x = v;
  while (ros::ok() && SimNow() < end) {
    pub.publish(t);
    ros::WallDuration(0.05).sleep();
  }
  pub.publish(geometry_msgs::Twist());
}

geometry_msgs::Transform Truth(const std::string& name) {
  std::lock_guard<std::mutex> l(rec.mu);
  return rec.truth.at(name);
}

TEST(SimOde, ImagesAndScansArriveAtConfiguredRates) {
  ASSERT_TRUE(WaitUntilSim(2.5));
  std::lock_guard<std::mutex> l(rec.mu);
  ASSERT_FALSE(rec.r1_images.empty());
  EXPECT_EQ(rec.r1_width, 320);
  EXPECT_EQ(rec.r1_height, 240);
  EXPECT_EQ(rec.r1_encoding, "rgb8");
  const double from = rec.r1_images.front();
  EXPECT_NEAR(MeanRate(rec.r1_images, from, 2.5), 10.0, 0.5);  // camera: 10 Hz
  EXPECT_NEAR(MeanRate(rec.r1_scans, from, 2.5), 10.0, 0.5);   // laser: 10 Hz
}

TEST(SimOde, FailedSensorStops) {
  // r3's laser fails at t = 3 s (world file).
  ASSERT_TRUE(WaitUntilSim(4.5));
  {
    std::lock_guard<std::mutex> l(rec.mu);
    int before = 0, after = 0;
    for (double s : rec.r3_scans) (s < 3.0 ? before : after) += 1;
    EXPECT_GT(before, 0);
    EXPECT_EQ(after, 0);
    ASSERT_FALSE(rec.faults.empty());
    EXPECT_EQ(rec.faults.front(), "r3 laser stops");
  }
  // And at run time: r1's camera stops.
  std_msgs::String f;
  f.data = "{robot: r1, sensor: camera, mode: stop}";
  inject.publish(f);
  const double sent = SimNow();
  ASSERT_TRUE(WaitUntilSim(sent + 1.5));
  std::lock_guard<std::mutex> l(rec.mu);
  int late = 0;
  for (double s : rec.r1_images) late += s > sent + 0.5;
  EXPECT_EQ(late, 0);
  EXPECT_GT(MeanRate(rec.r1_scans, sent, sent + 1.5), 8.0);  // its laser goes on
}

TEST(SimOde, CommandedVelocityMovesRobotAsOdometrySays) {
  ros::Duration(0.5).sleep();  // simulated: the robot is at rest
  nav_msgs::Odometry start;
  {
    std::lock_guard<std::mutex> l(rec.mu);
    ASSERT_TRUE(rec.have_odom);
    start = rec.r1_odom;
  }
  const auto truth0 = Truth("r1");
  Drive(r1_cmd, 0.3, 2.0);
  ros::Duration(0.7).sleep();  // the command times out and the robot stops
  nav_msgs::Odometry end;
  {
    std::lock_guard<std::mutex> l(rec.mu);
    end = rec.r1_odom;
  }
  const auto truth1 = Truth("r1");
  const double odom_dx = end.pose.pose.position.x - start.pose.pose.position.x;
  const double odom_dy = end.pose.pose.position.y - start.pose.pose.position.y;
  const double true_dx = truth1.translation.x - truth0.translation.x;
  const double true_dy = truth1.translation.y - truth0.translation.y;
  // About 2 s at 0.3 m/s (the wall-clock publishing loop makes it not exact).
  EXPECT_NEAR(odom_dx, 0.6, 0.1);
  EXPECT_NEAR(odom_dy, 0.0, 0.02);
  // Odometry agrees with ground truth (r1 starts facing +x, so odom and map axes agree).
  EXPECT_NEAR(odom_dx, true_dx, 0.02);
  EXPECT_NEAR(odom_dy, true_dy, 0.02);
  EXPECT_NEAR(end.twist.twist.linear.x, 0.0, 0.01);
}

TEST(SimOde, RobotDrivingIntoABoxMovesTheBox) {
  const auto box0 = Truth("box1");
  Drive(r2_cmd, 0.4, 3.0);
  ros::Duration(0.7).sleep();
  const auto box1 = Truth("box1");
  const auto r2 = Truth("r2");
  // r2 starts 0.33 m short of the box: about 0.85 m of pushing.
  EXPECT_GT(box1.translation.x - box0.translation.x, 0.5);
  EXPECT_NEAR(box1.translation.y, box0.translation.y, 0.1);
  // The robot is behind the box, in contact or nearly.
  EXPECT_NEAR(box1.translation.x - r2.translation.x, 0.22 + 0.25, 0.05);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "sim_rostest_node");
  ros::NodeHandle nh;
  auto img = Subscribe<sensor_msgs::Image>(nh, "/r1/camera/image_raw", 20, [](const sensor_msgs::Image::ConstPtr& m) {
    std::lock_guard<std::mutex> l(rec.mu);
    rec.r1_images.push_back(m->header.stamp.toSec());
    rec.r1_width = m->width, rec.r1_height = m->height, rec.r1_encoding = m->encoding;
  });
  auto scan1 = Subscribe<sensor_msgs::LaserScan>(nh, "/r1/scan", 20, [](const sensor_msgs::LaserScan::ConstPtr& m) {
    std::lock_guard<std::mutex> l(rec.mu);
    rec.r1_scans.push_back(m->header.stamp.toSec());
  });
  auto scan3 = Subscribe<sensor_msgs::LaserScan>(nh, "/r3/scan", 20, [](const sensor_msgs::LaserScan::ConstPtr& m) {
    std::lock_guard<std::mutex> l(rec.mu);
    rec.r3_scans.push_back(m->header.stamp.toSec());
  });
  auto odom = Subscribe<nav_msgs::Odometry>(nh, "/r1/odom", 20, [](const nav_msgs::Odometry::ConstPtr& m) {
    std::lock_guard<std::mutex> l(rec.mu);
    rec.r1_odom = *m;
    rec.have_odom = true;
  });
  auto truth = Subscribe<tf2_msgs::TFMessage>(nh, "/sim/ground_truth", 20, [](const tf2_msgs::TFMessage::ConstPtr& m) {
    std::lock_guard<std::mutex> l(rec.mu);
    for (const auto& t : m->transforms) rec.truth[t.child_frame_id] = t.transform;
  });
  auto faults = Subscribe<std_msgs::String>(nh, "/sim/faults", 20, [](const std_msgs::String::ConstPtr& m) {
    std::lock_guard<std::mutex> l(rec.mu);
    rec.faults.push_back(m->data);
  });
  r1_cmd = nh.advertise<geometry_msgs::Twist>("/r1/cmd_vel", 10);
  r2_cmd = nh.advertise<geometry_msgs::Twist>("/r2/cmd_vel", 10);
  inject = nh.advertise<std_msgs::String>("/sim/inject_fault", 10);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::Time::waitForValid();
  return RUN_ALL_TESTS();
}

// rostest node for sim_ode with a rig of cameras (launched by sim_rig.test with a real roscore,
// world config/worlds/rostest_rig.yaml): each camera on its own topics and frames with its own
// mount, the rig's frames stamped together, r2 (one camera) still on camera/..., and faults on
// one camera of the rig and on the whole rig.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "rostest_util.h"

namespace {

using iq::rostest_util::MeanRate;
using iq::rostest_util::SimNow;
using iq::rostest_util::Subscribe;
using iq::rostest_util::WaitUntilSim;

constexpr int kCameras = 3;

struct Recorder {
  std::mutex mu;
  std::vector<double> images[kCameras];  ///< r1's camera_<i> image stamps
  std::set<std::string> frame_ids[kCameras];
  int infos[kCameras] = {};
  double fx[kCameras] = {};
  std::vector<double> r2_images;
  int r1_single = 0;  ///< messages on r1's camera/image_raw (it has none)
  std::map<std::string, geometry_msgs::TransformStamped> statics;
};

Recorder rec;
ros::Publisher inject;

double Yaw(const geometry_msgs::Quaternion& q) {
  return std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}

TEST(SimOdeRig, EachCameraPublishesOnItsOwnTopicsAtTheRigRateWithOneStamp) {
  ASSERT_TRUE(WaitUntilSim(2.5));
  std::lock_guard<std::mutex> l(rec.mu);
  for (int c = 0; c < kCameras; ++c) {
    SCOPED_TRACE(c);
    ASSERT_GT(rec.images[c].size(), 10u);
    EXPECT_NEAR(MeanRate(rec.images[c], 0.5, 2.5), 10.0, 0.5);
    EXPECT_EQ(rec.frame_ids[c], (std::set<std::string>{"r1/camera_" + std::to_string(c) + "_optical"}));
    EXPECT_GT(rec.infos[c], 10);
    EXPECT_NEAR(rec.fx[c], 160.0 / std::tan(M_PI / 6), 1e-6);  // 320 px over 60 degrees
  }
  // The cameras of the rig render in the same step: the same stamps.
  const std::set<double> s0(rec.images[0].begin(), rec.images[0].end());
  int common = 0;
  for (double s : rec.images[2]) common += s0.count(s);
  EXPECT_GE(common, static_cast<int>(rec.images[2].size()) - 2);
  EXPECT_EQ(rec.r1_single, 0);
  EXPECT_NEAR(MeanRate(rec.r2_images, 0.5, 2.5), 10.0, 0.5);  // r2's one camera, on camera/...
}

TEST(SimOdeRig, TfStaticCarriesEachCamerasMountWithItsYaw) {
  std::lock_guard<std::mutex> l(rec.mu);
  for (int c = 0; c < kCameras; ++c) {
    SCOPED_TRACE(c);
    const std::string link = "r1/camera_" + std::to_string(c) + "_link";
    ASSERT_TRUE(rec.statics.count(link));
    const auto& t = rec.statics.at(link);
    EXPECT_EQ(t.header.frame_id, "r1/base_link");
    EXPECT_NEAR(t.transform.translation.x, 0.2, 1e-9);
    EXPECT_NEAR(t.transform.translation.z, 0.3, 1e-9);
    EXPECT_NEAR(Yaw(t.transform.rotation), (c - 1) * M_PI / 3, 1e-9);
    const std::string optical = "r1/camera_" + std::to_string(c) + "_optical";
    ASSERT_TRUE(rec.statics.count(optical));
    EXPECT_EQ(rec.statics.at(optical).header.frame_id, link);
  }
  EXPECT_TRUE(rec.statics.count("r2/camera_link"));
}

TEST(SimOdeRig, OneCameraStopsAloneThenTheWholeRig) {
  std_msgs::String f;
  f.data = "{robot: r1, sensor: camera_1, mode: stop}";
  inject.publish(f);
  double sent = SimNow();
  ASSERT_TRUE(WaitUntilSim(sent + 1.5));
  {
    std::lock_guard<std::mutex> l(rec.mu);
    int late = 0;
    for (double s : rec.images[1]) late += s > sent + 0.5;
    EXPECT_EQ(late, 0);
    EXPECT_NEAR(MeanRate(rec.images[0], sent + 0.5, sent + 1.5), 10.0, 1.0);
    EXPECT_NEAR(MeanRate(rec.images[2], sent + 0.5, sent + 1.5), 10.0, 1.0);
  }
  f.data = "{robot: r1, sensor: camera, mode: stop}";
  inject.publish(f);
  sent = SimNow();
  ASSERT_TRUE(WaitUntilSim(sent + 1.5));
  std::lock_guard<std::mutex> l(rec.mu);
  for (int c = 0; c < kCameras; ++c) {
    int late = 0;
    for (double s : rec.images[c]) late += s > sent + 0.5;
    EXPECT_EQ(late, 0) << c;
  }
  EXPECT_GT(MeanRate(rec.r2_images, sent + 0.5, sent + 1.5), 8.0);  // r2's camera goes on
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "sim_rig_rostest_node");
  ros::NodeHandle nh;
  std::vector<ros::Subscriber> subs;
  for (int c = 0; c < kCameras; ++c) {
    const std::string ns = "/r1/camera_" + std::to_string(c);
    subs.push_back(Subscribe<sensor_msgs::Image>(nh, ns + "/image_raw", 20, [c](const sensor_msgs::Image::ConstPtr& m) {
      std::lock_guard<std::mutex> l(rec.mu);
      rec.images[c].push_back(m->header.stamp.toSec());
      rec.frame_ids[c].insert(m->header.frame_id);
    }));
    subs.push_back(Subscribe<sensor_msgs::CameraInfo>(nh, ns + "/camera_info", 20, [c](const sensor_msgs::CameraInfo::ConstPtr& m) {
      std::lock_guard<std::mutex> l(rec.mu);
      ++rec.infos[c];
      rec.fx[c] = m->K[0];
    }));
  }
  subs.push_back(Subscribe<sensor_msgs::Image>(nh, "/r1/camera/image_raw", 20, [](const sensor_msgs::Image::ConstPtr&) {
    std::lock_guard<std::mutex> l(rec.mu);
    ++rec.r1_single;
  }));
  subs.push_back(Subscribe<sensor_msgs::Image>(nh, "/r2/camera/image_raw", 20, [](const sensor_msgs::Image::ConstPtr& m) {
    std::lock_guard<std::mutex> l(rec.mu);
    rec.r2_images.push_back(m->header.stamp.toSec());
  }));
  subs.push_back(Subscribe<tf2_msgs::TFMessage>(nh, "/tf_static", 20, [](const tf2_msgs::TFMessage::ConstPtr& m) {
    std::lock_guard<std::mutex> l(rec.mu);
    for (const auto& t : m->transforms) rec.statics[t.child_frame_id] = t;
  }));
  inject = nh.advertise<std_msgs::String>("/sim/inject_fault", 10);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::Time::waitForValid();
  return RUN_ALL_TESTS();
}

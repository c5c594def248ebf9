// Helpers shared by the sim_ode rostest nodes: simulated-time waits, message rates, subscribing
// a callable.
#pragma once

#include <ros/ros.h>

#include <string>
#include <vector>

namespace iq::rostest_util {

inline double SimNow() { return ros::Time::now().toSec(); }

/// Waits (in wall time, at most `wall_limit` s) until simulated time reaches `t`.
inline bool WaitUntilSim(double t, double wall_limit = 60) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_limit);
  while (ros::ok() && SimNow() < t) {
    if (ros::WallTime::now() > end) return false;
    ros::WallDuration(0.01).sleep();
  }
  return true;
}

/// Mean rate of the stamps within [from, to], Hz (0 with fewer than two).
inline double MeanRate(const std::vector<double>& stamps, double from, double to) {
  std::vector<double> in;
  for (double s : stamps) {
    if (s >= from && s <= to) in.push_back(s);
  }
  if (in.size() < 2) return 0;
  return (in.size() - 1) / (in.back() - in.front());
}

/// Subscribes a callable (captureless lambdas are ambiguous for NodeHandle::subscribe).
template <typename M, typename F>
ros::Subscriber Subscribe(ros::NodeHandle& nh, const std::string& topic, int queue, F f) {
  return nh.subscribe<M>(topic, queue, boost::function<void(const typename M::ConstPtr&)>(f));
}

}  // namespace iq::rostest_util

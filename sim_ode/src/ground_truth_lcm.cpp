#include "ground_truth_lcm.h"

#include <iq_lcm/ground_truth_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>

namespace iq::sim {

struct GroundTruthLcm::Impl {
  explicit Impl(const std::string& url) : lcm(url) {}
  lcm::LCM lcm;
};

GroundTruthLcm::GroundTruthLcm(const std::string& url, std::string channel)
    : impl_(std::make_unique<Impl>(url)), channel_(std::move(channel)) {}

GroundTruthLcm::~GroundTruthLcm() = default;

bool GroundTruthLcm::good() const { return impl_->lcm.good(); }

void GroundTruthLcm::Publish(const std::string& world, double time,
                             const std::vector<BodyState>& bodies) {
  iq_lcm::ground_truth_t m{};
  m.utime = static_cast<int64_t>(std::llround(time * 1e6));
  m.world = world;
  m.num_bodies = static_cast<int32_t>(bodies.size());
  for (const auto& b : bodies) {
    const Eigen::Quaterniond q(b.pose.linear());
    const Eigen::Vector3d t = b.pose.translation();
    m.name.push_back(b.name);
    m.kind.push_back(b.kind);
    m.x.push_back(t.x());
    m.y.push_back(t.y());
    m.z.push_back(t.z());
    m.qw.push_back(q.w());
    m.qx.push_back(q.x());
    m.qy.push_back(q.y());
    m.qz.push_back(q.z());
    m.yaw.push_back(std::atan2(b.pose.linear()(1, 0), b.pose.linear()(0, 0)));
    m.vx.push_back(b.linear_velocity.x());
    m.vy.push_back(b.linear_velocity.y());
    m.wz.push_back(b.angular_velocity.z());
    m.alive.push_back(b.alive);
  }
  impl_->lcm.publish(channel_, &m);
}

}  // namespace iq::sim

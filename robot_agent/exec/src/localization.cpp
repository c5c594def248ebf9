#include "iq/exec/localization.hpp"

#include <cmath>
#include <limits>

#include "iq/core/config.hpp"
#include "iq/yaml/reader.hpp"

namespace iq::exec {

const TagMount* MarkerCatalog::Find(int tag_id) const {
  const auto it = mounts_.find(tag_id);
  return it == mounts_.end() ? nullptr : &it->second;
}

std::optional<Eigen::Vector2d> MarkerCatalog::HalfExtents(const std::string& entity) const {
  double hx = -1, hy = -1;
  for (const auto& [id, m] : mounts_) {
    if (m.entity != entity) continue;
    if (std::abs(std::sin(m.face_angle)) < 0.5) hx = m.face_depth;
    else hy = m.face_depth;
  }
  if (hx < 0 || hy < 0) return std::nullopt;
  return Eigen::Vector2d(hx, hy);
}

MarkerCatalog LoadMarkers(const std::string& path) {
  const yaml::Node root = yaml::LoadFile(path);
  root.CheckKeys({"bodies"}, "marker file");
  if (!root["bodies"].IsSequence()) root.Fail("marker file needs a 'bodies' list");
  MarkerCatalog catalog;
  for (const auto& b : root["bodies"].Items()) {
    b.CheckKeys({"entity", "size", "height", "tags"}, "body");
    if (!b.Has("entity") || !b.Has("size") || !b.Has("tags")) b.Fail("a body needs entity, size and tags");
    const auto entity = b.Get<std::string>("entity");
    const auto size = b["size"].Numbers<2>("[length, width]", yaml::Range::Positive());
    const double length = size[0], width = size[1];
    const double height = b.Get<double>("height", 0.0, yaml::Range::NonNegative());
    b["tags"].CheckKeys({"front", "back", "left", "right"}, "tags");
    for (const auto& [face, tag] : b["tags"].Entries()) {
      const int id = tag.As<int>(yaml::Range::AtLeast(0));
      if (catalog.Find(id)) tag.Fail("tag " + std::to_string(id) + " used twice");
      TagMount m{entity, 0.0, length / 2, height};
      if (face == "back") m = {entity, M_PI, length / 2, height};
      if (face == "left") m = {entity, M_PI / 2, width / 2, height};
      if (face == "right") m = {entity, -M_PI / 2, width / 2, height};
      catalog.Add(id, m);
    }
  }
  return catalog;
}

Pose2 BodyPoseFromTag(const TagMount& mount, const Eigen::Vector2d& tag_xy, double tag_normal_yaw) {
  const Eigen::Vector2d n(std::cos(tag_normal_yaw), std::sin(tag_normal_yaw));
  const Eigen::Vector2d centre = tag_xy - n * mount.face_depth;
  return Pose2{centre.x(), centre.y(), std::remainder(tag_normal_yaw - mount.face_angle, 2 * M_PI)};
}

GpsOdomLocalizer::GpsOdomLocalizer(double prior_yaw, double prior_weight, size_t window)
    : prior_yaw_(prior_yaw), prior_weight_(prior_weight), window_(window), theta_(prior_yaw) {}

void GpsOdomLocalizer::AddOdom(double, const Pose2& odom) { last_odom_ = odom; }

void GpsOdomLocalizer::AddGps(double t, double x, double y) {
  if (!last_odom_ || !std::isfinite(x) || !std::isfinite(y)) return;
  pairs_.emplace_back(Eigen::Vector2d(last_odom_->x, last_odom_->y), Eigen::Vector2d(x, y));
  while (pairs_.size() > window_) pairs_.pop_front();
  last_fix_t_ = t;
  Fit();
}

void GpsOdomLocalizer::Fit() {
  Eigen::Vector2d mo = Eigen::Vector2d::Zero(), mg = Eigen::Vector2d::Zero();
  for (const auto& [o, g] : pairs_) {
    mo += o;
    mg += g;
  }
  mo /= static_cast<double>(pairs_.size());
  mg /= static_cast<double>(pairs_.size());
  // Rotation maximising sum g_c . R o_c, plus the prior as a pseudo-pair of weight prior_weight_.
  double sc = prior_weight_ * std::cos(prior_yaw_), ss = prior_weight_ * std::sin(prior_yaw_);
  for (const auto& [o, g] : pairs_) {
    const Eigen::Vector2d a = o - mo, b = g - mg;
    sc += a.dot(b);
    ss += a.x() * b.y() - a.y() * b.x();
  }
  theta_ = std::atan2(ss, sc);
  const Eigen::Vector2d ro(std::cos(theta_) * mo.x() - std::sin(theta_) * mo.y(),
                           std::sin(theta_) * mo.x() + std::cos(theta_) * mo.y());
  t_ = mg - ro;
  fitted_ = true;
}

std::optional<Pose2> GpsOdomLocalizer::Pose() const {
  if (!fitted_ || !last_odom_) return std::nullopt;
  const double c = std::cos(theta_), s = std::sin(theta_);
  return Pose2{t_.x() + c * last_odom_->x - s * last_odom_->y,
               t_.y() + s * last_odom_->x + c * last_odom_->y,
               std::remainder(theta_ + last_odom_->theta, 2 * M_PI)};
}

double GpsOdomLocalizer::FixAge(double t) const {
  return last_fix_t_ < 0 ? std::numeric_limits<double>::infinity() : t - last_fix_t_;
}

}  // namespace iq::exec

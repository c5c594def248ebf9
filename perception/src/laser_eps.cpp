#include "iq/perception/laser_eps.h"

#include <cmath>
#include <random>

#include "iq/core/iq_measure.hpp"

namespace iq::perception {

LaserPerception LaserEps::Process(const std::vector<Eigen::Vector3d>& points) const {
  LaserPerception out;
  out.clusters = ExtractClusters(points, config_);
  double surface = 0;
  for (size_t i = 0; i < out.clusters.size(); ++i) {
    auto& c = out.clusters[i];
    c.robot_candidate =
        c.extent.x() >= config_.robot_min_extent && c.extent.x() <= config_.robot_max_extent;
    if (c.robot_candidate) out.robot_candidates.push_back(static_cast<int>(i));
    surface += c.extent.x();
  }
  if (points.empty()) return out;
  std::vector<Eigen::Vector2d> planar;
  planar.reserve(points.size());
  for (const auto& p : points) planar.push_back(p.head<2>());
  const int k = std::max<int>(static_cast<int>(out.clusters.size()),
                              static_cast<int>(std::ceil(surface / config_.sample_granularity)));
  std::vector<int> label;
  std::mt19937_64 rng(config_.seed);
  const auto centroids = KMeans(planar, std::max(1, k), config_.kmeans_iterations, rng, &label);
  out.samples.resize(centroids.size());
  for (size_t c = 0; c < centroids.size(); ++c) out.samples[c].position = centroids[c];
  for (int l : label) ++out.samples[l].weight;
  return out;
}

}  // namespace iq::perception

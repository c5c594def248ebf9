#pragma once

/// @file
/// The laser environmental perceptual schema: a point cloud in, objects out. Euclidean cluster
/// extraction (PCL) segments the cloud into objects with centroid and extent, clusters of a
/// robot's size become candidate robot detections, and k-means on the range readings gives the
/// environment samples of the IQ weight (Zhang 2012, 4.1.2, "Environment & Uncertainty
/// Sampling"). PCL headers stay in laser_eps_pcl.cpp.

#include <Eigen/Core>

#include <vector>

namespace iq::perception {

/// Parameters of the laser EPS.
struct LaserEpsConfig {
  double cluster_tolerance{0.12};  ///< metres between neighbouring points of one cluster
  int min_cluster_points{3};
  int max_cluster_points{100000};
  /// A cluster whose longest side lies in [robot_min_extent, robot_max_extent] is a robot
  /// candidate (a robot seen by a planar laser shows one or two of its sides).
  double robot_min_extent{0.25};
  double robot_max_extent{0.65};
  /// Granularity of the environment samples: about one sample per this many metres of seen
  /// surface (4.1.2: "a granularity (i.e., density of particles) is then chosen").
  double sample_granularity{0.3};
  int kmeans_iterations{30};
  unsigned seed{1};  ///< seeds k-means++ initialisation (iq::KMeans of the reasoning core)
};

/// One object segmented from the cloud (laser frame, planar).
struct LaserCluster {
  Eigen::Vector2d centroid{Eigen::Vector2d::Zero()};
  Eigen::Vector2d min{Eigen::Vector2d::Zero()};  ///< axis-aligned bounds
  Eigen::Vector2d max{Eigen::Vector2d::Zero()};
  /// Spread along the cluster's principal axes: longest, then the other.
  Eigen::Vector2d extent{Eigen::Vector2d::Zero()};
  int num_points{0};
  bool robot_candidate{false};
};

/// An environment sample: a k-means centroid of range readings and how many readings it has.
struct EnvironmentSample {
  Eigen::Vector2d position{Eigen::Vector2d::Zero()};
  int weight{0};
};

/// What the laser EPS makes of one cloud.
struct LaserPerception {
  std::vector<LaserCluster> clusters;
  std::vector<EnvironmentSample> samples;
  std::vector<int> robot_candidates;  ///< indices into clusters
};

/// Euclidean cluster extraction (PCL, kd-tree): clusters of `points` (only x, y are used).
/// Cost: O(n log n).
std::vector<LaserCluster> ExtractClusters(const std::vector<Eigen::Vector3d>& points,
                                          const LaserEpsConfig& config);

/// The laser EPS.
class LaserEps {
 public:
  explicit LaserEps(LaserEpsConfig config) : config_(config) {}

  /// Clusters, robot candidates and environment samples of one cloud (laser frame).
  /// The number of samples k is the seen surface length (sum of cluster extents) divided by
  /// the granularity, at least one per cluster and at most one per point.
  LaserPerception Process(const std::vector<Eigen::Vector3d>& points) const;

  const LaserEpsConfig& config() const { return config_; }

 private:
  LaserEpsConfig config_;
};

}  // namespace iq::perception

// The only translation unit that includes PCL.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <Eigen/Eigenvalues>

#include "iq/perception/laser_eps.h"

namespace iq::perception {

std::vector<LaserCluster> ExtractClusters(const std::vector<Eigen::Vector3d>& points,
                                          const LaserEpsConfig& config) {
  std::vector<LaserCluster> out;
  if (points.empty()) return out;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), 0.0f));
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(cloud);
  std::vector<pcl::PointIndices> indices;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(config.cluster_tolerance);
  ec.setMinClusterSize(config.min_cluster_points);
  ec.setMaxClusterSize(config.max_cluster_points);
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  ec.extract(indices);

  for (const auto& idx : indices) {
    LaserCluster c;
    c.num_points = static_cast<int>(idx.indices.size());
    c.min = Eigen::Vector2d::Constant(1e18);
    c.max = Eigen::Vector2d::Constant(-1e18);
    for (int i : idx.indices) {
      const Eigen::Vector2d p = points[i].head<2>();
      c.centroid += p;
      c.min = c.min.cwiseMin(p);
      c.max = c.max.cwiseMax(p);
    }
    c.centroid /= c.num_points;
    // Principal axes of the cluster; extent is the spread of the points along each.
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (int i : idx.indices) {
      const Eigen::Vector2d d = points[i].head<2>() - c.centroid;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    const Eigen::Vector2d major = es.eigenvectors().col(1), minor = es.eigenvectors().col(0);
    double a0 = 1e18, a1 = -1e18, b0 = 1e18, b1 = -1e18;
    for (int i : idx.indices) {
      const Eigen::Vector2d d = points[i].head<2>() - c.centroid;
      a0 = std::min(a0, d.dot(major)), a1 = std::max(a1, d.dot(major));
      b0 = std::min(b0, d.dot(minor)), b1 = std::max(b1, d.dot(minor));
    }
    c.extent = Eigen::Vector2d(a1 - a0, b1 - b0);
    out.push_back(c);
  }
  return out;
}

}  // namespace iq::perception

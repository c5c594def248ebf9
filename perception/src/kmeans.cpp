#include <limits>
#include <random>

#include "iq/perception/laser_eps.h"

namespace iq::perception {

std::vector<Eigen::Vector2d> KMeans(const std::vector<Eigen::Vector2d>& points, int k,
                                    int iterations, unsigned seed, std::vector<int>* assignment) {
  const int n = static_cast<int>(points.size());
  k = std::min(k, n);
  std::vector<Eigen::Vector2d> centroids;
  if (k <= 0) return centroids;
  std::mt19937 rng(seed);
  // k-means++ seeding: each next centre drawn with probability proportional to D(x)^2.
  centroids.push_back(points[std::uniform_int_distribution<int>(0, n - 1)(rng)]);
  std::vector<double> d2(n, std::numeric_limits<double>::infinity());
  while (static_cast<int>(centroids.size()) < k) {
    double total = 0;
    for (int i = 0; i < n; ++i) {
      d2[i] = std::min(d2[i], (points[i] - centroids.back()).squaredNorm());
      total += d2[i];
    }
    if (total <= 0) break;  // fewer distinct points than k
    double pick = std::uniform_real_distribution<double>(0, total)(rng);
    int chosen = n - 1;
    for (int i = 0; i < n; ++i) {
      pick -= d2[i];
      if (pick <= 0) {
        chosen = i;
        break;
      }
    }
    centroids.push_back(points[chosen]);
  }
  k = static_cast<int>(centroids.size());
  std::vector<int> label(n, -1);
  for (int it = 0; it < iterations; ++it) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      int best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (int c = 0; c < k; ++c) {
        const double d = (points[i] - centroids[c]).squaredNorm();
        if (d < bd) bd = d, best = c;
      }
      if (label[i] != best) label[i] = best, changed = true;
    }
    std::vector<Eigen::Vector2d> sum(k, Eigen::Vector2d::Zero());
    std::vector<int> count(k, 0);
    for (int i = 0; i < n; ++i) sum[label[i]] += points[i], ++count[label[i]];
    for (int c = 0; c < k; ++c) {
      if (count[c] > 0) centroids[c] = sum[c] / count[c];
    }
    if (!changed) break;
  }
  if (assignment) *assignment = label;
  return centroids;
}

}  // namespace iq::perception

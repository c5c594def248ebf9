#include "iq/core/iq_measure.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace iq {

Polar ToPolar(const Eigen::Vector2d& p) { return Polar{p.norm(), std::atan2(p.y(), p.x())}; }

Eigen::Vector2d FromPolar(const Polar& p) {
  return {p.range * std::cos(p.bearing), p.range * std::sin(p.bearing)};
}

double SensorQuality(const SensorModel& m, const Polar& p) {
  if (p.range < 0 || p.range >= m.max_range || std::abs(p.bearing) >= m.max_angle) return 0.0;
  const double lr = (m.max_range - p.range) / m.max_range;
  const double ar = (m.max_angle - std::abs(p.bearing)) / m.max_angle;
  if (m.form == SensorModel::QualityForm::kProduct) return lr * ar;
  return m.a * lr + (1.0 - m.a) * ar;
}

namespace {

double WrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

namespace {

/// The Gaussian of Eq. 4.2 with its inverse and normaliser computed once.
struct Gaussian2 {
  explicit Gaussian2(const SensorModel& m) {
    const Eigen::Matrix2d cov = m.Covariance();
    const double det = cov.determinant();
    valid = det > 0;
    if (valid) {
      inv = cov.inverse();
      norm = 1.0 / (2.0 * M_PI * std::sqrt(det));
    }
  }
  double operator()(const Polar& reading, const Polar& truth) const {
    if (!valid) return 0.0;
    const Eigen::Vector2d d(reading.range - truth.range, WrapAngle(reading.bearing - truth.bearing));
    return norm * std::exp(-0.5 * d.dot(inv * d));
  }
  bool valid{false};
  Eigen::Matrix2d inv{Eigen::Matrix2d::Zero()};
  double norm{0.0};
};

}  // namespace

double UncertaintyDensity(const SensorModel& m, const Polar& reading, const Polar& truth) {
  return Gaussian2(m)(reading, truth);
}

std::vector<Eigen::Vector2d> KMeans(const std::vector<Eigen::Vector2d>& points, int k_wanted,
                                    int max_iterations, std::mt19937_64& rng,
                                    std::vector<int>* labels) {
  std::vector<Eigen::Vector2d> centroids;
  if (points.empty()) {
    if (labels) labels->clear();
    return centroids;
  }
  const int k = std::max(1, std::min<int>(k_wanted, static_cast<int>(points.size())));
  // k-means++ seeding: each next centre drawn with probability proportional to D(x)^2.
  std::uniform_int_distribution<size_t> pick(0, points.size() - 1);
  centroids.push_back(points[pick(rng)]);
  std::vector<double> d2(points.size(), std::numeric_limits<double>::max());
  while (static_cast<int>(centroids.size()) < k) {
    double total = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      d2[i] = std::min(d2[i], (points[i] - centroids.back()).squaredNorm());
      total += d2[i];
    }
    if (total <= 0) break;
    std::uniform_real_distribution<double> u(0, total);
    double r = u(rng), acc = 0;
    size_t chosen = points.size() - 1;
    for (size_t i = 0; i < points.size(); ++i) {
      acc += d2[i];
      if (acc >= r) { chosen = i; break; }
    }
    centroids.push_back(points[chosen]);
  }
  std::vector<int> label(points.size(), -1);
  for (int it = 0; it < max_iterations; ++it) {
    bool changed = false;
    for (size_t i = 0; i < points.size(); ++i) {
      int best = 0;
      double bd = std::numeric_limits<double>::max();
      for (size_t c = 0; c < centroids.size(); ++c) {
        const double d = (points[i] - centroids[c]).squaredNorm();
        if (d < bd) { bd = d; best = static_cast<int>(c); }
      }
      if (label[i] != best) { label[i] = best; changed = true; }
    }
    std::vector<Eigen::Vector2d> sum(centroids.size(), Eigen::Vector2d::Zero());
    std::vector<int> n(centroids.size(), 0);
    for (size_t i = 0; i < points.size(); ++i) { sum[label[i]] += points[i]; ++n[label[i]]; }
    for (size_t c = 0; c < centroids.size(); ++c)
      if (n[c] > 0) centroids[c] = sum[c] / n[c];
    if (!changed) break;
  }
  if (labels) *labels = std::move(label);
  return centroids;
}

EnvironmentSamples SampleEnvironment(const std::vector<Eigen::Vector2d>& points,
                                     const EnvironmentSampling& params, std::mt19937_64& rng) {
  EnvironmentSamples out;
  if (points.empty()) return out;
  std::vector<int> label;
  out.centroids = KMeans(points, params.clusters, params.max_iterations, rng, &label);
  // Samples at the chosen granularity, cluster by cluster.
  for (size_t c = 0; c < out.centroids.size(); ++c) {
    std::vector<Eigen::Vector2d> kept;
    for (size_t i = 0; i < points.size(); ++i) {
      if (label[i] != static_cast<int>(c)) continue;
      bool far = true;
      for (const auto& s : kept)
        if ((s - points[i]).norm() < params.granularity) { far = false; break; }
      if (far) kept.push_back(points[i]);
    }
    for (const auto& s : kept) {
      out.samples.push_back(s);
      out.cluster_of_sample.push_back(static_cast<int>(c));
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> SampleUncertainty(const SensorModel& m, const Eigen::Vector2d& sample,
                                               int count, std::mt19937_64& rng) {
  std::vector<Eigen::Vector2d> out;
  if (count <= 0) return out;
  const Polar truth = ToPolar(sample);
  const Eigen::Matrix2d cov = m.Covariance();
  const double step_r = std::sqrt(std::max(cov(0, 0), 1e-12));
  const double step_b = std::sqrt(std::max(cov(1, 1), 1e-12));
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const Gaussian2 density(m);
  Polar x = truth;
  double px = density(x, truth);
  const int burn_in = 10, thin = 3;
  for (int i = 0; static_cast<int>(out.size()) < count; ++i) {
    const Polar y{x.range + step_r * n01(rng), x.bearing + step_b * n01(rng)};
    const double py = density(y, truth);
    if (py >= px || u01(rng) * px < py) { x = y; px = py; }
    if (i >= burn_in && (i - burn_in) % thin == 0) out.push_back(FromPolar(Polar{std::abs(x.range), x.bearing}));
  }
  return out;
}

double SampleLikelihood(const SensorModel& m, const Eigen::Vector2d& sample,
                        const Eigen::Vector2d& robot, double c) {
  const Polar truth = ToPolar(robot);
  const double z = UncertaintyDensity(m, ToPolar(robot + Eigen::Vector2d(c, c)), truth);
  if (z <= 0) return 0.0;
  return std::clamp(UncertaintyDensity(m, ToPolar(sample), truth) / z, 0.0, 1.0);
}

double CombinedLikelihood(const SensorModel& m, const Eigen::Vector2d& sample,
                          const std::vector<Eigen::Vector2d>& robots, double c) {
  double none = 1.0;
  for (const auto& r : robots) none *= 1.0 - SampleLikelihood(m, sample, r, c);
  return 1.0 - none;
}

double LineOfSightRisk::H(const Eigen::Vector2d& s, const Eigen::Vector2d& target) const {
  // Distance from s to the segment [0, target].
  const double len2 = target.squaredNorm();
  double t = len2 > 0 ? s.dot(target) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (s - t * target).norm() < radius ? 1.0 : 0.0;
}

double LineOfSightRisk::C(const std::vector<Eigen::Vector2d>& u, const Eigen::Vector2d& target) const {
  if (u.empty()) return 0.0;
  double sum = 0;
  for (const auto& s : u) sum += H(s, target);
  return sum / static_cast<double>(u.size());
}

double Weight(const std::vector<WeightedSample>& samples, const Eigen::Vector2d& target,
              const LineOfSightRisk& risk) {
  double w = 1.0;
  for (const auto& s : samples) w *= 1.0 - risk.C(s.uncertainty, target) * (1.0 - s.eta);
  return std::clamp(w, 0.0, 1.0);
}

double InformationQuality(const SensorModel& m, const Eigen::Vector2d& target,
                          const std::vector<WeightedSample>& samples, const LineOfSightRisk& risk) {
  const double i = SensorQuality(m, ToPolar(target));
  if (i <= 0) return 0.0;
  return i * Weight(samples, target, risk);
}

double ConvertedQuality(const std::vector<double>& q) {
  double out = 1.0;
  for (double x : q) out *= x;
  return out;
}

std::vector<WeightedSample> PrepareSamples(const SensorModel& m,
                                           const std::vector<Eigen::Vector2d>& env_samples,
                                           const std::vector<Eigen::Vector2d>& robots,
                                           int uncertainty_samples, std::mt19937_64& rng,
                                           double body_radius) {
  std::vector<WeightedSample> out;
  out.reserve(env_samples.size());
  std::vector<Eigen::Vector2d> points;
  for (const auto& s : env_samples) {
    WeightedSample w;
    w.position = s;
    points = robots;
    if (body_radius > 0) {
      for (const auto& r : robots) {
        const Eigen::Vector2d d = s - r;
        const double n = d.norm();
        points.push_back(n <= body_radius ? s : Eigen::Vector2d(r + d / n * body_radius));
      }
    }
    w.eta = CombinedLikelihood(m, s, points);
    w.uncertainty = SampleUncertainty(m, s, uncertainty_samples, rng);
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace iq

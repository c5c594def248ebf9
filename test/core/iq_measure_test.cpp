#include <gtest/gtest.h>

#include <cmath>

#include "iq/core/iq_measure.hpp"
#include "iq/core/motion.hpp"

namespace iq {
namespace {

SensorModel Camera() {
  SensorModel m;  // Sec. 7.2: product form, M = 0.1 I for cameras
  m.max_range = 4.0;
  m.max_angle = M_PI / 2;
  return m;
}

TEST(SensorQuality, ProductFormIsZeroOnTheBoundary) {
  const SensorModel m = Camera();
  EXPECT_DOUBLE_EQ(SensorQuality(m, {0.0, 0.0}), 1.0);
  EXPECT_DOUBLE_EQ(SensorQuality(m, {4.0, 0.0}), 0.0);
  EXPECT_DOUBLE_EQ(SensorQuality(m, {1.0, M_PI / 2}), 0.0);
  EXPECT_DOUBLE_EQ(SensorQuality(m, {5.0, 0.0}), 0.0);
  EXPECT_NEAR(SensorQuality(m, {2.0, M_PI / 4}), 0.5 * 0.5, 1e-12);
}

TEST(SensorQuality, Equation41) {
  SensorModel m = Camera();
  m.form = SensorModel::QualityForm::kWeightedSum;
  m.a = 0.3;
  EXPECT_NEAR(SensorQuality(m, {1.0, 0.5}), 0.3 * 3.0 / 4.0 + 0.7 * (M_PI / 2 - 0.5) / (M_PI / 2), 1e-12);
  // Eq. 4.1 prefers closer and more central positions.
  EXPECT_GT(SensorQuality(m, {1.0, 0.0}), SensorQuality(m, {2.0, 0.0}));
  EXPECT_GT(SensorQuality(m, {1.0, 0.1}), SensorQuality(m, {1.0, 0.6}));
}

TEST(Uncertainty, DensityPeaksAtTheTruth) {
  const SensorModel m = Camera();
  const Polar truth{2.0, 0.2};
  EXPECT_GT(UncertaintyDensity(m, truth, truth), UncertaintyDensity(m, {2.1, 0.2}, truth));
  EXPECT_GT(UncertaintyDensity(m, {2.1, 0.2}, truth), UncertaintyDensity(m, {2.3, 0.2}, truth));
  EXPECT_NEAR(UncertaintyDensity(m, truth, truth), 1.0 / (2 * M_PI * 0.01), 1e-9);
}

TEST(Uncertainty, MetropolisHastingsMatchesTheModel) {
  const SensorModel m = Camera();
  std::mt19937_64 rng(7);
  const Eigen::Vector2d s = FromPolar({2.0, 0.3});
  const auto u = SampleUncertainty(m, s, 4000, rng);
  ASSERT_EQ(u.size(), 4000u);
  double mr = 0, mb = 0, vr = 0;
  for (const auto& p : u) {
    const Polar q = ToPolar(p);
    mr += q.range;
    mb += q.bearing;
  }
  mr /= u.size();
  mb /= u.size();
  for (const auto& p : u) vr += std::pow(ToPolar(p).range - mr, 2);
  vr /= u.size();
  EXPECT_NEAR(mr, 2.0, 0.02);
  EXPECT_NEAR(mb, 0.3, 0.02);
  EXPECT_NEAR(std::sqrt(vr), 0.1, 0.03);
}

TEST(EnvironmentSampling, KMeansSeparatesObjectsAndSamplesAtTheGranularity) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 40; ++i) pts.emplace_back(1.0 + 0.01 * i, 2.0);   // a wall piece
  for (int i = 0; i < 40; ++i) pts.emplace_back(-2.0, -1.0 + 0.01 * i); // another object
  std::mt19937_64 rng(3);
  EnvironmentSampling p;
  p.clusters = 2;
  p.granularity = 0.1;
  const auto env = SampleEnvironment(pts, p, rng);
  ASSERT_EQ(env.centroids.size(), 2u);
  const bool first_is_wall = env.centroids[0].y() > 0;
  EXPECT_NEAR(env.centroids[first_is_wall ? 0 : 1].x(), 1.195, 1e-9);
  EXPECT_NEAR(env.centroids[first_is_wall ? 1 : 0].y(), -0.805, 1e-9);
  for (size_t i = 0; i < env.samples.size(); ++i)
    for (size_t j = i + 1; j < env.samples.size(); ++j)
      if (env.cluster_of_sample[i] == env.cluster_of_sample[j]) {
        EXPECT_GE((env.samples[i] - env.samples[j]).norm(), 0.1 - 1e-12);
      }
  EXPECT_GE(env.samples.size(), 8u);
  EXPECT_LE(env.samples.size(), 10u);
}

TEST(Weight, ObstaclesOnTheLineOfSightLowerTheQuality) {
  const SensorModel m = Camera();
  std::mt19937_64 rng(11);
  const Eigen::Vector2d target(2.0, 0.0);
  const LineOfSightRisk risk;
  const double clear = InformationQuality(m, target, {}, risk);
  EXPECT_NEAR(clear, 0.5, 1e-12);  // w = 1 with no samples
  const auto blocked = PrepareSamples(m, {{1.0, 0.05}}, {target}, 50, rng);
  const auto aside = PrepareSamples(m, {{1.0, 1.5}}, {target}, 50, rng);
  const auto itself = PrepareSamples(m, {{2.02, 0.01}}, {target}, 50, rng);
  EXPECT_LT(InformationQuality(m, target, blocked, risk), 0.25);
  EXPECT_NEAR(InformationQuality(m, target, aside, risk), clear, 1e-12);
  // A sample of the target itself (eta close to 1) is part of the information, not a risk.
  EXPECT_GT(itself[0].eta, 0.99);
  EXPECT_NEAR(InformationQuality(m, target, itself, risk), clear, 0.01);
}

TEST(Likelihood, CombinesOverRobots) {
  const SensorModel m = Camera();
  const Eigen::Vector2d r1(2, 0), r2(0, 2);
  EXPECT_DOUBLE_EQ(SampleLikelihood(m, r1, r1), 1.0);
  EXPECT_LT(SampleLikelihood(m, {3, 1}, r1), 0.01);
  const double e1 = SampleLikelihood(m, {1.9, 0.1}, r1), e2 = SampleLikelihood(m, {1.9, 0.1}, r2);
  EXPECT_NEAR(CombinedLikelihood(m, {1.9, 0.1}, {r1, r2}), 1 - (1 - e1) * (1 - e2), 1e-12);
}

TEST(ConvertedQuality, IsTheProductOfDistinctInputs) {
  EXPECT_DOUBLE_EQ(ConvertedQuality({0.9, 0.5}), 0.45);
}

TEST(Motion, DifferentialDriveArcs) {
  const Pose2 s = PredictDiffDrive({}, {1.0, 0.0}, 2.0);
  EXPECT_NEAR(s.x, 2.0, 1e-12);
  EXPECT_NEAR(s.y, 0.0, 1e-12);
  // A quarter circle of radius r = v / omega = 1.
  const Pose2 q = PredictDiffDrive({}, {M_PI / 2, M_PI / 2}, 1.0);
  EXPECT_NEAR(q.x, 1.0, 1e-12);
  EXPECT_NEAR(q.y, 1.0, 1e-12);
  EXPECT_NEAR(q.theta, M_PI / 2, 1e-12);
  EXPECT_EQ(SampleCommands(0.5, 0.6, 5, 10).size(), 50u);
}

// Fig. 4.1(b): with an obstacle sample near the straight line to the target, the best command
// curves away from it; with no obstacle it goes straight.
TEST(Algorithm4, CurvesAwayFromAnObstacleNearTheLineOfSight) {
  const SensorModel m = Camera();
  LineOfSightRisk risk;
  risk.radius = 0.2;  // about a robot's radius
  const auto commands = SampleCommands(0.4, 0.6, 4, 13);
  const Eigen::Vector2d target(2.5, 0.0);
  std::mt19937_64 rng(5);
  const auto none = ChooseCommand(m, target, {}, commands, 2.0, risk);
  EXPECT_DOUBLE_EQ(none.best.omega, 0.0);
  const auto left = ChooseCommand(m, target, PrepareSamples(m, {{1.0, 0.15}}, {target}, 20, rng),
                                  commands, 2.0, risk);
  EXPECT_LT(left.best.omega, 0.0) << "should turn right, away from an obstacle on the left";
  const auto right = ChooseCommand(m, target, PrepareSamples(m, {{1.0, -0.15}}, {target}, 20, rng),
                                   commands, 2.0, risk);
  EXPECT_GT(right.best.omega, 0.0);
  EXPECT_GT(left.best_quality, 0.0);
  EXPECT_LT(left.best_quality, none.best_quality);
  // The straight command is worse than the chosen one when the obstacle is there.
  size_t straight = 0;
  for (size_t i = 0; i < commands.size(); ++i)
    if (commands[i].omega == 0.0 && commands[i].v == left.best.v) straight = i;
  EXPECT_GT(left.best_quality, left.qualities[straight]);
}

TEST(Algorithm4, FromRawRangePointsIsDeterministicForASeed) {
  const SensorModel m = Camera();
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 10; ++i) pts.emplace_back(0.95 + 0.01 * i, 0.15);
  auto run = [&](uint64_t seed) {
    std::mt19937_64 rng(seed);
    EnvironmentSampling es;
    es.clusters = 1;
    return ImproveInformationQuality(m, {2.5, 0.0}, pts, es, 20, SampleCommands(0.4, 0.6, 4, 13),
                                     2.0, LineOfSightRisk{0.2}, rng);
  };
  const auto a = run(1), b = run(1);
  EXPECT_EQ(a.qualities, b.qualities);
  EXPECT_LT(a.best.omega, 0.0);
}

}  // namespace
}  // namespace iq

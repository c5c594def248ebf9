#pragma once
/// @file
/// The information quality (IQ) measure of IQ-ASyMTRe+ (Zhang 2012, Sec. 4.1.2):
/// Qual(F | P_Env) = i(F) * w(F | P_Env), with the sensor quality model i (Eq. 4.1 and the product
/// form of Sec. 7.2), the sensor uncertainty model U (Eq. 4.2), environment sampling (k-means over
/// range readings), uncertainty sampling (Metropolis-Hastings), likelihoods, risk and the weight.
/// All positions are 2-D, in metres, in the frame of the robot that carries the sensor (x forward).

#include <Eigen/Core>
#include <random>
#include <vector>

namespace iq {

/// A position relative to the sensor in polar form: range l and bearing theta (radians, 0 ahead).
struct Polar {
  double range{0.0};
  double bearing{0.0};
};

Polar ToPolar(const Eigen::Vector2d& p);
Eigen::Vector2d FromPolar(const Polar& p);

/// Parameters of one range or bearing sensor (camera, laser fiducial).
struct SensorModel {
  enum class QualityForm {
    kWeightedSum,  ///< Eq. 4.1: a (l_max - l)/l_max + (1 - a)(theta_max - |theta|)/theta_max
    kProduct,      ///< Sec. 7.2: (l_max - l)/l_max * (theta_max - |theta|)/theta_max (0 on the boundary)
  };
  double max_range{4.0};            ///< l_max, metres
  double max_angle{M_PI / 2};       ///< theta_max, radians (half the field of view)
  QualityForm form{QualityForm::kProduct};
  double a{0.5};                    ///< weighting factor of Eq. 4.1
  Eigen::Matrix2d scale{Eigen::Matrix2d::Identity() * 0.1};  ///< M of Eq. 4.2 (camera: 0.1 I)
  Eigen::Matrix2d noise{Eigen::Matrix2d::Identity()};        ///< Sigma of Eq. 4.2
  /// Covariance of a reading in (range, bearing): M Sigma M^T.
  Eigen::Matrix2d Covariance() const { return scale * noise * scale.transpose(); }
};

/// The sensor quality model I (Eq. 4.1 / Sec. 7.2) in [0, 1]; 0 outside range or field of view.
double SensorQuality(const SensorModel& model, const Polar& p);

/// The sensor uncertainty model U (Eq. 4.2): the density of reading `reading` given the true
/// relative position `truth`, a normal distribution in (range, bearing) with covariance M Sigma M^T.
double UncertaintyDensity(const SensorModel& model, const Polar& reading, const Polar& truth);

/// k-means (k-means++ seeding from `rng`, then Lloyd iterations until no point changes cluster or
/// `max_iterations`) of planar points into at most k clusters. Returns the centroids and, when
/// `labels` is given, each point's cluster. O(n k iterations).
std::vector<Eigen::Vector2d> KMeans(const std::vector<Eigen::Vector2d>& points, int k,
                                    int max_iterations, std::mt19937_64& rng,
                                    std::vector<int>* labels = nullptr);

/// Environment sampling (Sec. 4.1.2): k-means clustering of range points (k-means++ seeding,
/// Lloyd iterations), then within each cluster points at least `granularity` apart.
/// O(n k iters) for n points.
struct EnvironmentSampling {
  int clusters{4};
  double granularity{0.1};  ///< metres between samples
  int max_iterations{50};
};
struct EnvironmentSamples {
  std::vector<Eigen::Vector2d> samples;
  std::vector<int> cluster_of_sample;
  std::vector<Eigen::Vector2d> centroids;
};
EnvironmentSamples SampleEnvironment(const std::vector<Eigen::Vector2d>& points,
                                     const EnvironmentSampling& params, std::mt19937_64& rng);

/// Uncertainty sampling: `count` samples of U(. | sample) by Metropolis-Hastings with a Gaussian
/// random-walk proposal (burn-in and thinning inside). Returns Cartesian positions.
std::vector<Eigen::Vector2d> SampleUncertainty(const SensorModel& model, const Eigen::Vector2d& sample,
                                               int count, std::mt19937_64& rng);

/// One environment sample with its uncertainty samples and the likelihood eta_z that it is one of
/// the robots the information refers to.
struct WeightedSample {
  Eigen::Vector2d position;
  std::vector<Eigen::Vector2d> uncertainty;  ///< S_z
  double eta{0.0};
};

/// eta_z^i = U(s_z | P^i) / Z with Z = U(P^i + c | P^i), c = (0.2, 0.2) m, clipped to [0, 1].
double SampleLikelihood(const SensorModel& model, const Eigen::Vector2d& sample,
                        const Eigen::Vector2d& robot, double c = 0.2);
/// eta_z = 1 - prod_i (1 - eta_z^i) over the robots in `robots`.
double CombinedLikelihood(const SensorModel& model, const Eigen::Vector2d& sample,
                          const std::vector<Eigen::Vector2d>& robots, double c = 0.2);

/// The application's risk function H and combination C for relative-position information: a
/// sample is risky when it lies within `radius` of the line of sight from the sensor (origin) to
/// the target, or of the target itself; C is the fraction of risky uncertainty samples (Fig. 4.1b).
struct LineOfSightRisk {
  double radius{0.3};
  double H(const Eigen::Vector2d& s, const Eigen::Vector2d& target) const;
  double C(const std::vector<Eigen::Vector2d>& uncertainty, const Eigen::Vector2d& target) const;
};

/// The weight w(F | P_Env) = prod_z (1 - tau_z (1 - eta_z)), in [0, 1].
double Weight(const std::vector<WeightedSample>& samples, const Eigen::Vector2d& target,
              const LineOfSightRisk& risk);

/// Qual = i(F) * w(F | P_Env) for F_R(target, sensor robot).
double InformationQuality(const SensorModel& model, const Eigen::Vector2d& target,
                          const std::vector<WeightedSample>& samples, const LineOfSightRisk& risk);

/// Def. 4.1.1: the quality of converted information is the product of the qualities of its
/// distinct inputs (pass each distinct input once).
double ConvertedQuality(const std::vector<double>& distinct_input_qualities);

/// Prepares environment samples for the IQ measure: uncertainty samples and likelihoods with
/// respect to the robots the information refers to (here the target). With `body_radius` > 0
/// each robot is a disc: a sample's likelihood of being that robot is taken against the robot's
/// centre and the point of its footprint nearest the sample, so range readings of a robot's own
/// faces count as the robot.
std::vector<WeightedSample> PrepareSamples(const SensorModel& model,
                                           const std::vector<Eigen::Vector2d>& env_samples,
                                           const std::vector<Eigen::Vector2d>& robots,
                                           int uncertainty_samples, std::mt19937_64& rng,
                                           double body_radius = 0.0);

}  // namespace iq

#pragma once
/// @file
/// The differential-drive motion model and Algorithm 4 of Zhang 2012 (Sec. 4.1.3): sample command
/// vectors, predict the configuration each leads to, and pick the one with the best predicted IQ.

#include <Eigen/Core>
#include <random>
#include <vector>

#include "iq/core/iq_measure.hpp"
#include "iq/core/se2.hpp"

namespace iq {


/// A command vector: forward velocity (m/s) and angular velocity (rad/s).
struct Command {
  double v{0.0};
  double omega{0.0};
};

/// F_m: the pose after executing `u` for `dt` seconds from `p`, along the exact arc of radius
/// r = v / omega (a straight line when omega is 0).
Pose2 PredictDiffDrive(const Pose2& p, const Command& u, double dt);

/// Expresses a world point in the frame of `p`.
Eigen::Vector2d ToFrame(const Pose2& p, const Eigen::Vector2d& world);

/// The command set V sampled on a grid: `n_v` forward speeds in (0, v_max] and `n_omega` angular
/// speeds in [-omega_max, omega_max] (n_v * n_omega commands; an odd n_omega includes omega = 0).
std::vector<Command> SampleCommands(double v_max, double omega_max, int n_v, int n_omega);

/// What Algorithm 4 returns: the best command and the predicted IQ of every command.
struct CommandChoice {
  Command best;
  double best_quality{0.0};
  std::vector<Command> commands;
  std::vector<double> qualities;  ///< Qual(F | P_Env)^q for each command q
};

/// Algorithm 4 for F_R(target, local) retrieved by the robot's own sensor. `target` and the
/// prepared environment samples are in the robot's current frame; the world is static over `dt`.
/// O(M |V| |S|) for M uncertainty samples per environment sample.
CommandChoice ChooseCommand(const SensorModel& model, const Eigen::Vector2d& target,
                            const std::vector<WeightedSample>& samples,
                            const std::vector<Command>& commands, double dt,
                            const LineOfSightRisk& risk);

/// Algorithm 4 from raw range points: environment sampling, likelihoods and uncertainty sampling
/// (with `uncertainty_samples` per sample), then ChooseCommand.
CommandChoice ImproveInformationQuality(const SensorModel& model, const Eigen::Vector2d& target,
                                        const std::vector<Eigen::Vector2d>& range_points,
                                        const EnvironmentSampling& sampling,
                                        int uncertainty_samples,
                                        const std::vector<Command>& commands, double dt,
                                        const LineOfSightRisk& risk, std::mt19937_64& rng);

}  // namespace iq

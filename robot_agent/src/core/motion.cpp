#include "iq/core/motion.hpp"

#include <algorithm>
#include <cmath>

namespace iq {

Pose2 PredictDiffDrive(const Pose2& p, const Command& u, double dt) {
  Pose2 q;
  if (std::abs(u.omega) < 1e-9) {
    q.x = p.x + u.v * dt * std::cos(p.theta);
    q.y = p.y + u.v * dt * std::sin(p.theta);
    q.theta = p.theta;
    return q;
  }
  const double r = u.v / u.omega;
  const double th = p.theta + u.omega * dt;
  q.x = p.x + r * (std::sin(th) - std::sin(p.theta));
  q.y = p.y - r * (std::cos(th) - std::cos(p.theta));
  q.theta = std::atan2(std::sin(th), std::cos(th));
  return q;
}

Eigen::Vector2d ToFrame(const Pose2& p, const Eigen::Vector2d& w) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const Eigen::Vector2d d(w.x() - p.x, w.y() - p.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

std::vector<Command> SampleCommands(double v_max, double omega_max, int n_v, int n_omega) {
  std::vector<Command> out;
  for (int i = 1; i <= n_v; ++i)
    for (int j = 0; j < n_omega; ++j) {
      const double w = n_omega == 1 ? 0.0 : -omega_max + 2.0 * omega_max * j / (n_omega - 1);
      out.push_back(Command{v_max * i / n_v, w});
    }
  return out;
}

CommandChoice ChooseCommand(const SensorModel& model, const Eigen::Vector2d& target,
                            const std::vector<WeightedSample>& samples,
                            const std::vector<Command>& commands, double dt,
                            const LineOfSightRisk& risk) {
  CommandChoice out;
  out.commands = commands;
  out.qualities.reserve(commands.size());
  out.best_quality = -1.0;
  const double r2 = risk.radius * risk.radius;
  for (const auto& u : commands) {
    const Pose2 next = PredictDiffDrive(Pose2{}, u, dt);
    const double c = std::cos(next.theta), s = std::sin(next.theta);
    auto to_next = [&](const Eigen::Vector2d& w) {
      const double dx = w.x() - next.x, dy = w.y() - next.y;
      return Eigen::Vector2d(c * dx + s * dy, -s * dx + c * dy);
    };
    const Eigen::Vector2d t = to_next(target);
    const double i = SensorQuality(model, ToPolar(t));
    double w = 1.0;
    if (i > 0) {
      const double len2 = t.squaredNorm();
      for (const auto& smp : samples) {
        if (smp.uncertainty.empty()) continue;
        int risky = 0;
        for (const auto& m : smp.uncertainty) {
          // H: inside the risk radius of the line of sight [0, t] (LineOfSightRisk::H, inlined).
          const Eigen::Vector2d q = to_next(m);
          const double k = len2 > 0 ? std::clamp(q.dot(t) / len2, 0.0, 1.0) : 0.0;
          risky += (q - k * t).squaredNorm() < r2 ? 1 : 0;
        }
        const double tau = static_cast<double>(risky) / static_cast<double>(smp.uncertainty.size());
        w *= 1.0 - tau * (1.0 - smp.eta);
      }
    }
    const double q = i * w;
    out.qualities.push_back(q);
    if (q > out.best_quality) {
      out.best_quality = q;
      out.best = u;
    }
  }
  if (out.best_quality < 0) out.best_quality = 0;
  return out;
}

CommandChoice ImproveInformationQuality(const SensorModel& model, const Eigen::Vector2d& target,
                                        const std::vector<Eigen::Vector2d>& range_points,
                                        const EnvironmentSampling& sampling,
                                        int uncertainty_samples,
                                        const std::vector<Command>& commands, double dt,
                                        const LineOfSightRisk& risk, std::mt19937_64& rng) {
  const EnvironmentSamples env = SampleEnvironment(range_points, sampling, rng);
  const auto prepared = PrepareSamples(model, env.samples, {target}, uncertainty_samples, rng);
  return ChooseCommand(model, target, prepared, commands, dt, risk);
}

}  // namespace iq

#pragma once
/// @file
/// The `explore` and `monitor` MS classes (Zhang 2012, Sec. 7.1, Fig. 7.2, the dynamic monitoring
/// task): "the robots simply use the local sensor information to search the space while
/// maintaining a connected sensor network" (two robots are connected when one is in the other's
/// sensor FOV). Both use only what the robot itself senses: its laser (F_A(local)) and its
/// fiducial sightings of teammates (F_R(X, local), X not an object of the robot config).
///
/// ExploreController picks, every control step, the command of a small grid (speeds x turns)
/// with the best score after a short prediction (the teammates and obstacles held still):
///  - progress along a wander heading, drawn anew every `wander_period_s` from the task's seed
///    (kept in the robot's odometry frame, so it does not turn with the robot);
///  - a penalty for a teammate predicted closer than `separation_m`, and for an obstacle (laser
///    point) closer than `obstacle_m` to the predicted path; a command whose path comes within
///    `clearance_m` of a laser point is not taken;
///  - connectivity: while a teammate is in view, only commands that keep at least one teammate
///    predicted within `keep_range_fraction` of the sensor's range and `keep_angle_fraction` of its
///    half field of view are taken (the robot may leave the others: it stays sensed by one);
///    when the nearest teammate is beyond that range the robot closes in on it instead of wandering.
///  - with no teammate in view, the robot turns on the spot towards where it last saw one (its
///    bearing carried by the robot's own turning), or, having never seen one, at `search_omega`.
///
/// MonitorController (`monitor`) explores the same way; its MS also requires F_G(target) (the
/// global position of the task's target, Fig. 7.2: "the robots are to provide global positions of
/// the targets"), which the coalition provides (Alg. 1/5: chains of teammates that see each other
/// and the target, and the robot that localises). Whenever it is evaluated the controller reports
/// it (MsOutput::provided). Its command needs nothing from the coalition, so the executor runs it
/// also while Alg. 6 searches (MsController::ActsWithoutCoalition): the robot keeps exploring
/// until a target enters and a coalition can provide its position.

#include <Eigen/Core>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "iq/core/iq_measure.hpp"
#include "iq/core/motion.hpp"
#include "iq/exec/ms_registry.hpp"

namespace iq::exec {

/// A teammate this robot senses now, in base_link.
struct SeenTeammate {
  std::string id;
  Eigen::Vector2d at;
};

/// The teammates among `sensed` (F_R(X, local) with a position payload, X not in `objects`).
std::vector<SeenTeammate> SeenTeammates(const std::vector<agent::SensedValue>& sensed,
                                        const std::set<std::string>& objects);

/// Whether a teammate at `at` (base_link) is inside the keep region of `p` (range and angle).
bool InKeepRegion(const ExploreParams& p, const Eigen::Vector2d& at);

/// One scored candidate command (for tests and logs).
struct ExploreChoice {
  Command command;
  double score{0.0};
  bool feasible{false};
  std::string mode;  ///< "wander", "close-in", "search"
};

class ExploreController : public MsController {
 public:
  explicit ExploreController(const MsTask& task);
  MsOutput Step(const MsInputs& in) override;
  bool ActsWithoutCoalition() const override { return true; }

  /// The choice of one step from the robot's own sensing (and the wander heading, odometry
  /// frame); pure, for tests. `teammates` and `laser` in base_link, `heading` the robot's
  /// odometry heading, `last_bearing` where a teammate was last seen (base_link), if ever.
  static ExploreChoice Choose(const ExploreParams& p, const std::vector<SeenTeammate>& teammates,
                              const std::vector<Eigen::Vector2d>& laser, double wander_heading,
                              double heading, const std::optional<double>& last_bearing);

  double wander_heading() const { return wander_heading_; }
  double heading() const { return heading_; }

 protected:
  MsTask task_;

 private:
  std::mt19937_64 rng_;
  double wander_heading_{0.0};
  double next_wander_s_{-1.0};
  double heading_{0.0};  ///< the robot's heading in its odometry frame (its own commands integrated)
  double last_s_{-1.0};
  std::optional<double> last_bearing_;  ///< a teammate last seen, bearing in base_link
};

/// monitor: explore, and report F_G(target) whenever the coalition provides it.
class MonitorController : public ExploreController {
 public:
  MonitorController(const MsTask& task, const ConversionRegistry& conv) : ExploreController(task), conv_(conv) {}
  MsOutput Step(const MsInputs& in) override;

 private:
  const ConversionRegistry& conv_;
};

}  // namespace iq::exec

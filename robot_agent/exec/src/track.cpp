#include "iq/exec/track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "iq/exec/iq_execution.hpp"

namespace iq::exec {

// --- TargetMemory ---------------------------------------------------------------------------------

void TargetMemory::Update(double now_s, const Pose2& odom, const std::optional<Eigen::Vector2d>& seen) {
  if (!seen) return;
  const Pose2 at = ComposePose(odom, Pose2{seen->x(), seen->y(), 0.0});
  in_odom_ = Eigen::Vector2d(at.x, at.y);
  seen_s_ = now_s;
  have_ = true;
  reached_ = false;
}

std::optional<Eigen::Vector2d> TargetMemory::Remembered(double now_s, const Pose2& odom) const {
  if (!have_ || now_s - seen_s_ > memory_s_) return std::nullopt;
  const Eigen::Vector2d local = ToFrame(odom, in_odom_);
  if (reached_ || (now_s > seen_s_ && local.norm() <= reach_m_)) {
    // Once reached, it stays reached until the target is seen again.
    const_cast<TargetMemory*>(this)->reached_ = true;
    return std::nullopt;
  }
  return local;
}

double TargetMemory::SinceSeen(double now_s) const {
  return have_ ? now_s - seen_s_ : std::numeric_limits<double>::infinity();
}

// --- VFH --------------------------------------------------------------------------------------------

namespace {
int Sectors(const VfhParams& p) { return std::max(4, static_cast<int>(std::lround(360.0 / p.sector_deg))); }
int Wrap(int k, int n) { return ((k % n) + n) % n; }
}  // namespace

int SectorOf(double bearing, const VfhParams& params) {
  const int n = Sectors(params);
  const double sector = 2 * M_PI / n;
  const double b = std::remainder(bearing, 2 * M_PI);  // [-pi, pi]
  return Wrap(static_cast<int>(std::floor((b + M_PI) / sector)), n);
}

double BearingOf(int sector, const VfhParams& params) {
  const int n = Sectors(params);
  return -M_PI + (Wrap(sector, n) + 0.5) * 2 * M_PI / n;
}

std::vector<double> PolarHistogram(const std::vector<Eigen::Vector2d>& points, const VfhParams& params) {
  const int n = Sectors(params);
  const double sector = 2 * M_PI / n;
  std::vector<double> h(n, 0.0);
  const double b = params.a / params.window_m;
  for (const auto& p : points) {
    const double d = p.norm();
    if (d >= params.window_m || d < 1e-6) continue;
    const double m = params.a - b * d;  // c = 1 for a laser return
    const double bearing = std::atan2(p.y(), p.x());
    // Enlarged by the robot's radius: every sector the point's disc of radius r covers.
    const double half = d <= params.robot_radius ? M_PI / 2 : std::asin(params.robot_radius / d);
    const int k0 = SectorOf(bearing - half, params);
    const int span = static_cast<int>(std::floor(2 * half / sector)) + 1;
    for (int i = 0; i <= span; ++i) {
      const int k = Wrap(k0 + i, n);
      const double centre = BearingOf(k, params);
      if (std::abs(std::remainder(centre - bearing, 2 * M_PI)) < half + sector / 2) h[k] += m;
    }
  }
  return h;
}

std::vector<double> SmoothHistogram(const std::vector<double>& h, int l) {
  const int n = static_cast<int>(h.size());
  std::vector<double> out(n, 0.0);
  for (int k = 0; k < n; ++k) {
    double s = 0;
    for (int i = -l; i <= l; ++i) s += (l + 1 - std::abs(i)) * h[Wrap(k + i, n)];
    out[k] = s / (2 * l + 1);
  }
  return out;
}

std::vector<Valley> CandidateValleys(const std::vector<double>& h, double threshold) {
  const int n = static_cast<int>(h.size());
  std::vector<Valley> out;
  int start = -1;  // a blocked sector to start from, so that no valley is cut at index 0
  for (int k = 0; k < n; ++k) {
    if (h[k] >= threshold) {
      start = k;
      break;
    }
  }
  if (start < 0) return {Valley{0, n - 1, n}};
  int first = -1;
  for (int i = 1; i <= n; ++i) {
    const int k = Wrap(start + i, n);
    const bool free = h[k] < threshold;
    if (free && first < 0) first = k;
    if (!free && first >= 0) {
      const int last = Wrap(k - 1, n);
      out.push_back(Valley{first, last, Wrap(last - first, n) + 1});
      first = -1;
    }
  }
  return out;
}

std::optional<double> VfhSteering(const std::vector<double>& smoothed, const std::vector<Valley>& valleys,
                                  double target_bearing, const VfhParams& params) {
  if (valleys.empty()) return std::nullopt;
  const int n = static_cast<int>(smoothed.size());
  const int kt = SectorOf(target_bearing, params);
  const auto contains = [n](const Valley& v, int k) { return Wrap(k - v.first, n) < v.size; };
  // The target's sector in a valley: straight to the target if the valley is wide, or if the
  // target sits at least s_max / 2 inside it on both sides; else the valley's centre.
  for (const auto& v : valleys) {
    if (!contains(v, kt)) continue;
    const int from_first = Wrap(kt - v.first, n), to_last = Wrap(v.last - kt, n);
    if (v.size >= n || (from_first >= params.wide_sectors / 2 && to_last >= params.wide_sectors / 2)) return target_bearing;
    if (v.size < params.wide_sectors) {
      return std::remainder(BearingOf(v.first, params) + (v.size - 1) / 2.0 * 2 * M_PI / n, 2 * M_PI);
    }
    // A wide valley with the target near one border: s_max / 2 inside from that border.
    if (from_first < to_last) return BearingOf(v.first, params) + (params.wide_sectors / 2.0) * 2 * M_PI / n;
    return BearingOf(v.last, params) - (params.wide_sectors / 2.0) * 2 * M_PI / n;
  }
  // The nearest valley border k_n to the target sector (either way round).
  int best_dist = n + 1;
  double direction = 0;
  for (const auto& v : valleys) {
    const int d_first = std::min(Wrap(v.first - kt, n), Wrap(kt - v.first, n));
    const int d_last = std::min(Wrap(v.last - kt, n), Wrap(kt - v.last, n));
    const double sector = 2 * M_PI / n;
    const double w = std::min<double>(params.wide_sectors, v.size);  // k_f - k_n, in sectors
    if (d_first < best_dist) {
      best_dist = d_first;
      direction = BearingOf(v.first, params) + (w - 1) / 2.0 * sector;
    }
    if (d_last < best_dist) {
      best_dist = d_last;
      direction = BearingOf(v.last, params) - (w - 1) / 2.0 * sector;
    }
  }
  return std::remainder(direction, 2 * M_PI);
}

// --- trackers -----------------------------------------------------------------------------------------

namespace {

/// Standing still and the turns on the spot, then SampleCommands' forward commands.
std::vector<Command> TrackCommands(const TrackParams& p, const MotorSchemaParams& s) {
  std::vector<Command> out;
  for (const auto& c : SampleCommands(s.v_max, s.omega_max, 1, p.command_turns)) out.push_back({0.0, c.omega});
  for (const auto& c : SampleCommands(s.v_max, s.omega_max, p.command_speeds, p.command_turns)) out.push_back(c);
  return out;
}

/// Whether the arc of `u` over `dt` comes within `clearance` of a point (base_link).
bool Collides(const Command& u, double dt, const std::vector<Eigen::Vector2d>& points, double clearance) {
  if (u.v <= 0) return false;
  constexpr int kSteps = 5;
  const double c2 = clearance * clearance;
  for (int i = 1; i <= kSteps; ++i) {
    const Pose2 q = PredictDiffDrive(Pose2{}, u, dt * i / kSteps);
    for (const auto& p : points) {
      if ((p - Eigen::Vector2d(q.x, q.y)).squaredNorm() < c2) return true;
    }
  }
  return false;
}

}  // namespace

IqTracker::IqTracker(const TrackParams& params, const MotorSchemaParams& schemas)
    : params_(params), schemas_(schemas), commands_(TrackCommands(params, schemas)), rng_(params.seed) {}

Command IqTracker::Step(const TrackInputs& in) {
  static const std::vector<Eigen::Vector2d> kNone;
  const auto& points = in.laser_points ? *in.laser_points : kNone;
  // Algorithm 4: environment samples, their likelihoods of being the target and their
  // uncertainty samples; then the predicted measure of every command.
  const EnvironmentSamples env = SampleEnvironment(points, params_.sampling, rng_);
  const auto samples = PrepareTargetSamples(params_.model, in.target, params_.target_radius, env.samples,
                                            params_.uncertainty_samples, rng_);
  last_ = ChooseCommand(params_.model, in.target, samples, commands_, params_.predict_dt, params_.risk);
  // The camera's near limit and collisions predict nothing.
  last_.best_quality = 0;
  last_.best = Command{};
  for (size_t q = 0; q < commands_.size(); ++q) {
    const Pose2 next = PredictDiffDrive(Pose2{}, commands_[q], params_.predict_dt);
    if (ToFrame(next, in.target).norm() < params_.min_range ||
        Collides(commands_[q], params_.predict_dt, points, params_.clearance)) {
      last_.qualities[q] = 0;
    }
    if (last_.qualities[q] > last_.best_quality) {
      last_.best_quality = last_.qualities[q];
      last_.best = commands_[q];
    }
  }
  if (last_.best_quality > 0) return last_.best;
  // Out of every view a command reaches within the horizon: go to where the target is (or was
  // last seen), or, at the camera's near limit, turn towards it.
  if (in.target.norm() <= params_.min_range) {
    const double bearing = std::atan2(in.target.y(), in.target.x());
    return Command{0.0, std::clamp(schemas_.heading_gain * bearing, -schemas_.omega_max, schemas_.omega_max)};
  }
  return GotoRelative(in.target, points, params_.min_range, schemas_);
}

VfhTracker::VfhTracker(const TrackParams& params, const MotorSchemaParams& schemas) : schemas_(schemas) {
  vfh_.desired_range = params.min_range;
}

Command VfhTracker::Step(const TrackInputs& in) {
  static const std::vector<Eigen::Vector2d> kNone;
  const auto& points = in.laser_points ? *in.laser_points : kNone;
  const auto h = SmoothHistogram(PolarHistogram(points, vfh_), vfh_.smoothing);
  const auto valleys = CandidateValleys(h, vfh_.threshold);
  const double range = in.target.norm();
  const double bearing = std::atan2(in.target.y(), in.target.x());
  const auto steer = VfhSteering(h, valleys, bearing, vfh_);
  if (!steer) return Command{};  // boxed in: stop
  Command u;
  u.omega = std::clamp(vfh_.angle_gain * *steer, -schemas_.omega_max, schemas_.omega_max);
  const double ahead = h[SectorOf(0.0, vfh_)];
  u.v = std::clamp(vfh_.range_gain * (range - vfh_.desired_range), 0.0, schemas_.v_max) *
        std::max(0.0, 1.0 - std::min(ahead, vfh_.density_max) / vfh_.density_max) *
        (1.0 - std::abs(u.omega) / (2 * schemas_.omega_max));
  // Steering more than 90 degrees away: turn first.
  if (std::abs(*steer) > M_PI / 2) u.v = 0;
  return u;
}

TrackerRegistry& TrackerRegistry::Default() {
  static TrackerRegistry r = [] {
    TrackerRegistry t;
    t.Register("iq", [](const TrackParams& p, const MotorSchemaParams& s) {
      return std::unique_ptr<Tracker>(new IqTracker(p, s));
    });
    t.Register("vfh", [](const TrackParams& p, const MotorSchemaParams& s) {
      return std::unique_ptr<Tracker>(new VfhTracker(p, s));
    });
    return t;
  }();
  return r;
}

void TrackerRegistry::Register(const std::string& name, Factory factory) { factories_[name] = std::move(factory); }

std::vector<std::string> TrackerRegistry::Names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : factories_) out.push_back(k);
  return out;
}

std::unique_ptr<Tracker> TrackerRegistry::Make(const std::string& name, const TrackParams& params,
                                               const MotorSchemaParams& schemas) const {
  CheckTracker(name);
  return factories_.at(name)(params, schemas);
}

void CheckTracker(const std::string& name) {
  const auto& r = TrackerRegistry::Default();
  if (r.Has(name)) return;
  std::string names;
  for (const auto& n : r.Names()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("no tracker '" + name + "' is registered (registered: " + names + ")");
}

// --- the track MS ---------------------------------------------------------------------------------

TrackController::TrackController(const MsTask& task, const MotorSchemaParams& params, const ConversionRegistry& conv)
    : task_(task), conv_(conv), tracker_(TrackerRegistry::Default().Make(task.track.tracker, task.track, params)) {
  if (task.track.target.empty()) throw std::invalid_argument("the track MS needs a target entity");
}

MsOutput TrackController::Step(const MsInputs& in) {
  MsOutput out;
  const auto t = RelativePose(task_.track.target, kLocal, *in.values, conv_);
  if (!t || t->value.kind != ValueKind::kPose) return out;
  out.has_inputs = true;
  const Eigen::Vector2d at(t->value.pose.pose.x, t->value.pose.pose.y);
  out.goal_distance = at.norm();
  out.command = tracker_->Step(TrackInputs{at, in.laser_points});
  return out;
}

}  // namespace iq::exec

#include "iq/exec/iq_execution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "iq/core/min_iis.hpp"

namespace iq::exec {

void CheckMsClass(const std::string& ms_class) {
  if (MsRegistry::Default().Find(ms_class)) return;
  std::string names;
  for (const auto& n : MsRegistry::Default().Names()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown MS class '" + ms_class + "' (registered: " + names + ")");
}

const char* Alg7ActionName(Alg7Action a) {
  switch (a) {
    case Alg7Action::kWaiting: return "waiting";
    case Alg7Action::kExecuteMs: return "execute-ms";
    case Alg7Action::kImproveIq: return "improve-iq";
    case Alg7Action::kRequestImprove: return "request-improve";
    case Alg7Action::kRelax: return "relax";
    case Alg7Action::kDone: return "done";
    case Alg7Action::kFailed: return "failed";
  }
  return "?";
}

MsTask WithExecutionParams(MsTask task, const ExecutionParams& params) {
  TrackParams& t = task.track;
  t.model = params.fiducial;
  t.risk = params.risk;
  t.sampling = params.sampling;
  t.uncertainty_samples = params.uncertainty_samples;
  t.command_speeds = params.command_speeds;
  t.command_turns = params.command_turns;
  t.predict_dt = params.predict_dt;
  t.seed = params.seed + 41;
  ExploreParams& e = task.explore;
  e.model = params.fiducial;
  e.v_max = params.schemas.v_max;
  e.omega_max = params.schemas.omega_max;
  e.seed = params.seed + 43;
  return task;
}

void CheckStrategy(const std::string& strategy) {
  if (strategy != "miniis" && strategy != "select-one")
    throw std::invalid_argument("unknown strategy '" + strategy + "' (miniis or select-one)");
}

Iis RequiredInformation(const RobotCapabilities& robot, const std::string& ms_class,
                        const std::string& reference, const std::string& box, const std::string& target,
                        const std::string& strategy) {
  CheckStrategy(strategy);
  const MsClass* cls = nullptr;
  for (const auto& c : robot.ms_classes) {
    if (c.name == ms_class) cls = &c;
  }
  if (!cls) throw std::invalid_argument("robot " + robot.id + " has no MS class " + ms_class);
  Iis kernel;
  if (strategy == "select-one") {
    // Select-one (Sec. 7.2.2): only the first MS of the class, its required set as it is.
    if (cls->implementations.empty())
      throw std::invalid_argument("MS class " + ms_class + " of robot " + robot.id + " has no implementation");
    kernel = cls->implementations.front().requires;
    std::sort(kernel.begin(), kernel.end());
  } else {
    const Iis min_iis = ApproximateMinIis(*cls, robot.rules);
    if (min_iis.empty()) {
      throw std::invalid_argument("MS class " + ms_class + " of robot " + robot.id +
                                  " has an empty approximated MinIIS");
    }
    Iis prefer = robot.a_priori;
    for (const auto& s : robot.sensors) prefer.insert(prefer.end(), s.yields.begin(), s.yields.end());
    kernel = KernelIis(min_iis, robot.rules, prefer);
  }
  for (auto& inst : kernel) {
    for (auto& r : inst.referents) {
      if (!r.instantiated) continue;
      if (!reference.empty() && r.name == "leader") r.name = reference;
      if (!box.empty() && r.name == "box") r.name = box;
      if (!target.empty() && r.name == "target") r.name = target;
    }
  }
  return kernel;
}

Alg7Decision DecideAlg7(const std::vector<ConstraintQuality>& qualities, double rho1,
                        double rho2) {
  Alg7Decision d;
  // A derived measure that is available counts as good enough (its sensor constraints decide).
  const auto measure = [rho1](const ConstraintQuality& q) {
    return q.derived && q.quality > 0 ? std::max(q.quality, rho1) : q.quality;
  };
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < qualities.size(); ++i) {
    const auto& q = qualities[i];
    const double m = measure(q);
    // The lowest measure decides; on a tie a locally retrieved instance is preferred, because
    // Algorithm 4 can act on it here.
    if (m < lowest - 1e-12 ||
        (std::abs(m - lowest) <= 1e-12 && q.local_sensor && d.constraint >= 0 &&
         !qualities[d.constraint].local_sensor)) {
      lowest = m;
      d.constraint = static_cast<int>(i);
    }
  }
  if (d.constraint < 0) return d;
  const auto& q = qualities[d.constraint];
  if (lowest < rho2) {
    d.action = Alg7Action::kRelax;
  } else if (lowest < rho1) {
    d.action = q.local_sensor && q.target_local ? Alg7Action::kImproveIq
                                                : Alg7Action::kRequestImprove;
  }
  return d;
}

std::vector<WeightedSample> PrepareTargetSamples(const SensorModel& model,
                                                 const Eigen::Vector2d& target,
                                                 double target_radius,
                                                 const std::vector<Eigen::Vector2d>& env_samples,
                                                 int uncertainty_samples, std::mt19937_64& rng) {
  return PrepareSamples(model, env_samples, {target}, uncertainty_samples, rng, target_radius);
}

double MeasureRelativeIq(const SensorModel& model, const Eigen::Vector2d& target,
                         const std::vector<Eigen::Vector2d>& env_samples,
                         const LineOfSightRisk& risk, int uncertainty_samples,
                         std::mt19937_64& rng, double target_radius) {
  const auto samples =
      PrepareTargetSamples(model, target, target_radius, env_samples, uncertainty_samples, rng);
  return InformationQuality(model, target, samples, risk);
}

std::vector<bool> KeepsViews(const SensorModel& model, const std::vector<Command>& candidates,
                             const std::vector<TargetView>& views, double dt,
                             const LineOfSightRisk& risk, double keep_quality) {
  std::vector<bool> keeps(candidates.size(), true);
  const std::vector<Command> still{Command{}};
  for (const auto& view : views) {
    const double now = ChooseCommand(model, view.target, view.samples, still, dt, risk).best_quality;
    // A view with a floor of its own (the robot's own coalition's) is kept above it only while
    // the prediction of standing still is: where the model already predicts less (close range,
    // the edge), it does not hold the robot still against a measure the sensor still gives.
    if (view.floor >= 0 && now < view.floor) continue;
    const double floor = std::min(view.floor >= 0 ? view.floor : keep_quality, now) - 1e-3;
    const auto predicted = ChooseCommand(model, view.target, view.samples, candidates, dt, risk);
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (predicted.qualities[i] < floor) keeps[i] = false;
    }
  }
  return keeps;
}

Command KeepViews(const Command& u, const std::vector<Command>& grid,
                  const std::vector<TargetView>& views, const SensorModel& model, double dt,
                  const LineOfSightRisk& risk, double keep_quality, double v_max, double omega_max,
                  const std::vector<double>* own) {
  if (views.empty()) return u;
  return CentreViews(ChooseKeepingViews(u, grid, views, model, dt, risk, keep_quality, v_max, omega_max, own),
                     views, model, omega_max);
}

Command CentreViews(const Command& u, const std::vector<TargetView>& views, const SensorModel& model,
                    double omega_max, double edge_fraction) {
  // The view nearest its edge decides: past edge_fraction of the half field of view, turn
  // towards it, the faster the closer to the edge.
  const double edge = edge_fraction * model.max_angle;
  double need = 0.0, worst = 0.0;
  for (const auto& v : views) {
    if (!v.centre) continue;
    const double b = std::atan2(v.target.y(), v.target.x());
    const double excess = std::abs(b) - edge;
    if (excess <= worst) continue;
    worst = excess;
    need = std::copysign(omega_max * std::min(1.0, excess / std::max(1e-6, model.max_angle - edge)), b);
  }
  if (worst <= 0.0 || u.omega * need >= need * need) return u;  // already turning towards it enough
  return Command{u.v, need};
}

Command ChooseKeepingViews(const Command& u, const std::vector<Command>& grid,
                           const std::vector<TargetView>& views, const SensorModel& model, double dt,
                           const LineOfSightRisk& risk, double keep_quality, double v_max,
                           double omega_max, const std::vector<double>* own) {
  // Candidates: u, the grid (Alg. 4's commands, with `own` measures), turns on the spot, still.
  std::vector<Command> candidates{u};
  candidates.insert(candidates.end(), grid.begin(), grid.end());
  std::set<double> turns{0.0};
  for (const auto& c : grid) turns.insert(c.omega);
  for (const double w : turns) candidates.push_back(Command{0.0, w});
  const auto keeps = KeepsViews(model, candidates, views, dt, risk, keep_quality);
  if (keeps[0]) return u;
  int best = -1;
  double best_score = -std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < candidates.size(); ++i) {
    if (!keeps[i]) continue;
    const auto& c = candidates[i];
    double score;
    if (own && i - 1 < grid.size()) {
      score = (*own)[i - 1];
    } else if (own) {
      score = -1.0;  // a turn on the spot or standing still: only when no grid command keeps the views
    } else {
      score = -(std::abs(c.v - u.v) / std::max(1e-6, v_max) +
                std::abs(c.omega - u.omega) / std::max(1e-6, omega_max));
    }
    if (score > best_score) {
      best_score = score;
      best = static_cast<int>(i);
    }
  }
  return best >= 0 ? candidates[best] : Command{};
}

double QualityFilter::Update(const std::string& entity, double quality, double now_s) {
  auto it = state_.find(entity);
  if (it == state_.end() || now_s - it->second.first > reset_after_s_ || now_s < it->second.first) {
    state_[entity] = {now_s, quality};
    return quality;
  }
  const double alpha = 1.0 - std::exp(-(now_s - it->second.first) / std::max(1e-6, tau_s_));
  it->second.second += alpha * (quality - it->second.second);
  it->second.first = now_s;
  return it->second.second;
}

double HeadingFilter::Update(double measured, double now_s, double own_omega) {
  const double dt = now_s - last_s_;
  if (!init_ || dt > reset_after_s_ || dt < 0) {
    init_ = true;
    estimate_ = std::remainder(measured, 2 * M_PI);
    last_s_ = now_s;
    outlier_since_s_ = -1.0;
    return estimate_;
  }
  last_s_ = now_s;
  // This robot turning left by omega dt turns the other robot's relative heading right.
  estimate_ = std::remainder(estimate_ - own_omega * dt, 2 * M_PI);
  const double e = std::remainder(measured - estimate_, 2 * M_PI);
  if (std::abs(e) > gate_rad_) {
    if (outlier_since_s_ < 0) outlier_since_s_ = now_s;
    if (now_s - outlier_since_s_ < persist_s_) return estimate_;
    estimate_ = std::remainder(measured, 2 * M_PI);  // it persisted: the heading did change
    outlier_since_s_ = -1.0;
    return estimate_;
  }
  outlier_since_s_ = -1.0;
  estimate_ = std::remainder(estimate_ + (1.0 - std::exp(-dt / std::max(1e-6, tau_s_))) * e, 2 * M_PI);
  return estimate_;
}

IqExecutor::IqExecutor(agent::CoalitionAgent& agent, const RobotCapabilities& robot,
                       EntityCatalog entities, MsTask task, ExecutionParams params)
    : agent_(agent),
      helper_losses_before_(agent.stats().helper_lost_relaxations),
      robot_(robot),
      entities_(std::move(entities)),
      task_(WithExecutionParams(std::move(task), params)),
      params_(params),
      controller_(MsRegistry::Default().Make(task_, params_.schemas, agent.conversions())),
      required_(RequiredInformation(robot_, task_.ms_class, task_.reference, task_.box, task_.track.target,
                                    task_.strategy)),
      rng_(params.seed),
      commands_(SampleCommands(params.schemas.v_max, params.schemas.omega_max,
                               params.command_speeds, params.command_turns)) {}

void IqExecutor::Start(double now_s) {
  started_s_ = now_s;
  agent_.StartMs(task_.ms_class, required_, now_s, task_.task_id);
}

namespace {

const agent::SensedValue* FindSensed(const std::vector<agent::SensedValue>& sensed,
                                     const agent::SensorConstraint& c) {
  for (const auto& v : sensed) {
    if (v.info == c.info && (c.sensor.empty() || v.sensor == c.sensor)) return &v;
  }
  return nullptr;
}

}  // namespace

bool IqExecutor::OwnLeavesPresent(const Perception& p) const {
  if (agent_.state() != agent::CoalitionAgent::State::kExecuting || !agent_.coalition()) return false;
  for (const auto& c : agent_.coalition()->constraints) {
    if (!FindSensed(p.sensed, c)) return false;
  }
  return true;
}

EvaluatedInputs IqExecutor::EvaluateRequired(double now_s) const {
  EvaluatedInputs out;
  for (const auto& r : required_) {
    if (auto e = agent_.Evaluate(r, now_s)) out.emplace(r, std::move(*e));
  }
  return out;
}

double IqExecutor::RequiredQuality(const InformationInstance& r, const EvaluatedInputs& values) const {
  const auto it = values.find(r);
  return it == values.end() ? 0.0 : it->second.quality;
}

Command IqExecutor::MsCommand(double now_s, const Perception& p, const EvaluatedInputs& values,
                              double* goal_distance) {
  MsInputs in;
  in.now_s = now_s;
  in.values = &values;
  in.laser_points = &p.laser_points;
  in.last_command = last_command_;
  in.sensed = &p.sensed;
  const MsOutput o = controller_->Step(in);
  *goal_distance = o.goal_distance;
  provided_ = o.provided;
  if (o.failed) {
    failure_ = o.failure;
    return Command{};
  }
  if (!o.result.empty()) result_ = o.result;
  if (o.goal_distance >= 0) {
    if (formed_distance_ < 0) formed_distance_ = o.goal_distance;
    if (best_distance_ < 0 || o.goal_distance < best_distance_) best_distance_ = o.goal_distance;
  }
  if (o.done) {
    done_ = true;
    return Command{};
  }
  Command u = o.command;
  // Do not outrun a helper seen ahead that holds its place in this robot's frame (MS^Delta).
  for (const auto& v : p.sensed) {
    if (v.info.type != "F_R" || v.payload.size() < 2) continue;
    const auto it = formed_range_.find(v.info.referents[0].name);
    if (it == formed_range_.end()) continue;
    const double range = std::hypot(v.payload[0], v.payload[1]);
    const double full = std::max(params_.follow_min_range + 0.05, params_.follow_range_fraction * it->second);
    u.v *= std::clamp((range - params_.follow_min_range) / (full - params_.follow_min_range), 0.0, 1.0);
  }
  return u;
}

std::vector<TargetView> ProvidedViews(const agent::CoalitionAgent& agent, double now_s,
                                      const Perception& p, const ExecutionParams& params,
                                      std::mt19937_64& rng) {
  std::vector<TargetView> views;
  if (params.keep_view_quality <= 0) return views;
  for (const auto& c : agent.ProvidedSightings(now_s)) {
    if (c.info.type != "F_R" || c.info.referents.size() < 2 || !c.info.referents[1].IsLocal()) continue;
    const auto* v = FindSensed(p.sensed, c);
    if (!v || v->payload.size() < 2) continue;
    const Eigen::Vector2d target(v->payload[0], v->payload[1]);
    views.push_back(TargetView{target, PrepareTargetSamples(params.fiducial, target,
                                                            params.target_radius, p.env_samples,
                                                            params.uncertainty_samples, rng)});
  }
  return views;
}

std::vector<TargetView> OwnCoalitionViews(const agent::CoalitionAgent& agent, const Perception& p,
                                          const ExecutionParams& params, std::mt19937_64& rng) {
  std::vector<TargetView> views;
  if (!params.keep_own_views || params.keep_view_quality <= 0 ||
      agent.state() != agent::CoalitionAgent::State::kExecuting || !agent.coalition())
    return views;
  for (const auto& c : agent.coalition()->constraints) {
    if (c.info.type != "F_R" || c.info.referents.size() < 2 || !c.info.referents[1].IsLocal() ||
        c.info.referents[0].IsLocal())
      continue;
    const auto* v = FindSensed(p.sensed, c);
    if (!v || v->payload.size() < 2) continue;
    const Eigen::Vector2d target(v->payload[0], v->payload[1]);
    // Only its loss is prevented (the measure kept above rho2): between rho2 and rho1 Alg. 7
    // improves it with Alg. 4 itself, and the MS may turn the view towards its edge meanwhile.
    views.push_back(TargetView{target,
                               PrepareTargetSamples(params.fiducial, target, params.target_radius, p.env_samples,
                                                    params.uncertainty_samples, rng),
                               params.rho2, false});
  }
  return views;
}

Command KeepProvidedViews(const Command& u, const agent::CoalitionAgent& agent, double now_s,
                          const Perception& p, const ExecutionParams& params,
                          const std::vector<Command>& grid, std::mt19937_64& rng,
                          const std::vector<double>* own, const std::vector<TargetView>& extra) {
  std::vector<TargetView> views = ProvidedViews(agent, now_s, p, params, rng);
  views.insert(views.end(), extra.begin(), extra.end());
  return KeepViews(u, grid, views, params.fiducial,
                   params.predict_dt, params.risk, params.keep_view_quality, params.schemas.v_max,
                   params.schemas.omega_max, own);
}

std::set<std::string> IqExecutor::AlternativesTo(const agent::Coalition& coalition,
                                                 const Perception& p) const {
  // Only a sighting that is there but of very low IQ measure because of the environment excludes
  // its robot; without one (a sensor failed, a sighting or a teammate's information is gone, a
  // robot on the edge of the view) the constraints are relaxed among the coalition's robots.
  std::set<std::string> low_robots;  // every robot this robot sees now below rho2
  std::set<std::string> candidates(coalition.members.begin(), coalition.members.end());
  for (const auto& v : p.sensed) {
    if (v.info.type != "F_R" || v.info.referents.size() < 2 || !v.info.referents[1].IsLocal()) continue;
    const Referent& who = v.info.referents[0];
    if (entities_.IsObject(who)) continue;
    if (v.quality >= params_.rho2) {
      candidates.insert(who.name);
      continue;
    }
    // Excluded only when the environment makes the measure very low (w(F | P_Env), an occluder
    // near the line of sight: "environmental reasoning", Sec. 7.2.1) while the sensor model
    // alone, i(F) at that range and bearing, is at least rho2. A robot on the edge of the view or
    // range (i(F) below rho2, 0 on the boundary) is information about to be unavailable, which
    // turning (Alg. 4) or relaxing among the coalition's robots can restore.
    if (v.payload.size() < 2) continue;
    const Eigen::Vector2d at(v.payload[0], v.payload[1]);
    if (SensorQuality(params_.fiducial, ToPolar(at)) >= params_.rho2) low_robots.insert(who.name);
  }
  if (low_robots.empty()) return {};
  for (const auto& r : p.received) candidates.insert(r.source);
  std::set<std::string> out;
  for (const auto& c : candidates) {
    if (c != robot_.id && !low_robots.count(c)) out.insert(c);
  }
  if (out.empty()) return {};
  out.insert(robot_.id);
  return out;
}

ExecutionStep IqExecutor::Step(double now_s, const Perception& p) {
  // The remembered bearings turn with the robot (its last command, the odometry of Alg. 4).
  if (last_step_s_ >= 0 && now_s > last_step_s_) {
    const double turned = last_command_.omega * (now_s - last_step_s_);
    for (auto& [who, l] : last_seen_) l.bearing = std::remainder(l.bearing - turned, 2 * M_PI);
  }
  last_step_s_ = now_s;
  TrackOwnSightings(now_s, p);
  provided_.clear();
  ExecutionStep out = Decide(now_s, p);
  out.provided = provided_;
  last_command_ = out.command;
  return out;
}

void IqExecutor::TrackOwnSightings(double now_s, const Perception& p) {
  if (agent_.state() != agent::CoalitionAgent::State::kExecuting || !agent_.coalition()) return;
  for (const auto& c : agent_.coalition()->constraints) {
    if (c.info.type != "F_R" || c.info.referents.size() < 2 || !c.info.referents[1].IsLocal() ||
        c.info.referents[0].IsLocal())
      continue;
    const std::string& who = c.info.referents[0].name;
    const auto* v = FindSensed(p.sensed, c);
    if (v && v->payload.size() >= 2) {
      last_seen_[who] = LastSeen{std::atan2(v->payload[1], v->payload[0]), now_s, -1.0};
    } else if (auto it = last_seen_.find(who); it != last_seen_.end() && it->second.lost_s < 0) {
      it->second.lost_s = now_s;
      it->second.left_view = std::abs(it->second.bearing) >= 0.8 * params_.fiducial.max_angle;
    }
  }
}

std::optional<Command> IqExecutor::LookBack(double now_s) const {
  if (params_.look_back_s <= 0) return std::nullopt;
  const LastSeen* latest = nullptr;
  for (const auto& [who, l] : last_seen_) {
    if (l.lost_s < 0 || !l.left_view || now_s - l.lost_s > params_.look_back_s) continue;
    if (!latest || l.lost_s > latest->lost_s) latest = &l;
  }
  // Turned back far enough: the teammate is in the middle of the view again, if it is there.
  if (!latest || std::abs(latest->bearing) < 0.25 * params_.fiducial.max_angle) return std::nullopt;
  const double w = 0.5 * params_.schemas.omega_max;
  return Command{0.0, std::clamp(2.0 * latest->bearing, -w, w)};
}

ExecutionStep IqExecutor::Decide(double now_s, const Perception& p) {
  ExecutionStep out;
  if (done_) {
    out.action = Alg7Action::kDone;
    return out;
  }
  if (!failure_.empty()) {
    out.action = Alg7Action::kFailed;
    return out;
  }
  if (reference_finished_) {
    done_ = true;
    agent_.Stop(now_s);
    out.action = Alg7Action::kDone;
    return out;
  }
  const auto state = agent_.state();
  if (state != agent::CoalitionAgent::State::kExecuting || !agent_.coalition()) {
    out.action = Alg7Action::kWaiting;
    low_since_s_ = -1.0;
    if (const auto back = LookBack(now_s)) out.command = *back;
    if (controller_->ActsWithoutCoalition()) {
      // An MS on the robot's own sensing (explore, monitor) runs while the coalition is searched
      // for, with what the coalition would provide missing; the sightings this robot provides
      // to teammates are kept (Alg. 3).
      const EvaluatedInputs none;
      out.command = MsCommand(now_s, p, none, &out.goal_distance);
      out.command = KeepProvidedViews(out.command, agent_, now_s, p, params_, commands_, rng_, nullptr);
    }
    // A search that ended without a coalition (idle), or a relaxation that found nothing among
    // the coalition's robots for twice as long, starts again among all robots (Alg. 6 anew).
    if (started_s_ >= 0) {
      if (idle_since_s_ < 0) idle_since_s_ = now_s;
      const bool idle = state == agent::CoalitionAgent::State::kIdle;
      const double limit = idle ? params_.restart_after_s : 2 * params_.restart_after_s;
      if (now_s - idle_since_s_ >= limit) {
        if (!idle) agent_.Stop(now_s);
        agent_.StartMs(task_.ms_class, required_, now_s, task_.task_id);
        idle_since_s_ = -1.0;
      }
    }
    return out;
  }
  idle_since_s_ = -1.0;
  const auto& coalition = *agent_.coalition();
  if (coalition.formed_at_s != formed_at_s_) {
    // No livelock: the same robots again after a relaxation, and the last time brought no
    // progress. After max_same_coalition of these in a row something must change.
    const bool progressed = formed_distance_ < 0 || best_distance_ < 0 ||
                            best_distance_ <= formed_distance_ - params_.progress_m;
    if (formed_at_s_ >= 0) {
      if (relaxed_since_formed_ && coalition.members == last_members_ && !progressed) {
        ++same_reforms_;
      } else {
        same_reforms_ = 0;
      }
    }
    last_members_ = coalition.members;
    relaxed_since_formed_ = false;
    formed_distance_ = best_distance_ = -1.0;
    if (same_reforms_ >= params_.max_same_coalition) {
      ++livelocks_;
      same_reforms_ = 0;
      std::set<std::string> others;
      for (const auto& r : p.received) others.insert(r.source);
      for (const auto& m : coalition.members) others.erase(m);
      std::string members;
      for (const auto& m : coalition.members) members += (members.empty() ? "" : ", ") + m;
      if (others.empty()) {
        failure_ = "relaxed to the same coalition {" + members + "} " +
                   std::to_string(params_.max_same_coalition) +
                   " times without progress, and no other robot to search among";
        agent_.Stop(now_s);
        out.action = Alg7Action::kFailed;
        return out;
      }
      // Search among the robots not in that coalition (Alg. 6 with its helpers excluded).
      others.insert(robot_.id);
      agent_.StartMs(task_.ms_class, required_, now_s, task_.task_id, others);
      formed_at_s_ = coalition.formed_at_s;
      out.action = Alg7Action::kWaiting;
      return out;
    }
    // A new coalition: remember the range of every helper this robot sees (its place ahead).
    formed_at_s_ = coalition.formed_at_s;
    formed_range_.clear();
    for (const auto& c : coalition.constraints) {
      if (c.info.type != "F_R" || c.info.referents.size() < 2 || !c.info.referents[1].IsLocal()) continue;
      const std::string& who = c.info.referents[0].name;
      if (!coalition.members.count(who)) continue;
      if (const auto* v = FindSensed(p.sensed, c); v && v->payload.size() >= 2) {
        formed_range_[who] = std::hypot(v->payload[0], v->payload[1]);
      }
    }
  }

  // Alg. 7, line 2: Alg. 3 on the coalition's sensor constraints.
  std::vector<ConstraintLink> links;
  // Only instances relating two entities constrain the configuration (Sec. 7.1.1: sensors
  // "with only 1 associated referent" introduce no constraint).
  std::vector<agent::SensorConstraint> constraints;
  for (const auto& c : coalition.constraints) {
    if (c.info.referents.size() >= 2) constraints.push_back(c);
  }
  for (const auto& c : constraints) links.push_back(LinkOf(c.info, robot_.id, entities_));
  out.activations = MaintainConstraints(robot_.id, links, {},
                                        [](const std::string&, const InformationInstance&) {
                                          return false;
                                        });

  // A sensor of this robot's own leaves that stopped yielding is a sensor failure (Alg. 7):
  // nothing is evaluated through the coalition until it is back or the constraints are relaxed.
  const bool leaves_present = OwnLeavesPresent(p);
  const EvaluatedInputs values = leaves_present ? EvaluateRequired(now_s) : EvaluatedInputs{};
  // The IQ measure of every constrained instance: local sightings from this robot's EPSs,
  // the rest through the coalition (Def. 4.1.1 over what the helpers send).
  for (const auto& c : constraints) {
    ConstraintQuality q;
    q.info = c.info;
    q.local_sensor = c.info.MentionsLocal();
    if (q.local_sensor) {
      const auto* v = FindSensed(p.sensed, c);
      if (v) {
        q.quality = v->quality;
        if (v->info.type == "F_R" && v->payload.size() >= 2) {
          q.target_local = Eigen::Vector2d(v->payload[0], v->payload[1]);
        }
      }
    } else {
      q.quality = 1.0;
      for (const auto& r : required_) q.quality = std::min(q.quality, RequiredQuality(r, values));
    }
    out.qualities.push_back(q);
  }
  for (const auto& r : required_) {
    ConstraintQuality q;
    q.info = r;
    q.quality = leaves_present ? RequiredQuality(r, values) : 0.0;
    q.derived = true;
    out.qualities.push_back(q);
  }

  const Alg7Decision d = DecideAlg7(out.qualities, params_.rho1, params_.rho2);
  out.action = d.action;
  if (d.action != Alg7Action::kRelax) low_since_s_ = -1.0;
  switch (d.action) {
    case Alg7Action::kRelax: {
      if (low_since_s_ < 0) low_since_s_ = now_s;
      const bool persisted = now_s - low_since_s_ >= params_.relax_persist_s;
      const bool settled = now_s - coalition.formed_at_s >= params_.grace_s;
      if (persisted && settled && now_s - last_relax_s_ >= params_.relax_cooldown_s) {
        last_relax_s_ = now_s;
        low_since_s_ = -1.0;
        ++relaxations_;
        out.relaxed = true;
        relaxed_since_formed_ = true;
        const auto alternatives = AlternativesTo(coalition, p);
        if (alternatives.empty()) {
          agent_.Relax(now_s);
        } else {
          // Alg. 7 "search alternative solutions": the coalition whose sighting is below rho2 is
          // excluded from consideration (Sec. 7.2.1, Fig. 7.11); Alg. 6 runs among the others.
          agent_.StartMs(task_.ms_class, required_, now_s, task_.task_id, alternatives);
        }
        out.command = LookBack(now_s).value_or(Command{});
        break;
      }
      if (const auto back = LookBack(now_s)) out.command = *back;
      // Not yet persistent: hold still (or look back towards a lost sighting); the MS is not executed on information below rho2. A
      // robot that drove on such a sighting until it relaxed (grace_s plus relax_persist_s)
      // turned away from every teammate, and then no search found anything: it saw nobody and
      // nobody saw it (Fig. 7.12's position 4 on a sighting of 0.01; Fig. 7.13's r3, whose
      // goto + avoid-obstacle beside the occluder turned it away from both robots). Missing
      // information gave no command before either; a missed frame does not come here (the node
      // holds a sighting for 0.4 s).
      break;
    }
    case Alg7Action::kImproveIq: {
      if (controller_->ImprovesItself()) {
        // The MS's command is Algorithm 4's own (the track MS): executed as it is.
        if (leaves_present) out.command = MsCommand(now_s, p, values, &out.goal_distance);
        break;
      }
      const auto& q = out.qualities[d.constraint];
      const auto samples = PrepareTargetSamples(params_.fiducial, *q.target_local,
                                                params_.target_radius, p.env_samples,
                                                params_.uncertainty_samples, rng_);
      const CommandChoice choice = ChooseCommand(params_.fiducial, *q.target_local, samples,
                                                 commands_, params_.predict_dt, params_.risk);
      out.command = choice.best;
      // Not at the cost of a sighting this robot provides to a teammate.
      const Command kept =
          KeepProvidedViews(choice.best, agent_, now_s, p, params_, commands_, rng_, &choice.qualities);
      out.kept_views = kept.v != out.command.v || kept.omega != out.command.omega;
      out.command = kept;
      // Keep the goal distance up to date for reports (the MS's command is not executed).
      if (leaves_present) MsCommand(now_s, p, values, &out.goal_distance);
      if (done_) {
        agent_.Stop(now_s);
        out.action = Alg7Action::kDone;
        out.command = Command{};
      }
      break;
    }
    case Alg7Action::kFailed:  // not a decision of DecideAlg7: the livelock check above gives it
      break;
    case Alg7Action::kExecuteMs:
    case Alg7Action::kRequestImprove:
    case Alg7Action::kWaiting:
    case Alg7Action::kDone:
      if (!leaves_present) break;
      out.command = MsCommand(now_s, p, values, &out.goal_distance);
      if (!failure_.empty()) {  // the MS gave up (find-entity's search time is over)
        agent_.Stop(now_s);
        out.action = Alg7Action::kFailed;
        out.command = Command{};
        break;
      }
      if (done_) {
        agent_.Stop(now_s);
        out.action = Alg7Action::kDone;
        break;
      }
      {
        // Neither a sighting this robot provides nor one its own coalition rests on is lost
        // to the MS's command (Alg. 3 over every coalition the robot is in).
        const Command kept = KeepProvidedViews(out.command, agent_, now_s, p, params_, commands_, rng_, nullptr,
                                               OwnCoalitionViews(agent_, p, params_, rng_));
        out.kept_views = kept.v != out.command.v || kept.omega != out.command.omega;
        out.command = kept;
      }
      break;
  }
  return out;
}

Command FormationHelper::Step(const std::string& helped, const std::optional<Pose2>& helped_in_local,
                              const std::vector<Eigen::Vector2d>& laser_points, double now_s) {
  if (helped.empty() || !helped_in_local) return last_ = Command{};
  Place& place = places_[helped];
  if (place.measured > 0 && now_s - place.last_s > kForgetAfterS) place = Place{};
  place.last_s = now_s;
  Pose2 pose = *helped_in_local;
  pose.theta = place.heading.Update(pose.theta, now_s, last_.omega);
  if (place.measured < kMeasureSteps) {
    const Pose2 self_in_helped = InversePose(pose);
    ++place.measured;
    place.offset += (Eigen::Vector2d(self_in_helped.x, self_in_helped.y) - place.offset) / place.measured;
    return last_ = Command{};
  }
  Eigen::Vector2d offset = place.offset;
  const double range = offset.norm();
  if (range > 1e-6 && range < min_range_) offset *= min_range_ / range;
  return last_ = MaintainFormation(pose, offset, laser_points, params_);
}

}  // namespace iq::exec

#pragma once
/// @file
/// The measures of the dynamic monitoring task (Zhang 2012, Fig. 7.2), from ground truth and what
/// the robots reported: the sensing graph ("two robots are connected if one of them is in the
/// other's sensor FOV", footnote 3) and whether it is connected, and per target when its global
/// position was first provided and how far the provided positions were from the truth. Also the
/// picture of Fig. 7.2(b): robots, network edges, targets, and the information sent between the
/// robots. Only standard headers, nlohmann::json and report_scene.hpp / tracking_metrics.hpp here.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "report_scene.hpp"
#include "tracking_metrics.hpp"

namespace iq::node {

/// A directed sensing edge: `from` has `to` in the view (range, angle, line of sight) of one of
/// its fiducial cameras.
struct SensingEdge {
  std::string from, to;
  bool operator==(const SensingEdge& o) const { return from == o.from && to == o.to; }
};

/// Every sensing edge among `robots` (poses at one time): j is in view of robot i when its centre
/// is within range and field of view of one of i's `cameras` with no occluder on the line of
/// sight (InTrack). O(n^2 cameras occluders).
std::vector<SensingEdge> SensingEdges(const std::map<std::string, TimedPose>& robots,
                                      const std::map<std::string, std::vector<SceneCamera>>& cameras,
                                      const std::vector<SceneBody>& occluders);

/// Whether the graph on `nodes` with `edges` taken undirected is connected (one node: yes; none: no).
bool Connected(const std::vector<std::string>& nodes, const std::vector<SensingEdge>& edges);

/// A global position a robot reported for a target (the monitor MS's F_G(target)).
struct ProvidedSample {
  double t{0};
  std::string robot, task, target;
  double x{0}, y{0}, quality{0};
};

struct TargetMonitoring {
  std::string target;
  double moving_since_s{-1};    ///< when the target first moved (it enters the arena), -1: never
  double first_provided_s{-1};  ///< -1: never provided
  double mean_error_m{-1}, max_error_m{-1};
  double median_error_m{-1};  ///< of the samples; robust to a few wild provisions
  int samples{0};
  /// Each provided sample (time, its error against the ground truth at the nearest time, and the
  /// provided x, y), in time order.
  struct Error {
    double t, error_m, x, y;
    bool operator<(const Error& o) const { return t < o.t; }
  };
  std::vector<Error> errors;
  /// Of the time from the first provision to the end, the fraction with a provision at most 1 s old.
  double provided_fraction{0};
  std::vector<std::string> providers;  ///< robots whose monitor task provided it
};

struct MonitoringMetrics {
  double connected_fraction{0};
  int graph_samples{0};
  std::vector<TargetMonitoring> targets;
  std::vector<std::pair<double, bool>> connected;  ///< per sample time
};

/// The measures: the sensing graph every `period_s` over the robots' common time span (each
/// robot's pose nearest in time), and per target the provided samples against its ground truth
/// at the nearest time.
MonitoringMetrics ComputeMonitoring(const std::map<std::string, std::vector<TimedPose>>& robots,
                                    const std::map<std::string, std::vector<SceneCamera>>& cameras,
                                    const std::vector<SceneBody>& occluders,
                                    const std::map<std::string, std::vector<TimedPose>>& targets,
                                    const std::vector<ProvidedSample>& provided, double period_s = 0.5);

/// The error of each target's provided global position over time (issue 13, Fig. 7.2): one line
/// per target, time on x, metres on y (clipped at `clip_m`, the clipped points drawn at the top
/// edge); the moment each target started moving marked. Throws when the PNG cannot be written.
void DrawMonitoringErrors(const std::string& png_path, const std::vector<TargetMonitoring>& targets, double t_end,
                          double clip_m = 5.0);

/// One information instance sent from one robot to another (an IQ_INFO message answering the
/// other's request), for the picture.
struct InfoFlow {
  double t{0};
  std::string from, to, info;
};

/// Fig. 7.2(b) at time `at_s` (the caller chooses which flows to show): the scene's walls and obstacles, every robot (its id and its
/// cameras' views faint), the sensing edges (thin red arrows from the sensing robot), the targets
/// (black squares) with the position last provided for each (a cross), and the information sent
/// in [at_s - window_s, at_s] (wide blue arrows labelled with the instance). Writes a PNG.
/// Returns what it drew (edges, flows) as JSON.
nlohmann::json DrawMonitoring(const std::string& png_path, double at_s,
                              const std::map<std::string, std::vector<TimedPose>>& robots,
                              const std::map<std::string, std::vector<SceneCamera>>& cameras,
                              const std::vector<SceneBody>& bodies,
                              const std::map<std::string, std::vector<TimedPose>>& targets,
                              const std::vector<ProvidedSample>& provided, const std::vector<InfoFlow>& flows,
                              double window_s = 1.0);

/// The pose of `v` nearest to `t` (v in time order, not empty).
const TimedPose& NearestInTime(const std::vector<TimedPose>& v, double t);

}  // namespace iq::node

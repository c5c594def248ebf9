#pragma once
/// @file
/// The report of a scenario run, rebuilt from its LCM log alone: ground truth (SIM_GROUND_TRUTH),
/// task status with the coalitions formed (IQ_TASK_STATUS), heartbeats with message counters
/// (IQ_HEARTBEAT). Used by iq_run after a run and by iq_replay.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "iq/net/auth.hpp"

namespace iq::node {

/// Reads `log_path` and writes DIR/report.json, DIR/trajectories.png and DIR/timeline.png.
/// `expected` (may be null) lists the scenario's tasks so that tasks that never reported count as
/// failed. `scenario_path` (may be empty: the log does not carry the world's geometry) is the
/// scenario YAML of the run, or its world YAML: trajectories.png then draws the walls and
/// obstacles, each robot's body and its fiducial camera's view from the robot config (a world
/// alone: from the world's camera). report["trajectories_png"] gives the picture's frame:
/// pixel (u, v) of map point (x, y) is (origin_px[0] + x * px_per_m, origin_px[1] - y * px_per_m).
/// Returns the report. Throws std::runtime_error if the log cannot be read, and SceneError
/// (a std::runtime_error naming the file) if the scenario or its world or robot configs do not
/// parse; then nothing is written.
///
/// Authenticated messages: every event on a robot or auction channel (all but SIM_GROUND_TRUTH)
/// is opened as a receiver would at the logger's receive time. With `auth_key`, only envelopes
/// that verify, fresh within `auth_window_s` of that time and not replayed count; the rest are
/// left out of the report (a forged DONE does not end a task) and counted in report["auth"].
/// Without, envelopes are unwrapped unverified and bare messages read as before.
nlohmann::json BuildReport(const std::string& log_path, const std::string& out_dir,
                           const nlohmann::json* expected = nullptr, const std::string& scenario_path = "",
                           const std::optional<net::AuthKey>& auth_key = std::nullopt, double auth_window_s = 30.0);

}  // namespace iq::node

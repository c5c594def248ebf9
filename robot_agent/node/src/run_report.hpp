#pragma once
/// @file
/// The report of a scenario run, rebuilt from its LCM log alone: ground truth (SIM_GROUND_TRUTH),
/// task status with the coalitions formed (IQ_TASK_STATUS), heartbeats with message counters
/// (IQ_HEARTBEAT). Used by iq_run after a run and by iq_replay.

#include <nlohmann/json.hpp>
#include <string>

namespace iq::node {

/// Reads `log_path` and writes DIR/report.json, DIR/trajectories.png and DIR/timeline.png.
/// `expected` (may be null) lists the scenario's tasks so that tasks that never reported count as
/// failed. Returns the report. Throws std::runtime_error if the log cannot be read.
nlohmann::json BuildReport(const std::string& log_path, const std::string& out_dir,
                           const nlohmann::json* expected = nullptr);

}  // namespace iq::node

#pragma once

// Ground truth on LCM (channel SIM_GROUND_TRUTH, type iq_lcm::ground_truth_t). Private to
// sim_ode; LCM headers stay in ground_truth_lcm.cpp.

#include <memory>
#include <string>
#include <vector>

#include "iq/sim/physics.h"

namespace iq::sim {

/// Publishes iq_lcm::ground_truth_t messages.
class GroundTruthLcm {
 public:
  /// Opens LCM at `url`. good() tells whether that worked.
  GroundTruthLcm(const std::string& url, std::string channel);
  ~GroundTruthLcm();
  bool good() const;
  /// Publishes all bodies at simulated time `time` (seconds).
  void Publish(const std::string& world, double time, const std::vector<BodyState>& bodies);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string channel_;
};

}  // namespace iq::sim

#pragma once
/// @file
/// What the agent-layer tests share: the navigation types, a robot with a fiducial camera (and a
/// GPS), and the malformed info_instance_t messages a transport must drop and count.

#include <cmath>
#include <string>
#include <vector>

#include "iq/core/config.hpp"
#include "iq/core/information.hpp"
#include "iq/core/schema.hpp"
#include "iq_lcm/info_instance_t.hpp"

namespace iq::agent::test {

inline TypeRegistry NavTypes() {
  TypeRegistry t;
  t.Add({"F_G", 1});
  t.Add({"F_R", 2});
  return t;
}

/// A robot whose fiducial yields F_R(X, local), with a GPS when `gps`, and Table 3.1's rules.
inline RobotCapabilities Robot(const std::string& id, bool gps) {
  RobotCapabilities r;
  r.id = id;
  r.sensors.push_back(SensorSpec{"fiducial", {ParseInstance("F_R(X, local)")}, std::nullopt});
  if (gps) r.sensors.push_back(SensorSpec{"gps", {ParseInstance("F_G(local)")}, std::nullopt});
  r.rules = LoadRulesFile(std::string(IQ_SOURCE_DIR) + "/config/rules/table3_1.rules", NavTypes());
  return r;
}

/// Three decodable but invalid info messages, one per drop reason: an unknown type, a NaN
/// quality and the wrong arity (in that order).
inline std::vector<iq_lcm::info_instance_t> InvalidInfoMessages() {
  iq_lcm::info_instance_t bad{};  // every number zero: the generated type leaves them unset
  bad.source_robot = "evil";
  bad.type_label = "F_NOPE";
  iq_lcm::info_instance_t nan = bad;
  nan.type_label = "F_G";
  iq_lcm::referent_t ref{};
  ref.instantiated = true;
  ref.name = "r9";
  nan.referents = {ref};
  nan.num_referents = 1;
  nan.quality = std::nan("");
  iq_lcm::info_instance_t arity = nan;
  arity.quality = 0.5;
  arity.type_label = "F_R";
  return {bad, nan, arity};
}

}  // namespace iq::agent::test

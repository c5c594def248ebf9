#pragma once
/// @file
/// Small helpers shared by the parts of CoalitionAgent (private header of iq_agent).

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace iq::agent::detail {

constexpr double kNever = std::numeric_limits<double>::infinity();

inline int64_t Micros(double s) { return static_cast<int64_t>(std::llround(s * 1e6)); }

/// One line on stderr, "[robot] text", when IQ_AGENT_DEBUG is set.
inline void Debug(const std::string& robot_id, const std::string& s) {
  static const bool on = std::getenv("IQ_AGENT_DEBUG") != nullptr;
  if (on) std::fprintf(stderr, "[%s] %s\n", robot_id.c_str(), s.c_str());
}

}  // namespace iq::agent::detail

#include "iq/alloc/memory.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace iq::alloc {
namespace {

/// A number read from the first line of `path`, or -1 ("max", missing, unreadable).
double ReadNumber(const char* path) {
  std::ifstream in(path);
  std::string s;
  if (!(in >> s) || s == "max") return -1.0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end != s.c_str() ? v : -1.0;
}

}  // namespace

std::size_t DefaultMemoryBudget() {
  if (const char* env = std::getenv("IQ_ALLOC_MEMORY_BUDGET_MIB")) {
    char* end = nullptr;
    const double mib = std::strtod(env, &end);
    if (end != env && mib > 0.0) return static_cast<std::size_t>(mib * 1024.0 * 1024.0);
  }
  double available = -1.0;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kb = 0.0;
  std::string unit;
  while (meminfo >> key >> kb >> unit) {
    if (key == "MemAvailable:") {
      available = kb * 1024.0;
      break;
    }
  }
  const double limit = ReadNumber("/sys/fs/cgroup/memory.max");
  const double current = ReadNumber("/sys/fs/cgroup/memory.current");
  if (limit > 0.0 && current >= 0.0) {
    const double free = std::max(0.0, limit - current);
    available = available < 0.0 ? free : std::min(available, free);
  }
  if (available < 0.0) available = 4.0 * 1024.0 * 1024.0 * 1024.0;  // unknown: assume 4 GiB
  return static_cast<std::size_t>(0.8 * available);
}

std::size_t ResolveMemoryBudget(std::size_t budget) { return budget != 0 ? budget : DefaultMemoryBudget(); }

std::string FormatBytes(double bytes) {
  char buf[64];
  if (bytes >= 1024.0 * 1024.0 * 1024.0) {
    std::snprintf(buf, sizeof buf, "%.2f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  } else if (bytes >= 1024.0 * 1024.0) {
    std::snprintf(buf, sizeof buf, "%.1f MiB", bytes / (1024.0 * 1024.0));
  } else if (bytes >= 1024.0) {
    std::snprintf(buf, sizeof buf, "%.1f KiB", bytes / 1024.0);
  } else {
    std::snprintf(buf, sizeof buf, "%.0f B", bytes);
  }
  return buf;
}

void CheckMemory(double estimated_bytes, std::size_t budget, const std::string& what) {
  const std::size_t b = ResolveMemoryBudget(budget);
  if (estimated_bytes > static_cast<double>(b)) {
    throw MemoryLimitError(what + " needs an estimated " + FormatBytes(estimated_bytes) +
                           ", more than the memory budget of " + FormatBytes(static_cast<double>(b)));
  }
}

}  // namespace iq::alloc

#include "iq/net/faults.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace iq::net {

void NetFaults::Validate() const {
  auto probability = [](const char* name, double p) {
    if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument(std::string(name) + " must be in [0, 1] (got " + std::to_string(p) + ")");
  };
  probability("loss", loss);
  probability("duplicate", duplicate);
  probability("reorder", reorder);
  if (!(std::isfinite(delay_mean_ms) && delay_mean_ms >= 0.0))
    throw std::invalid_argument("delay_ms mean must be >= 0 (got " + std::to_string(delay_mean_ms) + ")");
  if (!(std::isfinite(delay_sd_ms) && delay_sd_ms >= 0.0))
    throw std::invalid_argument("delay_ms sd must be >= 0 (got " + std::to_string(delay_sd_ms) + ")");
}

FaultyLink::FaultyLink(NetFaults faults) : faults_(faults), rng_(faults.seed) { faults_.Validate(); }

double FaultyLink::DelayS() {
  double ms = faults_.delay_mean_ms;
  if (faults_.delay_sd_ms > 0) ms = std::normal_distribution<double>(faults_.delay_mean_ms, faults_.delay_sd_ms)(rng_);
  return std::max(0.0, ms) / 1000.0;
}

void FaultyLink::Arrive(const std::string& channel, const uint8_t* data, size_t size, double now_s) {
  ++counts_.arrived;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Every draw is made whatever the outcome, so one probability does not shift the others' stream.
  const bool lost = u(rng_) < faults_.loss;
  const bool twice = u(rng_) < faults_.duplicate;
  const bool held = u(rng_) < faults_.reorder;
  const double delay = DelayS(), delay2 = DelayS();
  if (lost) {
    ++counts_.lost;
    return;
  }
  Datagram d{channel, std::vector<uint8_t>(data, data + size)};
  const double hold = held ? faults_.ReorderHoldMs() / 1000.0 : 0.0;
  if (held) ++counts_.reordered;
  if (twice) {
    ++counts_.duplicated;
    queue_.push(Queued{now_s + delay2, seq_++, d});
  }
  queue_.push(Queued{now_s + delay + hold, seq_++, std::move(d)});
}

std::vector<FaultyLink::Datagram> FaultyLink::TakeDue(double now_s) {
  std::vector<Datagram> out;
  while (!queue_.empty() && queue_.top().due_s <= now_s) {
    out.push_back(queue_.top().d);
    queue_.pop();
    ++counts_.delivered;
  }
  return out;
}

}  // namespace iq::net

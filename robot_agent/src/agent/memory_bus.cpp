#include "iq/agent/memory_bus.hpp"

#include <algorithm>
#include <stdexcept>

namespace iq::agent {

MemoryBus::MemoryBus() : MemoryBus(Options{}) {}

MemoryBus::MemoryBus(Options options) : options_(options), rng_(options.seed) {
  if (!(options_.latency_s >= 0.0)) throw std::invalid_argument("MemoryBus: negative latency");
  if (!(options_.loss >= 0.0 && options_.loss <= 1.0)) throw std::invalid_argument("MemoryBus: loss outside [0, 1]");
}

int MemoryBus::Attach(std::string name, Receiver receiver) {
  endpoints_.push_back(Endpoint{std::move(name), std::move(receiver), true});
  return static_cast<int>(endpoints_.size()) - 1;
}

void MemoryBus::SetConnected(int endpoint, bool connected) { endpoints_.at(endpoint).connected = connected; }
bool MemoryBus::connected(int endpoint) const { return endpoints_.at(endpoint).connected; }
void MemoryBus::Detach(int endpoint) {
  endpoints_.at(endpoint).connected = false;
  endpoints_.at(endpoint).receiver = nullptr;
}
const std::string& MemoryBus::name(int endpoint) const { return endpoints_.at(endpoint).name; }

void MemoryBus::Publish(int from, const std::string& channel, std::vector<uint8_t> bytes) {
  queue_.emplace(std::make_pair(now_s_ + options_.latency_s, next_seq_++), Queued{from, channel, std::move(bytes)});
  ++published_;
}

void MemoryBus::SetTime(double now_s) { now_s_ = std::max(now_s_, now_s); }

int MemoryBus::Deliver(double now_s) {
  SetTime(now_s);
  const uint64_t published_before = next_seq_;
  int n = 0;
  while (!queue_.empty()) {
    auto it = queue_.begin();
    // What is published during this delivery has a later sequence and a due time >= now: it
    // sorts after everything that is due now, so stopping at it leaves nothing due behind.
    if (it->first.first > now_s_ || it->first.second >= published_before) break;
    Queued m = std::move(it->second);
    queue_.erase(it);
    // Endpoints attached while delivering get nothing of this message.
    const size_t count = endpoints_.size();
    for (size_t i = 0; i < count; ++i) {
      if (!endpoints_[i].connected || !endpoints_[i].receiver) continue;
      if (!options_.loopback && static_cast<int>(i) == m.from) continue;
      if (options_.loss > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < options_.loss) {
        ++lost_;
        continue;
      }
      ++delivered_;
      ++n;
      endpoints_[i].receiver(m.channel, m.bytes, now_s_);
    }
  }
  return n;
}

BusTransport::BusTransport(MemoryBus& bus, std::string self_id, TypeRegistry types)
    : bus_(bus), codec_(self_id, std::move(types)) {
  endpoint_ = bus_.Attach(std::move(self_id), [this](const std::string& channel, const std::vector<uint8_t>& bytes,
                                                     double now_s) {
    if (link_) {
      link_->Arrive(channel, bytes.data(), bytes.size(), now_s);
      Poll(now_s);
      return;
    }
    codec_.Dispatch(channel, bytes.data(), bytes.size(), now_s);
  });
}

void BusTransport::SetFaults(const net::NetFaults& faults) {
  link_ = faults.active() ? std::make_unique<net::FaultyLink>(faults) : nullptr;
}

void BusTransport::Poll(double now_s) {
  if (!link_) return;
  for (const auto& d : link_->TakeDue(now_s)) codec_.Dispatch(d.channel, d.bytes.data(), d.bytes.size(), now_s);
}

BusTransport::~BusTransport() { bus_.Detach(endpoint_); }

void BusTransport::SetAuth(const net::Authenticator::Options& options, int64_t epoch_ns) {
  MemoryBus* bus = &bus_;
  codec_.SetAuth(options, [bus, epoch_ns] { return epoch_ns + static_cast<int64_t>(bus->now() * 1e9); });
}

void BusTransport::Publish(WireMessage w) {
  bus_.Publish(endpoint_, w.channel, codec_.Seal(w));
  ++sent_;
}

}  // namespace iq::agent

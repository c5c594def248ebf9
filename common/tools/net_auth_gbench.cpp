// net_auth_gbench: Google Benchmark timings of the authenticated envelope (iq/net/auth.hpp):
// sealing (AuthSender::Seal), opening and verifying (AuthReceiver::Open), and both, for payloads
// of the sizes the robots send (a heartbeat ~120 B, an information instance ~300 B, a set-up with
// its solution trees ~2 KB). docs/results/reliability.md, "Authenticated messages", reports them.
//
//   build/bin/net_auth_gbench [--benchmark_filter=...]   (every Google Benchmark option; --help)
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "iq/net/auth.hpp"

namespace {

iq::net::AuthKey TeamKey() {
  iq::net::AuthKey k;
  for (std::size_t i = 0; i < k.bytes.size(); ++i) k.bytes[i] = static_cast<uint8_t>(i * 7 + 3);
  return k;
}

std::vector<uint8_t> Payload(std::size_t n) {
  std::vector<uint8_t> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<uint8_t>(i * 31);
  return p;
}

// Wall-clock-like nanoseconds, advanced by 1 ms a message so every envelope is fresh.
constexpr int64_t kT0Ns = 1'800'000'000'000'000'000;

void BM_Seal(benchmark::State& state) {
  iq::net::AuthSender sender(TeamKey(), "r1");
  const auto payload = Payload(static_cast<std::size_t>(state.range(0)));
  int64_t t = kT0Ns;
  for (auto _ : state) {
    auto env = sender.Seal("IQ_INFO", payload.data(), payload.size(), t += 1'000'000);
    benchmark::DoNotOptimize(env.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * state.range(0));
}

void BM_Open(benchmark::State& state) {
  iq::net::AuthSender sender(TeamKey(), "r1");
  const auto payload = Payload(static_cast<std::size_t>(state.range(0)));
  // Sealed beforehand, in order: the receiver sees a rising counter as on the bus.
  std::vector<std::vector<uint8_t>> sealed;
  int64_t t = kT0Ns;
  for (int i = 0; i < 4096; ++i) sealed.push_back(sender.Seal("IQ_INFO", payload.data(), payload.size(), t += 1'000'000));
  std::size_t i = 0;
  iq::net::AuthReceiver::Options o;
  o.key = TeamKey();
  auto receiver = std::make_unique<iq::net::AuthReceiver>(o);
  for (auto _ : state) {
    if (i == sealed.size()) {  // start again with a fresh receiver, outside the timing
      state.PauseTiming();
      receiver = std::make_unique<iq::net::AuthReceiver>(o);
      i = 0;
      state.ResumeTiming();
    }
    const auto& env = sealed[i];
    const auto opened = receiver->Open("IQ_INFO", env.data(), env.size(), (kT0Ns + static_cast<int64_t>(i + 1) * 1'000'000) / 1000);
    if (!opened.ok) state.SkipWithError(opened.reason);
    benchmark::DoNotOptimize(opened.payload);
    ++i;
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * state.range(0));
}

void BM_RejectForged(benchmark::State& state) {
  iq::net::AuthKey wrong = TeamKey();
  wrong.bytes[0] ^= 1;
  iq::net::AuthSender attacker(wrong, "r1");
  const auto payload = Payload(static_cast<std::size_t>(state.range(0)));
  const auto env = attacker.Seal("IQ_SETUP", payload.data(), payload.size(), kT0Ns);
  iq::net::AuthReceiver::Options o;
  o.key = TeamKey();
  iq::net::AuthReceiver receiver(o);
  for (auto _ : state) {
    const auto opened = receiver.Open("IQ_SETUP", env.data(), env.size(), kT0Ns / 1000);
    if (opened.ok) state.SkipWithError("a forged envelope was accepted");
    benchmark::DoNotOptimize(opened.reason);
  }
}

}  // namespace

BENCHMARK(BM_Seal)->Arg(120)->Arg(300)->Arg(2048);
BENCHMARK(BM_Open)->Arg(120)->Arg(300)->Arg(2048);
BENCHMARK(BM_RejectForged)->Arg(300);
BENCHMARK_MAIN();

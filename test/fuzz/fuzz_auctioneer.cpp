/// @file
/// libFuzzer target for what the auctioneer receives (IQ_BID, IQ_TASK_STATUS or IQ_HEARTBEAT,
/// chosen at compile time), through Auctioneer::HandleBid / HandleStatus / HandleHeartbeat as the
/// `auctioneer` process calls them: the Fig. 7.1 tasks are announced, a robot has bid (for
/// IQ_TASK_STATUS and IQ_HEARTBEAT the round has closed and r2 leads task t_r1; for IQ_HEARTBEAT
/// r2's and r4's first heartbeats were heard, so a larger incarnation is a restart), the fuzzed
/// bytes arrive, and the auctioneer goes on through rounds, re-announcements and IMS.
///
/// Fails on: anything thrown, a sanitizer report, the message not counted once as received, more
/// than one drop for it, or drop counts by reason that do not add up.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_auction.hpp"
#include "fuzz_support.hpp"

using iq::fuzz::Check;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  iq::fuzz::QuietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  iq::fuzz::RecordingOutput out;
  iq::auction::Auctioneer a(iq::fuzz::Fig71Tasks(), iq::fuzz::FuzzAuctionOptions(), out, 0.0);
  a.Step(0.0);
  Check(out.announces.size() == 3, "the Fig. 7.1 tasks were not announced");
  const auto bid = iq::fuzz::Encode(iq::fuzz::CoalitionBid(out.announces[0], "r2", {"r2", "r4"}, 6.0, 0.8));
  a.HandleBid(bid.data(), bid.size(), 0.2);
#if defined(IQ_FUZZ_STATUS) || defined(IQ_FUZZ_HEARTBEAT)
  a.Step(1.1);  // the round closes: r2 leads t_r1
#endif
#if defined(IQ_FUZZ_HEARTBEAT)
  for (const char* robot : {"r2", "r4"}) {
    iq_lcm::heartbeat_t hb{};
    hb.robot = robot;
    hb.incarnation = 5;
    a.OnHeartbeat(hb, 1.2);
  }
#endif
  const auto received0 = a.received();
  const auto dropped0 = a.dropped().total();
#if defined(IQ_FUZZ_BID)
  a.HandleBid(data, size, 0.5);
#elif defined(IQ_FUZZ_STATUS)
  a.HandleStatus(data, size, 1.5);
#elif defined(IQ_FUZZ_HEARTBEAT)
  a.HandleHeartbeat(data, size, 1.5);
#else
#error "define IQ_FUZZ_BID, IQ_FUZZ_STATUS or IQ_FUZZ_HEARTBEAT"
#endif
  Check(a.received() == received0 + 1, "a message not counted once as received");
  Check(a.dropped().total() - dropped0 <= 1, "one message dropped more than once");
  std::int64_t by_reason = 0;
  for (const auto& [why, n] : a.dropped().by_reason()) {
    Check(!why.empty() && n > 0, "an empty drop reason or count");
    by_reason += n;
  }
  Check(by_reason == a.dropped().total(), "drop counts by reason do not add up");
  // Rounds close and open again, tasks nobody won are re-announced, IMS may start.
  for (double t = 1.2; t < 8.0; t += 0.5) a.Step(t);
  (void)a.Summary(8.0).dump();
  return 0;
}

/// @file
/// libFuzzer target for what a robot's AuctionClient receives (IQ_TASK_ANNOUNCE, IQ_TASK_ASSIGN,
/// IQ_TASK_STATUS or IQ_IMS_PLAN, chosen at compile time), through AuctionClient::Deliver, the
/// same handler its LCM subscription calls. The client has heard the Fig. 7.1 announcements and
/// won t_r1 with r4 before the fuzzed bytes arrive; it reacts as the bidder does (bids for what is
/// announced, reports on what it is assigned).
///
/// Fails on: anything thrown, a sanitizer report, the message not counted once as received, more
/// than one drop for it, drop counts by reason that do not add up, or a delivered message that
/// breaks what validation promises.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_auction.hpp"
#include "fuzz_support.hpp"
#include "iq/auction/auction_client.hpp"

using iq::fuzz::Check;

#if defined(IQ_FUZZ_ANNOUNCE)
#define IQ_FUZZ_CHANNEL iq::auction::kAnnounceChannel
#elif defined(IQ_FUZZ_ASSIGN)
#define IQ_FUZZ_CHANNEL iq::auction::kAssignChannel
#elif defined(IQ_FUZZ_STATUS)
#define IQ_FUZZ_CHANNEL iq::auction::kStatusChannel
#elif defined(IQ_FUZZ_PLAN)
#define IQ_FUZZ_CHANNEL iq::auction::kImsPlanChannel
#else
#error "define IQ_FUZZ_ANNOUNCE, IQ_FUZZ_ASSIGN, IQ_FUZZ_STATUS or IQ_FUZZ_PLAN"
#endif

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  iq::fuzz::QuietLogs();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  iq::auction::AuctionClient::Options o;
  o.robot_id = "r1";
  o.success = iq::auction::SuccessModel::Standard();
  o.clock_us = [] { return std::int64_t{0}; };
  int sent = 0;
  o.publish = [&](const std::string&, const std::vector<std::uint8_t>&) { ++sent; };
  iq::auction::AuctionClient client("", o);
  client.OnAnnounce([&](const iq::auction::Announcement& a) {
    Check(!a.task_id.empty() && std::isfinite(a.reward) && a.reward > 0, "announcement delivered with a bad task");
    for (const auto& m : a.missing)
      Check(!m.ims_class.empty() && !m.information.empty(), "announcement delivered with a bad missing entry");
    if (a.phase == iq::auction::Phase::kIms) client.RequestInformation(a, {{"find-entity", "F_R(r1,r4)"}});
    else client.Bid(a, {"r4"}, 5.0, 0.7);
  });
  client.OnAssign([&](const iq::auction::Assignment& a) {
    Check(a.winner.empty() ? a.members.empty() : true, "assignment delivered with members but no winner");
    if (a.i_lead) client.ReportStatus(a.task_id, iq_lcm::task_status_t::STARTED, 1.0);
  });
  client.OnPlan([&](const iq::auction::ImsPlan& p) {
    for (const auto& s : p.steps) Check(!s.step_id.empty(), "plan delivered with an empty step id");
  });

  // What the client heard before: the Fig. 7.1 announcements and its win of t_r1.
  iq::fuzz::RecordingOutput out;
  iq::auction::Auctioneer auctioneer(iq::fuzz::Fig71Tasks(), iq::fuzz::FuzzAuctionOptions(), out, 0.0);
  auctioneer.Step(0.0);
  const auto bid = iq::fuzz::Encode(iq::fuzz::CoalitionBid(out.announces[0], "r1", {"r1", "r4"}, 6.0, 0.8));
  auctioneer.HandleBid(bid.data(), bid.size(), 0.2);
  auctioneer.Step(1.1);
  for (const auto& [channel, bytes] : out.sent) client.Deliver(channel, bytes.data(), bytes.size());
  Check(client.busy(), "the client did not win t_r1");
  Check(client.dropped().total() == 0, "the auctioneer's own messages were dropped");

  const auto received0 = client.received();
  client.Deliver(IQ_FUZZ_CHANNEL, data, size);
  Check(client.received() == received0 + 1, "a message not counted once as received");
  Check(client.dropped().total() <= 1, "one message dropped more than once");
  std::int64_t by_reason = 0;
  for (const auto& [why, n] : client.dropped().by_reason()) {
    Check(!why.empty() && n > 0, "an empty drop reason or count");
    by_reason += n;
  }
  Check(by_reason == client.dropped().total(), "drop counts by reason do not add up");
  return 0;
}

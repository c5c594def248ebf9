/// @file
/// libFuzzer target for one channel of the agents' wire (IQ_INFO, IQ_REQUEST, IQ_SETUP,
/// IQ_HEARTBEAT; the channel is chosen at compile time): the fuzzed bytes are what LCM would
/// deliver, given to WireCodec::Dispatch as LcmTransport gives them, and what passes validation
/// goes on to a real CoalitionAgent that is searching for a coalition, which then steps.
///
/// Fails on: anything thrown out of the codec or the agent, a sanitizer report, a message counted
/// other than once as received, a dropped message that also reached the agent, drop counts by
/// reason that do not add up, or a delivered message that breaks what validation promises.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/wire_codec.hpp"
#include "iq/core/rule_parser.hpp"

#ifndef IQ_FUZZ_CHANNEL
#error "define IQ_FUZZ_CHANNEL (kInfoChannel, kRequestChannel, kSetupChannel or kHeartbeatChannel)"
#endif

namespace {

using iq::fuzz::Check;
using namespace iq;
using namespace iq::agent;

TypeRegistry NavTypes() {
  TypeRegistry t;
  t.Add({"F_G", 1});
  t.Add({"F_R", 2});
  return t;
}

const RobotCapabilities& Robot() {
  static const RobotCapabilities r = [] {
    RobotCapabilities c;
    c.id = "r1";
    c.sensors.push_back(SensorSpec{"fiducial", {ParseInstance("F_R(X, local)")}, std::nullopt});
    c.rules = LoadRulesFile(std::string(IQ_CONFIG_DIR) + "/rules/table3_1.rules", NavTypes());
    return c;
  }();
  return r;
}

/// Sends go nowhere (counted).
struct NullTransport : Transport {
  int sent{0};
  void Send(const InfoMessage&) override { ++sent; }
  void Send(const RequestMessage&) override { ++sent; }
  void Send(const SetupMessage&) override { ++sent; }
  void Send(const HeartbeatMessage&) override { ++sent; }
};

bool Arity(const TypeRegistry& types, const InformationInstance& x) {
  const auto t = types.Find(x.type);
  return t && static_cast<int>(x.referents.size()) == t->arity;
}

/// Checks what validation promises, then hands the message to the agent.
struct CheckingSink : MessageSink {
  explicit CheckingSink(MessageSink& next) : next(next) {}
  MessageSink& next;
  TypeRegistry types{NavTypes()};
  int delivered{0};
  void OnInfo(const InfoMessage& m, double now) override {
    ++delivered;
    Check(Arity(types, m.info) && m.info.FullyInstantiated(), "info delivered with a bad instance");
    Check(std::isfinite(m.quality) && m.quality >= 0 && m.quality <= 1, "info delivered with a bad quality");
    Check(std::isfinite(m.cost) && m.cost >= 0, "info delivered with a bad cost");
    for (double v : m.payload) Check(std::isfinite(v), "info delivered with a non-finite payload");
    Check(!m.source.empty() && m.source != "r1", "info delivered from no one or from itself");
    next.OnInfo(m, now);
  }
  void OnRequest(const RequestMessage& m, double now) override {
    ++delivered;
    Check(Arity(types, m.info), "request delivered with a bad instance");
    Check(std::isfinite(m.expiry_s) && m.expiry_s > 0 && m.expiry_s <= 3600, "request delivered with a bad expiry");
    Check(!m.requester.empty() && m.requester != "r1", "request delivered from no one or from itself");
    next.OnRequest(m, now);
  }
  void OnSetup(const SetupMessage& m, double now) override {
    ++delivered;
    Check(!m.sender.empty() && m.sender != "r1" && std::isfinite(m.quality), "set-up delivered with a bad header");
    for (const auto& x : m.items) Check(Arity(types, x), "set-up delivered with a bad item");
    for (const auto& t : m.solution) {
      for (size_t i = 0; i < t.nodes.size(); ++i)
        for (int c : t.nodes[i].children)
          Check(c > static_cast<int>(i) && c < static_cast<int>(t.nodes.size()), "set-up delivered with a bad tree");
    }
    next.OnSetup(m, now);
  }
  void OnHeartbeat(const HeartbeatMessage& m, double now) override {
    ++delivered;
    Check(!m.robot.empty() && m.robot != "r1" && std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.yaw),
          "heartbeat delivered with a bad header");
    next.OnHeartbeat(m, now);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  NullTransport transport;
  AgentConfig config;
  config.robot_id = "r1";
  config.search_time_s = 0.2;
  config.helper_timeout_s = 1.0;
  CoalitionAgent agent(Robot(), SchemaCosts{}, EntityCatalog{}, ReasoningOptions{}, config, transport);
  agent.StartMs("goto", {ParseInstance("F_G(local)")}, 0.0);
  agent.Step(0.05);

  WireCodec codec("r1", NavTypes());
  CheckingSink sink(agent);
  codec.SetSink(&sink);
  const bool reached = codec.Dispatch(IQ_FUZZ_CHANNEL, data, size, 0.1);

  Check(codec.received() == 1, "a message counted " + std::to_string(codec.received()) + " times as received");
  Check(codec.dropped() <= 1, "one message dropped more than once");
  Check(!(reached && codec.dropped() > 0), "a dropped message reached the agent");
  Check(reached == (sink.delivered == 1) && sink.delivered <= 1, "Dispatch's result disagrees with the sink");
  int64_t by_reason = 0;
  for (const auto& [why, n] : codec.dropped_by_reason()) {
    Check(!why.empty() && n > 0, "an empty drop reason or count");
    by_reason += n;
  }
  Check(by_reason == codec.dropped(), "drop counts by reason do not add up");

  // The agent goes on: timers, re-sends, set-up timeouts.
  for (double t = 0.2; t < 3.0; t += 0.4) agent.Step(t);
  return 0;
}

// The real LcmTransport over UDP multicast on loopback (its own port). The agent's behaviour is
// tested on the in-memory bus (coalition_agent_test.cpp); this covers the LCM adapter itself.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cmath>
#include <functional>

#include "iq/agent/coalition_agent.hpp"
#include "iq/agent/lcm_transport.hpp"
#include "agent_test_support.hpp"
#include "iq/core/config.hpp"
#include "iq_lcm/info_instance_t.hpp"

namespace iq::agent {
namespace {

using test::NavTypes;
using test::Robot;

std::string Url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

/// One robot: a real LCM transport and an agent, stepped by the test's loop.
struct Node {
  Node(const std::string& id, bool gps, int port)
      : transport(Url(port), id, NavTypes()),
        agent(Robot(id, gps), SchemaCosts{}, EntityCatalog{}, ReasoningOptions{}, Config(id), transport) {
    transport.SetSink(&agent);
  }
  static AgentConfig Config(const std::string& id) {
    AgentConfig c;
    c.robot_id = id;
    c.search_time_s = 0.2;
    c.helper_timeout_s = 1.0;
    return c;
  }
  LcmTransport transport;
  CoalitionAgent agent;
};

double Now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// Runs every node until `done` or `seconds` pass (a guard, not a measurement).
bool RunUntil(std::vector<Node*> nodes, double seconds, const std::function<bool()>& done) {
  const double end = Now() + seconds;
  while (Now() < end) {
    for (auto* n : nodes) {
      n->transport.Handle(1, Now());
      n->agent.Step(Now());
    }
    if (done()) return true;
  }
  return false;
}

// Malformed or unknown messages on the wire are dropped and counted, never a crash.
TEST(LcmTransport, MalformedMessagesAreDroppedAndCounted) {
  Node r1("m1", false, 7714);
  ASSERT_TRUE(r1.transport.good());
  lcm::LCM raw(Url(7714));
  ASSERT_TRUE(raw.good());
  const uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  raw.publish(kInfoChannel, garbage, sizeof(garbage));
  const auto invalid = test::InvalidInfoMessages();  // unknown type, NaN, arity
  for (const auto& w : invalid) raw.publish(kInfoChannel, &w);
  // A valid header and type fingerprint with a corrupt body (a string length of -1): the
  // generated decoder throws on it, which must not end the process.
  const auto& arity = invalid[2];
  std::vector<uint8_t> corrupt(static_cast<size_t>(arity.getEncodedSize()));
  arity.encode(corrupt.data(), 0, static_cast<int>(corrupt.size()));
  for (int i = 16; i < 20; ++i) corrupt[static_cast<size_t>(i)] = 0xff;
  raw.publish(kInfoChannel, corrupt.data(), static_cast<unsigned>(corrupt.size()));
  RunUntil({&r1}, 5.0, [&] { return r1.transport.dropped() >= 5; });
  EXPECT_EQ(r1.transport.dropped(), 5);
  EXPECT_EQ(r1.transport.dropped_by_reason().at("decode"), 2);
  EXPECT_EQ(r1.transport.dropped_by_reason().at("unknown type"), 1);
  EXPECT_EQ(r1.transport.dropped_by_reason().at("nan"), 1);
  EXPECT_EQ(r1.transport.dropped_by_reason().at("arity"), 1);
}

}  // namespace
}  // namespace iq::agent

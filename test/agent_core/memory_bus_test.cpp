// The in-memory bus of the deterministic tests, and the wire codec it shares with LcmTransport.
#include <gtest/gtest.h>

#include <cmath>

#include "iq/agent/memory_bus.hpp"
#include "agent_test_support.hpp"
#include "iq/agent/wire_codec.hpp"
#include "iq_lcm/coalition_setup_t.hpp"
#include "iq_lcm/info_instance_t.hpp"

namespace iq::agent {
namespace {

using test::NavTypes;

/// Keeps what it receives.
struct Recorder : MessageSink {
  std::vector<std::pair<InfoMessage, double>> info;
  std::vector<RequestMessage> requests;
  std::vector<SetupMessage> setups;
  std::vector<HeartbeatMessage> heartbeats;
  void OnInfo(const InfoMessage& m, double now_s) override { info.emplace_back(m, now_s); }
  void OnRequest(const RequestMessage& m, double) override { requests.push_back(m); }
  void OnSetup(const SetupMessage& m, double) override { setups.push_back(m); }
  void OnHeartbeat(const HeartbeatMessage& m, double) override { heartbeats.push_back(m); }
};

InfoMessage Info(const std::string& from, double x) {
  InfoMessage m;
  m.utime_us = 1234;
  m.source = from;
  m.info = ParseInstance("F_G(" + from + ")");
  m.quality = 0.75;
  m.payload = {x, 2.0, -0.5};
  m.request_id = 7;
  m.cost = 3.0;
  m.members = {from, "zz"};
  return m;
}

TEST(MemoryBus, EveryMessageTypeRoundTripsThroughTheWireCodec) {
  MemoryBus bus;
  BusTransport a(bus, "a", NavTypes()), b(bus, "b", NavTypes());
  Recorder rb;
  b.SetSink(&rb);
  a.Send(Info("a", 1.5));
  RequestMessage q;
  q.utime_us = 5;
  q.requester = "a";
  q.request_id = 3;
  q.info = ParseInstance("F_R(X, a)");
  q.targets = {"b"};
  q.expiry_s = 4.0;
  q.hops = 2;
  a.Send(q);
  SetupMessage s;
  s.sender = "a";
  s.receiver = "b";
  s.setup_id = 9;
  s.kind = SetupMessage::Kind::kAccept;
  s.task_id = "t1";
  s.ms_name = "goto";
  s.items = {ParseInstance("F_R(b, a)"), ParseInstance("F_G(b)")};
  s.quality = 0.5;
  a.Send(s);
  HeartbeatMessage h;
  h.robot = "a";
  h.state = "executing";
  h.task_id = "t1";
  h.members = {"a", "b"};
  h.x = 1;
  h.y = 2;
  h.yaw = 3;
  h.localized = true;
  h.messages_sent = 11;
  h.messages_received = 12;
  h.messages_dropped = 1;
  h.messages_resent = 5;
  h.incarnation = 1766052000123456;
  a.Send(h);
  EXPECT_EQ(a.sent(), 4);
  EXPECT_EQ(bus.Deliver(10.0), 8);  // to b, and back to a (loopback)
  ASSERT_EQ(rb.info.size(), 1u);
  const InfoMessage& i = rb.info[0].first;
  EXPECT_DOUBLE_EQ(rb.info[0].second, 10.0);
  EXPECT_EQ(i.utime_us, 1234);
  EXPECT_EQ(i.source, "a");
  EXPECT_EQ(i.info.ToString(), "F_G(a)");
  EXPECT_DOUBLE_EQ(i.quality, 0.75);
  EXPECT_EQ(i.payload, (std::vector<double>{1.5, 2.0, -0.5}));
  EXPECT_EQ(i.request_id, 7);
  EXPECT_DOUBLE_EQ(i.cost, 3.0);
  EXPECT_EQ(i.members, (std::vector<std::string>{"a", "zz"}));
  ASSERT_EQ(rb.requests.size(), 1u);
  EXPECT_EQ(rb.requests[0].info.ToString(), "F_R(X, a)");
  EXPECT_FALSE(rb.requests[0].info.FullyInstantiated());
  EXPECT_EQ(rb.requests[0].targets, (std::vector<std::string>{"b"}));
  EXPECT_DOUBLE_EQ(rb.requests[0].expiry_s, 4.0);
  EXPECT_EQ(rb.requests[0].hops, 2);
  ASSERT_EQ(rb.setups.size(), 1u);
  EXPECT_EQ(rb.setups[0].kind, SetupMessage::Kind::kAccept);
  ASSERT_EQ(rb.setups[0].items.size(), 2u);
  EXPECT_EQ(rb.setups[0].items[0].ToString(), "F_R(b, a)");
  EXPECT_EQ(rb.setups[0].task_id, "t1");
  ASSERT_EQ(rb.heartbeats.size(), 1u);
  EXPECT_EQ(rb.heartbeats[0].state, "executing");
  EXPECT_TRUE(rb.heartbeats[0].localized);
  EXPECT_EQ(rb.heartbeats[0].messages_received, 12);
  EXPECT_EQ(rb.heartbeats[0].messages_resent, 5);
  EXPECT_EQ(rb.heartbeats[0].incarnation, 1766052000123456);
  // The sender hears its own messages, as on LCM, and ignores them (counted, not dispatched).
  EXPECT_EQ(a.received(), 4);
  EXPECT_EQ(b.received(), 4);
  EXPECT_EQ(a.dropped() + b.dropped(), 0);
}

TEST(MemoryBus, DeliversInOrderAfterTheLatencyAndNeverInTheSameInstantAsTheAnswer) {
  MemoryBus::Options o;
  o.latency_s = 0.25;  // binary-exact times below
  MemoryBus bus(o);
  std::vector<std::string> log;
  int echo = -1;
  echo = bus.Attach("echo", [&](const std::string& ch, const std::vector<uint8_t>& bytes, double now) {
    log.push_back("echo@" + std::to_string(now).substr(0, 4) + ":" + ch);
    if (ch == "ping") bus.Publish(echo, "pong", bytes);
  });
  bus.Attach("listener", [&](const std::string& ch, const std::vector<uint8_t>&, double) {
    log.push_back("listener:" + ch);
  });
  bus.SetTime(1.0);
  bus.Publish(-1, "ping", {1});
  bus.Publish(-1, "other", {2});
  EXPECT_EQ(bus.Deliver(1.125), 0);  // not due yet
  EXPECT_EQ(bus.Deliver(1.25), 4);
  EXPECT_EQ(log, (std::vector<std::string>{"echo@1.25:ping", "listener:ping", "echo@1.25:other", "listener:other"}));
  log.clear();
  EXPECT_EQ(bus.pending(), 1u);  // the pong, due 1.5
  EXPECT_EQ(bus.Deliver(1.375), 0);
  EXPECT_EQ(bus.Deliver(1.5), 2);
  EXPECT_EQ(log, (std::vector<std::string>{"echo@1.50:pong", "listener:pong"}));
  // Even without latency, an answer waits for the next delivery.
  MemoryBus fast;
  int n = 0, self = -1;
  self = fast.Attach("x", [&](const std::string&, const std::vector<uint8_t>&, double) {
    ++n;
    fast.Publish(self, "again", {});
  });
  fast.Publish(self, "go", {});
  EXPECT_EQ(fast.Deliver(0.0), 1);
  EXPECT_EQ(fast.Deliver(0.0), 1);
  EXPECT_EQ(n, 2);
}

TEST(MemoryBus, DisconnectedEndpointsHearNothingAndLoopbackCanBeOff) {
  MemoryBus::Options o;
  o.loopback = false;
  MemoryBus bus(o);
  int got_a = 0, got_b = 0;
  const int a = bus.Attach("a", [&](const std::string&, const std::vector<uint8_t>&, double) { ++got_a; });
  const int b = bus.Attach("b", [&](const std::string&, const std::vector<uint8_t>&, double) { ++got_b; });
  bus.Publish(a, "x", {});
  bus.Deliver(0.0);
  EXPECT_EQ(got_a, 0);
  EXPECT_EQ(got_b, 1);
  bus.SetConnected(b, false);
  bus.Publish(a, "x", {});
  bus.Deliver(0.0);
  EXPECT_EQ(got_b, 1);
  bus.SetConnected(b, true);
  bus.Publish(a, "x", {});
  bus.Deliver(0.0);
  EXPECT_EQ(got_b, 2);
  EXPECT_EQ(bus.delivered(), 2);
}

TEST(MemoryBus, SeededLossIsReproducible) {
  auto run = [](uint64_t seed) {
    MemoryBus::Options o;
    o.loss = 0.3;
    o.seed = seed;
    MemoryBus bus(o);
    std::vector<int> got;
    bus.Attach("r", [&](const std::string&, const std::vector<uint8_t>& bytes, double) { got.push_back(bytes[0]); });
    for (int i = 0; i < 200; ++i) bus.Publish(-1, "x", {static_cast<uint8_t>(i)});
    bus.Deliver(0.0);
    EXPECT_EQ(bus.lost() + bus.delivered(), 200);
    return got;
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_GT(a.size(), 100u);
  EXPECT_LT(a.size(), 180u);
  EXPECT_THROW({ MemoryBus bad(MemoryBus::Options{0.0, 1.5, 1, true}); }, std::invalid_argument);
}

// The LcmTransport test's malformed messages, on the bus: the same codec drops and counts them.
TEST(MemoryBus, MalformedMessagesAreDroppedAndCountedByTheCodec) {
  MemoryBus bus;
  BusTransport m1(bus, "m1", NavTypes());
  Recorder sink;
  m1.SetSink(&sink);
  auto bytes = [](const iq_lcm::info_instance_t& w) {
    std::vector<uint8_t> out(static_cast<size_t>(w.getEncodedSize()));
    w.encode(out.data(), 0, static_cast<int>(out.size()));
    return out;
  };
  bus.Publish(-1, kInfoChannel, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  const auto invalid = test::InvalidInfoMessages();  // unknown type, NaN, arity
  for (const auto& w : invalid) bus.Publish(-1, kInfoChannel, bytes(w));
  bus.Publish(-1, "SOMEBODY_ELSES_CHANNEL", {1, 2});
  iq_lcm::info_instance_t good = invalid[2];
  good.type_label = "F_G";
  bus.Publish(-1, kInfoChannel, bytes(good));
  bus.Deliver(0.0);
  EXPECT_EQ(m1.received(), 5);  // the foreign channel is not this layer's
  EXPECT_EQ(m1.dropped(), 4);
  EXPECT_EQ(m1.dropped_by_reason().at("decode"), 1);
  EXPECT_EQ(m1.dropped_by_reason().at("unknown type"), 1);
  EXPECT_EQ(m1.dropped_by_reason().at("nan"), 1);
  EXPECT_EQ(m1.dropped_by_reason().at("arity"), 1);
  ASSERT_EQ(m1.dropped_by_channel().size(), 1u);  // all of them on IQ_INFO
  EXPECT_EQ(m1.dropped_by_channel().at(kInfoChannel).at("decode"), 1);
  EXPECT_EQ(m1.dropped_by_channel().at(kInfoChannel).at("nan"), 1);
  ASSERT_EQ(sink.info.size(), 1u);
  EXPECT_EQ(sink.info[0].first.info.ToString(), "F_G(r9)");
}

}  // namespace
}  // namespace iq::agent

namespace iq::agent {
namespace {

SolutionTree FollowerTree() {
  // MS goto <- [RPS: F_G(r2) <- [CS: F_G(r1)@r1, CS: F_R(r2, r1)@r1]]
  SolutionTree t;
  SolutionNode ms{SchemaKind::kMs, "goto-global", {}, "", {1}};
  SolutionNode rps{SchemaKind::kRps, "F_G(X) + F_R(Y, X) => F_G(Y)", ParseInstance("F_G(r2)"), "", {2, 3}};
  SolutionNode g{SchemaKind::kCs, "", ParseInstance("F_G(r1)"), "r1", {}};
  SolutionNode r{SchemaKind::kCs, "", ParseInstance("F_R(r2, r1)"), "r1", {}};
  t.nodes = {ms, rps, g, r};
  return t;
}

// A set-up request carries the coalition solution as typed trees (no text to parse), and a
// message whose tree is not a tree is dropped and counted, never handed on.
TEST(WireCodec, SetupCarriesTheSolutionTreeAndMalformedTreesAreDropped) {
  SetupMessage s;
  s.sender = "r2";
  s.receiver = "r1";
  s.setup_id = 3;
  s.items = {ParseInstance("F_G(r1)"), ParseInstance("F_R(r2, r1)")};
  s.solution = {FollowerTree(), FollowerTree()};
  const WireMessage w = WireCodec::Encode(s);
  Recorder rec;
  WireCodec codec("r1", NavTypes());
  codec.SetSink(&rec);
  ASSERT_TRUE(codec.Dispatch(w.channel, w.bytes.data(), w.bytes.size(), 1.0));
  ASSERT_EQ(rec.setups.size(), 1u);
  const auto& got = rec.setups[0];
  ASSERT_EQ(got.solution.size(), 2u);
  for (const auto& t : got.solution) {
    ASSERT_EQ(t.nodes.size(), 4u);
    EXPECT_EQ(t.nodes[0].kind, SchemaKind::kMs);
    EXPECT_EQ(t.nodes[1].kind, SchemaKind::kRps);
    EXPECT_EQ(t.nodes[1].children, (std::vector<int>{2, 3}));
    EXPECT_EQ(t.nodes[3].info, ParseInstance("F_R(r2, r1)"));
    EXPECT_EQ(t.nodes[3].provider, "r1");
    EXPECT_EQ(t.LeafLabels(), (std::vector<std::string>{"CS: F_G(r1)", "CS: F_R(r2, r1)"}));
  }
  EXPECT_EQ(got.items[1], ParseInstance("F_R(r2, r1)"));

  // A child that points back at its parent (a cycle), one used twice, and an instance with the
  // wrong arity: each dropped with its reason.
  const auto corrupt = [&](auto edit) {
    iq_lcm::coalition_setup_t m{};
    m.decode(w.bytes.data(), 0, static_cast<int>(w.bytes.size()));
    edit(m);
    std::vector<uint8_t> b(static_cast<size_t>(m.getEncodedSize()));
    m.encode(b.data(), 0, static_cast<int>(b.size()));
    return codec.Dispatch(w.channel, b.data(), b.size(), 1.0);
  };
  EXPECT_FALSE(corrupt([](iq_lcm::coalition_setup_t& m) { m.solution[1].children[0] = 0; }));
  EXPECT_FALSE(corrupt([](iq_lcm::coalition_setup_t& m) { m.solution[1].children[1] = 2; }));
  EXPECT_FALSE(corrupt([](iq_lcm::coalition_setup_t& m) {
    m.solution[2].info.referents.pop_back();
    m.solution[2].info.num_referents = 0;
  }));
  EXPECT_FALSE(corrupt([](iq_lcm::coalition_setup_t& m) { m.solution[0].kind = 4; }));  // no root first
  EXPECT_EQ(rec.setups.size(), 1u);
  EXPECT_EQ(codec.dropped(), 4);
  EXPECT_EQ(codec.dropped_by_reason().at("solution shape"), 3);
  EXPECT_EQ(codec.dropped_by_reason().at("solution arity"), 1);
}

}  // namespace
}  // namespace iq::agent

namespace iq::agent {
namespace {

// A datagram with the right header and type fingerprint but a corrupt body (a string length of
// -1, which makes the generated decoder throw std::length_error) is dropped and counted: the
// robot does not die of it.
TEST(WireCodec, CorruptBodyBehindAValidHeaderIsDroppedNotThrown) {
  InfoMessage m;
  m.source = "r7";
  m.info = ParseInstance("F_G(r7)");
  m.payload = {1, 2, 3};
  WireMessage w = WireCodec::Encode(m);
  ASSERT_GT(w.bytes.size(), 20u);
  for (int i = 16; i < 20; ++i) w.bytes[static_cast<size_t>(i)] = 0xff;  // source_robot's length: -1
  Recorder rec;
  WireCodec codec("r1", NavTypes());
  codec.SetSink(&rec);
  EXPECT_NO_THROW(EXPECT_FALSE(codec.Dispatch(w.channel, w.bytes.data(), w.bytes.size(), 1.0)));
  for (int i = 16; i < 20; ++i) w.bytes[static_cast<size_t>(i)] = 0x7f;  // absurdly long instead
  EXPECT_NO_THROW(EXPECT_FALSE(codec.Dispatch(w.channel, w.bytes.data(), w.bytes.size(), 1.0)));
  EXPECT_EQ(codec.dropped_by_reason().at("decode"), 2);
  EXPECT_EQ(codec.dropped_by_channel().at(kInfoChannel).at("decode"), 2);
  // The same corruption on IQ_HEARTBEAT is counted on its own channel.
  HeartbeatMessage hb;
  hb.robot = "r7";
  WireMessage h = WireCodec::Encode(hb);
  ASSERT_GT(h.bytes.size(), 20u);
  for (int i = 16; i < 20; ++i) h.bytes[static_cast<size_t>(i)] = 0xff;
  EXPECT_NO_THROW(EXPECT_FALSE(codec.Dispatch(h.channel, h.bytes.data(), h.bytes.size(), 1.0)));
  EXPECT_EQ(codec.dropped_by_channel().at(kHeartbeatChannel).at("decode"), 1);
  EXPECT_EQ(codec.dropped_by_channel().at(kInfoChannel).at("decode"), 2);
  EXPECT_TRUE(rec.info.empty());
}

// Names that go on into JSON status details and reports are printable ASCII: a sender, member or
// referent with control bytes or bytes above 0x7f (not UTF-8) is dropped, not passed on.
TEST(WireCodec, NamesWithControlOrNonAsciiBytesAreDropped) {
  Recorder rec;
  WireCodec codec("r1", NavTypes());
  codec.SetSink(&rec);
  InfoMessage m;
  m.source = "r7";
  m.info = ParseInstance("F_G(r7)");
  m.payload = {1, 2, 3};
  WireMessage w = WireCodec::Encode(m);
  EXPECT_TRUE(codec.Dispatch(w.channel, w.bytes.data(), w.bytes.size(), 1.0));
  m.source = "r\xff";
  w = WireCodec::Encode(m);
  EXPECT_FALSE(codec.Dispatch(w.channel, w.bytes.data(), w.bytes.size(), 1.0));
  m.source = "r7";
  m.members = {"r7", "r\x07"};
  w = WireCodec::Encode(m);
  EXPECT_FALSE(codec.Dispatch(w.channel, w.bytes.data(), w.bytes.size(), 1.0));
  m.members = {};
  m.info = ParseInstance("F_G(r7)");
  m.info.referents[0] = Referent::Entity("r\xc3");
  w = WireCodec::Encode(m);
  EXPECT_FALSE(codec.Dispatch(w.channel, w.bytes.data(), w.bytes.size(), 1.0));
  HeartbeatMessage hb;
  hb.robot = "r7";
  hb.state = "exec\x1buting";
  WireMessage h = WireCodec::Encode(hb);
  EXPECT_FALSE(codec.Dispatch(h.channel, h.bytes.data(), h.bytes.size(), 1.0));
  hb.state = "executing";
  hb.incarnation = -5;  // incarnations are wall-clock microseconds: never negative
  h = WireCodec::Encode(hb);
  EXPECT_FALSE(codec.Dispatch(h.channel, h.bytes.data(), h.bytes.size(), 1.0));
  EXPECT_EQ(rec.info.size(), 1u);
  EXPECT_EQ(codec.dropped_by_channel().at(kInfoChannel).at("sender"), 1);
  EXPECT_EQ(codec.dropped_by_channel().at(kInfoChannel).at("members"), 1);
  EXPECT_EQ(codec.dropped_by_channel().at(kInfoChannel).at("referent"), 1);
  EXPECT_EQ(codec.dropped_by_channel().at(kHeartbeatChannel).at("heartbeat"), 2);
}

// The injected faults (NetFaults, FaultyLink) in simulated time.
std::vector<uint8_t> Bytes(int i) { return {static_cast<uint8_t>(i & 0xff), static_cast<uint8_t>(i >> 8)}; }
int Index(const net::FaultyLink::Datagram& d) { return d.bytes[0] | (d.bytes[1] << 8); }

TEST(FaultyLink, LossRateDuplicatesAndDelayAreThoseAsked) {
  net::NetFaults f;
  f.loss = 0.2;
  f.duplicate = 0.1;
  f.delay_mean_ms = 40;
  f.delay_sd_ms = 10;
  f.seed = 5;
  net::FaultyLink link(f);
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto b = Bytes(i);
    link.Arrive("ch", b.data(), b.size(), i * 0.001);
  }
  EXPECT_TRUE(link.TakeDue(n * 0.001 - 0.2).size() > 0);
  link.TakeDue(1e9);
  const net::NetFaultCounts& c = link.counts();
  EXPECT_EQ(c.arrived, n);
  EXPECT_NEAR(static_cast<double>(c.lost) / n, 0.2, 0.015);
  EXPECT_NEAR(static_cast<double>(c.duplicated) / (n - c.lost), 0.1, 0.015);
  EXPECT_EQ(c.delivered, n - c.lost + c.duplicated);
  EXPECT_EQ(link.pending(), 0u);
}

TEST(FaultyLink, NothingIsDeliveredBeforeItsDelayAndTheSameSeedGivesTheSameRun) {
  net::NetFaults f;
  f.delay_mean_ms = 50;
  f.seed = 9;
  net::FaultyLink link(f);
  const auto b = Bytes(1);
  link.Arrive("ch", b.data(), b.size(), 1.0);
  EXPECT_TRUE(link.TakeDue(1.049).empty());
  ASSERT_EQ(link.TakeDue(1.050).size(), 1u);
  // Same seed, same faults: the same datagrams lost, duplicated and delivered in the same order.
  auto run = [](uint64_t seed) {
    net::NetFaults g;
    g.loss = 0.3;
    g.duplicate = 0.2;
    g.reorder = 0.2;
    g.delay_mean_ms = 5;
    g.delay_sd_ms = 5;
    g.seed = seed;
    net::FaultyLink l(g);
    std::vector<int> order;
    for (int i = 0; i < 300; ++i) {
      const auto x = Bytes(i);
      l.Arrive("ch", x.data(), x.size(), i * 0.002);
      for (const auto& d : l.TakeDue(i * 0.002)) order.push_back(Index(d));
    }
    for (const auto& d : l.TakeDue(1e9)) order.push_back(Index(d));
    return order;
  };
  EXPECT_EQ(run(3), run(3));
  EXPECT_NE(run(3), run(4));
}

TEST(FaultyLink, AReorderedDatagramIsOvertakenByLaterOnes) {
  net::NetFaults f;
  f.reorder = 1.0;  // every datagram is held: none is overtaken by a later one that is also held
  net::FaultyLink all(f);
  net::NetFaults g;
  g.reorder = 0.3;
  g.seed = 2;
  net::FaultyLink some(g);
  int overtaken = 0;
  int last = -1;
  for (int i = 0; i < 200; ++i) {
    const auto b = Bytes(i);
    some.Arrive("ch", b.data(), b.size(), i * 0.001);
    for (const auto& d : some.TakeDue(i * 0.001)) {
      if (Index(d) < last) ++overtaken;
      last = std::max(last, Index(d));
    }
  }
  for (const auto& d : some.TakeDue(1e9)) {
    if (Index(d) < last) ++overtaken;
    last = std::max(last, Index(d));
  }
  EXPECT_GT(some.counts().reordered, 30);
  EXPECT_EQ(overtaken, some.counts().reordered) << "each held datagram arrives after later ones";
  EXPECT_DOUBLE_EQ(f.ReorderHoldMs(), 10.0);
}

TEST(FaultyLink, BadParametersAreNamed) {
  net::NetFaults f;
  f.loss = 1.5;
  try {
    net::FaultyLink link(f);
    FAIL() << "accepted loss 1.5";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("loss"), std::string::npos) << e.what();
  }
  net::NetFaults g;
  g.delay_sd_ms = -1;
  EXPECT_THROW(net::FaultyLink{g}, std::invalid_argument);
  EXPECT_FALSE(net::NetFaults{}.active());
}

}  // namespace
}  // namespace iq::agent

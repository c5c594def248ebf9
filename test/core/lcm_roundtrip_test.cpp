#include <gtest/gtest.h>

#include <vector>

#include <cstring>

#include "iq_lcm/ground_truth_t.hpp"
#include "iq_lcm/heartbeat_t.hpp"
#include "iq_lcm/info_instance_t.hpp"
#include "iq_lcm/info_request_t.hpp"
#include "iq_lcm/ims_plan_t.hpp"

namespace {

template <typename T>
T RoundTrip(const T& in) {
  std::vector<uint8_t> buf(in.getEncodedSize());
  EXPECT_EQ(in.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  T out;
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return out;
}

iq_lcm::referent_t Ref(bool inst, const std::string& name) {
  iq_lcm::referent_t r{};
  r.instantiated = inst;
  r.name = name;
  return r;
}

TEST(LcmTypes, InfoInstanceRoundTrip) {
  iq_lcm::info_instance_t m{};
  m.utime = 123456789;
  m.source_robot = "r2";
  m.type_label = "F_R";
  m.referents = {Ref(true, "r2"), Ref(true, "r1")};
  m.num_referents = 2;
  m.quality = 0.75;
  m.payload = {1.5, -0.25, 0.1};
  m.payload_size = 3;
  m.request_id = 7;
  m.cost = 3.0;
  m.members = {"r2", "r3"};
  m.num_members = 2;
  const auto out = RoundTrip(m);
  EXPECT_EQ(out.utime, m.utime);
  EXPECT_EQ(out.source_robot, "r2");
  EXPECT_EQ(out.type_label, "F_R");
  ASSERT_EQ(out.num_referents, 2);
  EXPECT_EQ(out.referents[1].name, "r1");
  EXPECT_TRUE(out.referents[0].instantiated);
  EXPECT_DOUBLE_EQ(out.quality, 0.75);
  EXPECT_EQ(out.payload, m.payload);
  EXPECT_EQ(out.request_id, 7);
  EXPECT_DOUBLE_EQ(out.cost, 3.0);
  EXPECT_EQ(out.members, m.members);
}

TEST(LcmTypes, InfoRequestRoundTrip) {
  iq_lcm::info_request_t m{};
  m.utime = 1;
  m.requester = "r1";
  m.request_id = 42;
  m.type_label = "F_G";
  m.referents = {Ref(false, "X")};
  m.num_referents = 1;
  m.targets = {"r2", "r3"};
  m.num_targets = 2;
  m.expiry_s = 5.0;
  m.hops = 1;
  const auto out = RoundTrip(m);
  EXPECT_EQ(out.requester, "r1");
  EXPECT_FALSE(out.referents[0].instantiated);
  EXPECT_EQ(out.targets, m.targets);
  EXPECT_DOUBLE_EQ(out.expiry_s, 5.0);
}

TEST(LcmTypes, NestedPlanRoundTrip) {
  iq_lcm::ims_plan_t p{};
  p.task_id = "t1";
  iq_lcm::ims_step_t a, b;
  a.step_id = "s1";
  a.task_id = "ims1";
  a.num_after = 0;
  b.step_id = "s2";
  b.task_id = "t1";
  b.after = {"s1"};
  b.num_after = 1;
  p.steps = {a, b};
  p.num_steps = 2;
  const auto out = RoundTrip(p);
  ASSERT_EQ(out.num_steps, 2);
  EXPECT_EQ(out.steps[1].after, std::vector<std::string>{"s1"});
}

TEST(LcmTypes, TruncatedBufferIsRejected) {
  iq_lcm::info_instance_t m{};
  m.type_label = "F_G";
  m.referents = {Ref(true, "r2")};
  m.num_referents = 1;
  m.payload_size = 0;
  m.num_members = 0;
  std::vector<uint8_t> buf(m.getEncodedSize());
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  iq_lcm::info_instance_t out{};
  EXPECT_LT(out.decode(buf.data(), 0, static_cast<int>(buf.size()) - 3), 0);
}

// Found by fuzz_agent_heartbeat (and every LCM target): the generated decoder computes
// `length - 1` of a string's wire length, which overflows for INT32_MIN (undefined behaviour; in
// practice a 2 GiB copy out of a short datagram), and throws std::length_error for 0.
// lcmtypes/harden_decoders.cmake makes both a clean -1.
TEST(LcmTypes, StringLengthOfZeroOrInt32MinIsRejectedWithoutThrowing) {
  iq_lcm::heartbeat_t m{};
  m.robot = "r7";
  std::vector<uint8_t> buf(m.getEncodedSize());
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  // hash (8), utime (8), then the robot's length (big-endian int32).
  for (const uint32_t len : {0x80000000u, 0u, 0xffffffffu}) {
    for (int i = 0; i < 4; ++i) buf[16 + i] = static_cast<uint8_t>(len >> (24 - 8 * i));
    iq_lcm::heartbeat_t out{};
    int r = 0;
    EXPECT_NO_THROW(r = out.decode(buf.data(), 0, static_cast<int>(buf.size()))) << std::hex << len;
    EXPECT_LT(r, 0) << std::hex << len;
  }
}

// Found by fuzz_agent_info (out of memory): a count of 2^30 in a datagram of a few dozen bytes
// made the decoder resize its vectors to the count before reading a single element (gigabytes,
// or std::bad_alloc). A count larger than the bytes left is now refused before any allocation.
TEST(LcmTypes, CountBeyondTheDatagramIsRejectedBeforeAllocating) {
  iq_lcm::ground_truth_t g{};
  g.world = "w";
  g.num_bodies = 0;
  std::vector<uint8_t> buf(g.getEncodedSize());
  g.encode(buf.data(), 0, static_cast<int>(buf.size()));
  // hash (8), utime (8), world (4 + 2), then num_bodies (big-endian int32).
  const size_t at = 8 + 8 + 4 + 2;
  for (const uint32_t n : {0x40000000u, 0xffffffffu, 1000u}) {
    for (int i = 0; i < 4; ++i) buf[at + static_cast<size_t>(i)] = static_cast<uint8_t>(n >> (24 - 8 * i));
    iq_lcm::ground_truth_t out{};
    int r = 0;
    EXPECT_NO_THROW(r = out.decode(buf.data(), 0, static_cast<int>(buf.size()))) << n;
    EXPECT_LT(r, 0) << n;
    EXPECT_TRUE(out.name.empty()) << n;
  }
}

}  // namespace

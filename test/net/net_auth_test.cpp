// The authenticated envelope (iq/net/auth.hpp): Seal / Open with explicit times, no clock.
#include "iq/net/auth.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace iq::net {
namespace {

AuthKey KeyOf(uint8_t fill) {
  AuthKey k;
  for (std::size_t i = 0; i < k.bytes.size(); ++i) k.bytes[i] = static_cast<uint8_t>(fill + i);
  return k;
}

const std::vector<uint8_t> kPayload = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
constexpr int64_t kT0 = 1'700'000'000'000'000;  // µs since the epoch

std::vector<uint8_t> SealAt(const AuthKey& k, const std::string& channel, uint64_t counter, int64_t t_us,
                            const std::string& sender = "r1") {
  return Seal(k, channel, EnvelopeHeader{sender, counter, t_us}, kPayload.data(), kPayload.size());
}

AuthReceiver Keyed(const AuthKey& k, double window_s = 30.0) { return AuthReceiver({k, window_s}); }

TEST(Envelope, GoodMessageIsAcceptedWithItsHeaderAndPayload) {
  auto rx = Keyed(KeyOf(1));
  const auto env = SealAt(KeyOf(1), "IQ_SETUP", 42, kT0);
  const Opened o = rx.Open("IQ_SETUP", env.data(), env.size(), kT0 + 1000);
  ASSERT_TRUE(o.ok) << o.reason;
  EXPECT_TRUE(o.verified);
  EXPECT_EQ(o.header.sender, "r1");
  EXPECT_EQ(o.header.counter, 42u);
  EXPECT_EQ(o.header.time_us, kT0);
  EXPECT_EQ(std::vector<uint8_t>(o.payload, o.payload + o.size), kPayload);
  EXPECT_EQ(rx.counts().accepted, 1);
  EXPECT_EQ(rx.counts().rejected, 0);
}

TEST(Envelope, WrongKeyIsRejected) {
  auto rx = Keyed(KeyOf(1));
  const auto env = SealAt(KeyOf(2), "IQ_SETUP", 1, kT0);
  const Opened o = rx.Open("IQ_SETUP", env.data(), env.size(), kT0);
  EXPECT_FALSE(o.ok);
  EXPECT_STREQ(o.reason, kRejectForged);
  EXPECT_EQ(rx.counts().by_channel.at("IQ_SETUP").at(kRejectForged), 1);
}

TEST(Envelope, EveryFlippedByteIsRejected) {
  const auto env = SealAt(KeyOf(1), "IQ_TASK_ASSIGN", 7, kT0);
  for (std::size_t i = 0; i < env.size(); ++i) {
    for (uint8_t bit : {uint8_t{1}, uint8_t{0x80}}) {
      auto rx = Keyed(KeyOf(1));
      auto bad = env;
      bad[i] ^= bit;
      const Opened o = rx.Open("IQ_TASK_ASSIGN", bad.data(), bad.size(), kT0);
      EXPECT_FALSE(o.ok) << "byte " << i;
      EXPECT_EQ(rx.counts().rejected, 1) << "byte " << i;
    }
  }
}

TEST(Envelope, AnotherChannelIsRejected) {
  auto rx = Keyed(KeyOf(1));
  const auto env = SealAt(KeyOf(1), "IQ_BID", 1, kT0);
  EXPECT_STREQ(rx.Open("IQ_TASK_ASSIGN", env.data(), env.size(), kT0).reason, kRejectForged);
}

TEST(Envelope, EveryTruncationAndExtensionIsRejected) {
  const auto env = SealAt(KeyOf(1), "IQ_INFO", 1, kT0);
  for (std::size_t n = 0; n < env.size(); ++n) {
    auto rx = Keyed(KeyOf(1));
    const Opened o = rx.Open("IQ_INFO", env.data(), n, kT0);
    EXPECT_FALSE(o.ok) << n;
    EXPECT_EQ(rx.counts().rejected, 1);
  }
  auto longer = env;
  longer.push_back(0);
  auto rx = Keyed(KeyOf(1));
  EXPECT_STREQ(rx.Open("IQ_INFO", longer.data(), longer.size(), kT0).reason, kRejectMalformed);
}

TEST(Envelope, BarePayloadIsUnauthenticatedWithAKey) {
  auto rx = Keyed(KeyOf(1));
  EXPECT_STREQ(rx.Open("IQ_INFO", kPayload.data(), kPayload.size(), kT0).reason, kRejectUnauthenticated);
  EXPECT_STREQ(rx.Open("IQ_INFO", nullptr, 0, kT0).reason, kRejectUnauthenticated);
  EXPECT_EQ(rx.counts().by_reason.at(kRejectUnauthenticated), 2);
}

TEST(Envelope, ReplayedSameOrLowerCounterIsRejected) {
  const AuthKey k = KeyOf(1);
  auto rx = Keyed(k);
  const auto a = SealAt(k, "IQ_SETUP", 100, kT0);
  ASSERT_TRUE(rx.Open("IQ_SETUP", a.data(), a.size(), kT0).ok);
  const Opened again = rx.Open("IQ_SETUP", a.data(), a.size(), kT0 + 10);
  EXPECT_STREQ(again.reason, kRejectReplay);
  // Counters are wall-clock ns: once one 2 s newer is accepted, an unseen counter more than
  // reorder_s (1 s) below it is a replay too.
  const auto newer = SealAt(k, "IQ_SETUP", 100 + 2'000'000'000ull, kT0 + 2'000'000);
  ASSERT_TRUE(rx.Open("IQ_SETUP", newer.data(), newer.size(), kT0 + 2'000'000).ok);
  const auto low = SealAt(k, "IQ_SETUP", 101, kT0);
  EXPECT_STREQ(rx.Open("IQ_SETUP", low.data(), low.size(), kT0 + 2'000'000).reason, kRejectReplay);
  EXPECT_EQ(rx.counts().by_reason.at(kRejectReplay), 2);
  // Another sender, or the same sender on another channel, has its own counters.
  const auto other = SealAt(k, "IQ_SETUP", 99, kT0, "r2");
  EXPECT_TRUE(rx.Open("IQ_SETUP", other.data(), other.size(), kT0).ok);
  const auto chan = SealAt(k, "IQ_INFO", 99, kT0);
  EXPECT_TRUE(rx.Open("IQ_INFO", chan.data(), chan.size(), kT0).ok);
}

TEST(Envelope, ReorderedWithinTheWindowIsAccepted) {
  const AuthKey k = KeyOf(1);
  auto rx = Keyed(k);
  for (uint64_t c : {10, 12, 11, 14, 13}) {
    const auto m = SealAt(k, "IQ_INFO", c, kT0);
    EXPECT_TRUE(rx.Open("IQ_INFO", m.data(), m.size(), kT0).ok) << c;
  }
}

TEST(Envelope, SentBeforeTheReceiverStartedIsStale) {
  const AuthKey k = KeyOf(1);
  AuthReceiver rx({k, 30.0, kT0});
  const auto before = SealAt(k, "IQ_TASK_ASSIGN", 5, kT0 - 1);
  EXPECT_STREQ(rx.Open("IQ_TASK_ASSIGN", before.data(), before.size(), kT0 + 10).reason, kRejectStale);
  const auto after = SealAt(k, "IQ_TASK_ASSIGN", 6, kT0);
  EXPECT_TRUE(rx.Open("IQ_TASK_ASSIGN", after.data(), after.size(), kT0 + 10).ok);
}

TEST(Envelope, ManyInOneBurstAreAllAccepted) {
  // More than kMaxSeen messages within reorder_s: every one is new, so every one is accepted,
  // and each again is a replay.
  const AuthKey k = KeyOf(1);
  auto rx = Keyed(k);
  AuthSender tx(k, "r1");
  std::vector<std::vector<uint8_t>> sent;
  for (std::size_t i = 0; i < AuthReceiver::kMaxSeen + 100; ++i) {
    sent.push_back(tx.Seal("IQ_INFO", kPayload.data(), kPayload.size(), kT0 * 1000 + static_cast<int64_t>(i)));
    ASSERT_TRUE(rx.Open("IQ_INFO", sent.back().data(), sent.back().size(), kT0).ok) << i;
  }
  for (const auto& m : sent) EXPECT_FALSE(rx.Open("IQ_INFO", m.data(), m.size(), kT0).ok);
  EXPECT_EQ(rx.counts().by_reason.at(kRejectReplay), static_cast<int64_t>(sent.size()));
}

TEST(Envelope, OutOfTheTimeWindowIsRejectedBothWays) {
  const AuthKey k = KeyOf(1);
  auto rx = Keyed(k, 30.0);
  const auto m = SealAt(k, "IQ_HEARTBEAT", 1, kT0);
  EXPECT_STREQ(rx.Open("IQ_HEARTBEAT", m.data(), m.size(), kT0 + 30'000'001).reason, kRejectStale);
  EXPECT_STREQ(rx.Open("IQ_HEARTBEAT", m.data(), m.size(), kT0 - 30'000'001).reason, kRejectStale);
  // A stale message leaves no replay state: the same one on time is accepted.
  EXPECT_TRUE(rx.Open("IQ_HEARTBEAT", m.data(), m.size(), kT0 + 29'000'000).ok);
}

TEST(Envelope, SenderRestartedAfterKillIsAccepted) {
  // A sender's counter starts from the wall clock, so a new process (a robot restarted after
  // kill -9, its counter state lost) continues above what the receiver has seen.
  const AuthKey k = KeyOf(1);
  auto rx = Keyed(k);
  const int64_t t0_ns = kT0 * 1000;
  {
    AuthSender before(k, "r1");
    for (int i = 0; i < 100; ++i) {  // 100 messages within the same microsecond
      const auto m = before.Seal("IQ_HEARTBEAT", kPayload.data(), kPayload.size(), t0_ns);
      ASSERT_TRUE(rx.Open("IQ_HEARTBEAT", m.data(), m.size(), kT0).ok) << i;
    }
  }
  AuthSender after(k, "r1");  // restarted 2 s later
  const auto m = after.Seal("IQ_HEARTBEAT", kPayload.data(), kPayload.size(), t0_ns + 2'000'000'000);
  EXPECT_TRUE(rx.Open("IQ_HEARTBEAT", m.data(), m.size(), kT0 + 2'000'000).ok);
  EXPECT_EQ(rx.counts().rejected, 0);
}

TEST(Envelope, WithoutAKeyEverythingPassesUnverified) {
  AuthReceiver rx({std::nullopt, 30.0});
  const Opened bare = rx.Open("IQ_INFO", kPayload.data(), kPayload.size(), 0);
  ASSERT_TRUE(bare.ok);
  EXPECT_FALSE(bare.verified);
  EXPECT_EQ(bare.payload, kPayload.data());
  const auto env = SealAt(KeyOf(3), "IQ_INFO", 1, kT0);
  const Opened o = rx.Open("IQ_INFO", env.data(), env.size(), 0);
  ASSERT_TRUE(o.ok);  // unwrapped, not verified: an authenticated log replays without the key
  EXPECT_FALSE(o.verified);
  EXPECT_EQ(std::vector<uint8_t>(o.payload, o.payload + o.size), kPayload);
  EXPECT_EQ(rx.counts().unverified, 2);
}

TEST(Envelope, AuthenticatorWrapsOnlyWithAKey) {
  Authenticator bare({std::nullopt, "r1", 30, 0});
  EXPECT_EQ(bare.Wrap("IQ_INFO", kPayload.data(), kPayload.size(), 5), kPayload);
  Authenticator a({KeyOf(1), "r1", 30, 0}), b({KeyOf(1), "r2", 30, 0});
  const auto w = a.Wrap("IQ_INFO", kPayload.data(), kPayload.size(), kT0 * 1000);
  EXPECT_TRUE(LooksLikeEnvelope(w.data(), w.size()));
  EXPECT_TRUE(b.Unwrap("IQ_INFO", w.data(), w.size(), kT0).ok);
  EXPECT_FALSE(b.Unwrap("IQ_INFO", w.data(), w.size(), kT0).ok);
  const std::string json = AuthCountsJson(b.counts(), b.keyed());
  EXPECT_NE(json.find("\"rejected_by_channel\":{\"IQ_INFO\":{\"auth: replay\":1}}"), std::string::npos) << json;
}

TEST(KeyFile, ParsesHexIgnoringCommentsAndBlanks) {
  const std::string hex(64, 'a');
  const AuthKey k = ParseAuthKey("# team key\n\n  " + hex + "  \n", "k.key");
  for (uint8_t b : k.bytes) EXPECT_EQ(b, 0xaa);
  const AuthKey g = ParseAuthKey(GenerateAuthKeyText(), "gen");
  const AuthKey g2 = ParseAuthKey(GenerateAuthKeyText(), "gen");
  EXPECT_NE(g.bytes, g2.bytes);
}

void ExpectError(const std::string& text, const std::string& where_line, const std::string& what) {
  try {
    ParseAuthKey(text, "team.key");
    FAIL() << "accepted: " << text;
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(where_line, 0), 0u) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
    // The key text is never part of the error.
    if (text.size() > 20) {
      EXPECT_EQ(m.find(text.substr(text.find_first_not_of("#\n "), 20)), std::string::npos) << m;
    }
  }
}

TEST(KeyFile, MalformedIsAnErrorWithFileAndLine) {
  ExpectError("", "team.key:1:", "no key");
  ExpectError("# only a comment\n", "team.key:1:", "no key");
  ExpectError("\n" + std::string(63, 'b') + "\n", "team.key:2:", "64 hex digits");
  ExpectError("\n\n" + std::string(62, 'c') + "zz\n", "team.key:3:", "not a hex digit");
  ExpectError(std::string(64, 'd') + "\n" + std::string(64, 'e') + "\n", "team.key:2:", "second key line");
}

TEST(KeyFile, LoadNamesTheFile) {
  EXPECT_THROW(LoadAuthKey("/nonexistent/team.key"), std::runtime_error);
  const std::string path = ::testing::TempDir() + "/net_auth_test.key";
  std::ofstream(path) << "xyz\n";
  try {
    LoadAuthKey(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":1:", 0), 0u) << e.what();
  }
  std::ofstream(path) << GenerateAuthKeyText();
  EXPECT_NO_THROW(LoadAuthKey(path));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace iq::net

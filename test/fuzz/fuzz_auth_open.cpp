// fuzz_auth_open: one datagram as a keyed receiver opens it (iq::net::AuthReceiver::Open, the
// first step of every LCM handler with a team key), the same bytes unkeyed (OpenEnvelope), and
// the bytes as a key file (ParseAuthKey). Checks: counted exactly once; accepted only if the tag
// verified, with the payload inside the input; the same datagram twice is a replay; an unkeyed
// open fails only on a malformed envelope; a key file error is std::runtime_error naming the file.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "fuzz_support.hpp"
#include "iq/net/auth.hpp"

using iq::fuzz::Check;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  iq::net::AuthKey key;
  key.bytes.fill(0x42);  // the key of the seeds (fuzz_seeds.cpp)
  iq::net::AuthReceiver rx({key, 30.0});
  const int64_t now_us = 1000;  // the seeds' timestamp
  const iq::net::Opened o = rx.Open("IQ_SETUP", data, size, now_us);
  Check(rx.counts().accepted + rx.counts().rejected == 1, "counted once");
  if (o.ok) {
    Check(o.verified, "accepted unverified with a key");
    Check(o.payload >= data && o.payload + o.size <= data + size, "payload outside the input");
    const iq::net::Opened again = rx.Open("IQ_SETUP", data, size, now_us);
    Check(!again.ok && std::strcmp(again.reason, iq::net::kRejectReplay) == 0, "the same datagram twice is a replay");
  } else {
    Check(o.reason != nullptr && std::strncmp(o.reason, "auth: ", 6) == 0, "rejected without an auth reason");
    Check(rx.counts().by_reason.at(o.reason) == 1, "rejection counted by its reason");
  }
  const iq::net::Opened u = iq::net::OpenEnvelope(nullptr, "IQ_SETUP", data, size);
  Check(u.ok || iq::net::LooksLikeEnvelope(data, size), "an unkeyed bare payload is rejected");
  Check(!u.ok || (u.payload >= data && u.payload + u.size <= data + size), "unkeyed payload outside the input");
  try {
    iq::net::ParseAuthKey(std::string(reinterpret_cast<const char*>(data), size), "fuzz.key");
  } catch (const std::runtime_error& e) {
    Check(std::string(e.what()).rfind("fuzz.key:", 0) == 0, std::string("key error without the file: ") + e.what());
  }
  return 0;
}

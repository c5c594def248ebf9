#include "iq/net/auth.hpp"

#include <sodium.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace iq::net {

static_assert(kAuthKeyBytes == crypto_auth_KEYBYTES, "crypto_auth key size");
static_assert(kAuthTagBytes == crypto_auth_BYTES, "crypto_auth tag size");

namespace {

void InitSodium() {
  static const int rc = sodium_init();  // thread-safe once; < 0 only if no entropy source
  if (rc < 0) throw std::runtime_error("libsodium: sodium_init failed");
}

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void PutU64(std::vector<uint8_t>& out, uint64_t v) {
  for (int i = 7; i >= 0; --i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
uint64_t GetU64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return v;
}

constexpr std::size_t kFixedBytes = 4 + 1 + 8 + 8 + 4;  // magic, sender length, counter, time, size

/// The authenticated bytes: the channel (length-prefixed, at most 255 bytes counted) then the
/// envelope up to the tag.
void Tag(const AuthKey& key, const std::string& channel, const uint8_t* body, std::size_t n, uint8_t* tag) {
  crypto_auth_hmacsha512256_state st;
  crypto_auth_hmacsha512256_init(&st, key.bytes.data(), key.bytes.size());
  const std::size_t clen = std::min<std::size_t>(channel.size(), 255);
  const uint8_t len = static_cast<uint8_t>(clen);
  crypto_auth_hmacsha512256_update(&st, &len, 1);
  crypto_auth_hmacsha512256_update(&st, reinterpret_cast<const uint8_t*>(channel.data()), clen);
  crypto_auth_hmacsha512256_update(&st, body, n);
  crypto_auth_hmacsha512256_final(&st, tag);
}

}  // namespace

AuthKey ParseAuthKey(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0, key_line = 0;
  AuthKey key;
  while (std::getline(in, line)) {
    ++line_no;
    std::size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    std::size_t e = line.find_last_not_of(" \t\r");
    const std::string hex = line.substr(b, e - b + 1);
    const std::string at = where + ":" + std::to_string(line_no) + ": ";
    if (key_line) throw std::runtime_error(at + "a second key line (the key is on line " + std::to_string(key_line) + "); one key per file");
    if (hex.size() != 2 * kAuthKeyBytes)
      throw std::runtime_error(at + "the key must be " + std::to_string(2 * kAuthKeyBytes) + " hex digits (" +
                               std::to_string(kAuthKeyBytes) + " bytes), this line has " + std::to_string(hex.size()) +
                               " characters");
    for (std::size_t i = 0; i < kAuthKeyBytes; ++i) {
      const int hi = HexDigit(hex[2 * i]), lo = HexDigit(hex[2 * i + 1]);
      if (hi < 0 || lo < 0)
        throw std::runtime_error(at + "not a hex digit at column " + std::to_string(b + 2 * i + (hi < 0 ? 1 : 2)));
      key.bytes[i] = static_cast<uint8_t>(hi * 16 + lo);
    }
    key_line = line_no;
  }
  if (!key_line) throw std::runtime_error(where + ":" + std::to_string(std::max(line_no, 1)) + ": no key (expected a line of " + std::to_string(2 * kAuthKeyBytes) + " hex digits)");
  return key;
}

AuthKey LoadAuthKey(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the key file");
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.size() > 4096) throw std::runtime_error(path + ":1: not a key file (" + std::to_string(text.size()) + " bytes)");
  return ParseAuthKey(text, path);
}

std::string GenerateAuthKeyText() {
  InitSodium();
  AuthKey k;
  crypto_auth_keygen(k.bytes.data());
  static const char* kHex = "0123456789abcdef";
  std::string s;
  for (uint8_t b : k.bytes) {
    s.push_back(kHex[b >> 4]);
    s.push_back(kHex[b & 15]);
  }
  sodium_memzero(k.bytes.data(), k.bytes.size());
  return s + "\n";
}

std::vector<uint8_t> Seal(const AuthKey& key, const std::string& channel, const EnvelopeHeader& h,
                          const uint8_t* payload, std::size_t size) {
  InitSodium();
  if (h.sender.empty() || h.sender.size() > kMaxSenderBytes)
    throw std::invalid_argument("envelope sender must have 1.." + std::to_string(kMaxSenderBytes) + " bytes");
  if (size > 0xffffffffu) throw std::invalid_argument("envelope payload too large");
  std::vector<uint8_t> out;
  out.reserve(kFixedBytes + h.sender.size() + size + kAuthTagBytes);
  out.insert(out.end(), kEnvelopeMagic, kEnvelopeMagic + 4);
  out.push_back(static_cast<uint8_t>(h.sender.size()));
  out.insert(out.end(), h.sender.begin(), h.sender.end());
  PutU64(out, h.counter);
  PutU64(out, static_cast<uint64_t>(h.time_us));
  for (int i = 3; i >= 0; --i) out.push_back(static_cast<uint8_t>(size >> (8 * i)));
  if (size) out.insert(out.end(), payload, payload + size);
  const std::size_t body = out.size();
  out.resize(body + kAuthTagBytes);
  Tag(key, channel, out.data(), body, out.data() + body);
  return out;
}

bool LooksLikeEnvelope(const uint8_t* data, std::size_t size) {
  return size >= 4 && std::memcmp(data, kEnvelopeMagic, 4) == 0;
}

Opened OpenEnvelope(const AuthKey* key, const std::string& channel, const uint8_t* data, std::size_t size) {
  Opened o;
  if (!LooksLikeEnvelope(data, size)) {
    if (key) {
      o.reason = kRejectUnauthenticated;
      return o;
    }
    o.ok = true;
    o.payload = data;
    o.size = size;
    return o;
  }
  // magic, sender length, sender, counter, time, payload length, payload, tag
  if (size < kFixedBytes + 1 + kAuthTagBytes) {
    o.reason = kRejectMalformed;
    return o;
  }
  const std::size_t slen = data[4];
  if (slen == 0 || slen > kMaxSenderBytes || size < kFixedBytes + slen + kAuthTagBytes) {
    o.reason = kRejectMalformed;
    return o;
  }
  const uint8_t* p = data + 5 + slen;
  const uint64_t counter = GetU64(p);
  const int64_t time_us = static_cast<int64_t>(GetU64(p + 8));
  const std::size_t plen = (std::size_t{p[16]} << 24) | (std::size_t{p[17]} << 16) | (std::size_t{p[18]} << 8) | p[19];
  const std::size_t body = kFixedBytes + slen + plen;
  if (plen > size || body + kAuthTagBytes != size) {  // truncated, or bytes after the tag
    o.reason = kRejectMalformed;
    return o;
  }
  if (key) {
    InitSodium();
    uint8_t tag[kAuthTagBytes];
    Tag(*key, channel, data, body, tag);
    if (sodium_memcmp(tag, data + body, kAuthTagBytes) != 0) {
      o.reason = kRejectForged;
      return o;
    }
    o.verified = true;
  }
  o.ok = true;
  o.header.sender.assign(reinterpret_cast<const char*>(data + 5), slen);
  o.header.counter = counter;
  o.header.time_us = time_us;
  o.payload = p + 20;
  o.size = plen;
  return o;
}

AuthSender::AuthSender(AuthKey key, std::string sender) : key_(key), sender_(std::move(sender)) {
  if (sender_.empty() || sender_.size() > kMaxSenderBytes)
    throw std::invalid_argument("sender id '" + sender_ + "' must have 1.." + std::to_string(kMaxSenderBytes) + " bytes");
}

std::vector<uint8_t> AuthSender::Seal(const std::string& channel, const uint8_t* payload, std::size_t size,
                                      int64_t wall_ns) {
  const uint64_t wall = wall_ns > 0 ? static_cast<uint64_t>(wall_ns) : 0;
  counter_ = std::max(counter_ + 1, wall);
  return net::Seal(key_, channel, EnvelopeHeader{sender_, counter_, wall_ns / 1000}, payload, size);
}

AuthReceiver::AuthReceiver(Options options) : options_(std::move(options)) {
  if (!(std::isfinite(options_.window_s) && options_.window_s > 0))
    throw std::invalid_argument("auth window must be > 0 s (got " + std::to_string(options_.window_s) + ")");
  if (!(std::isfinite(options_.reorder_s) && options_.reorder_s >= 0))
    throw std::invalid_argument("auth reorder_s must be >= 0 (got " + std::to_string(options_.reorder_s) + ")");
}

Opened AuthReceiver::Reject(const std::string& channel, const char* reason) {
  ++counts_.rejected;
  ++counts_.by_reason[reason];
  ++counts_.by_channel[channel][reason];
  Opened o;
  o.reason = reason;
  return o;
}

Opened AuthReceiver::Open(const std::string& channel, const uint8_t* data, std::size_t size, int64_t now_us) {
  Opened o = OpenEnvelope(options_.key ? &*options_.key : nullptr, channel, data, size);
  if (!o.ok) return Reject(channel, o.reason);
  if (!o.verified) {
    ++counts_.unverified;
    return o;
  }
  const double age_s = std::abs(static_cast<double>(now_us) - static_cast<double>(o.header.time_us)) * 1e-6;
  if (!(age_s <= options_.window_s) || o.header.time_us < options_.not_before_us) return Reject(channel, kRejectStale);
  Stream& st = streams_[{o.header.sender, channel}];
  const uint64_t c = o.header.counter;
  if (c <= st.floor || st.seen.count(c)) return Reject(channel, kRejectReplay);
  st.seen.insert(c);
  const uint64_t allow = static_cast<uint64_t>(options_.reorder_s * 1e9);
  const uint64_t top = *st.seen.rbegin();
  if (top > allow) st.floor = std::max(st.floor, top - allow);
  while (!st.seen.empty() && (*st.seen.begin() <= st.floor || st.seen.size() > kMaxSeen)) {
    st.floor = std::max(st.floor, *st.seen.begin());
    st.seen.erase(st.seen.begin());
  }
  ++counts_.accepted;
  return o;
}

int64_t WallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Authenticator::Authenticator(Options options)
    : receiver_(AuthReceiver::Options{options.key, options.window_s,
                                      options.not_before_us < 0 ? WallNs() / 1000 : options.not_before_us}) {
  if (options.key) sender_.emplace(*options.key, options.sender);
}

std::vector<uint8_t> Authenticator::Wrap(const std::string& channel, const uint8_t* payload, std::size_t size,
                                         int64_t wall_ns) {
  if (!sender_) return std::vector<uint8_t>(payload, payload + size);
  return sender_->Seal(channel, payload, size, wall_ns);
}

Opened Authenticator::Unwrap(const std::string& channel, const void* data, std::size_t size, int64_t now_us) {
  return receiver_.Open(channel, static_cast<const uint8_t*>(data), size, now_us);
}

std::string AuthCountsJson(const AuthCounts& c, bool keyed) {
  auto quote = [](const std::string& s) {
    std::string q = "\"";
    for (char ch : s) {
      if (ch == '"' || ch == '\\') q.push_back('\\');
      if (static_cast<unsigned char>(ch) < 0x20) continue;
      q.push_back(ch);
    }
    return q + "\"";
  };
  auto map = [&](const std::map<std::string, int64_t>& m) {
    std::string s = "{";
    for (const auto& [k, v] : m) s += (s.size() > 1 ? "," : "") + quote(k) + ":" + std::to_string(v);
    return s + "}";
  };
  std::string by_channel = "{";
  for (const auto& [ch, m] : c.by_channel) by_channel += (by_channel.size() > 1 ? "," : "") + quote(ch) + ":" + map(m);
  by_channel += "}";
  return std::string("{\"keyed\":") + (keyed ? "true" : "false") + ",\"accepted\":" + std::to_string(c.accepted) +
         ",\"unverified\":" + std::to_string(c.unverified) + ",\"rejected\":" + std::to_string(c.rejected) +
         ",\"rejected_by_reason\":" + map(c.by_reason) + ",\"rejected_by_channel\":" + by_channel + "}";
}

}  // namespace iq::net

#pragma once
/// @file
/// Authenticated messages (issue 15, item 3): every inter-robot and auction datagram travels in
/// an envelope that names its sender, carries a per-sender counter that only increases and a
/// timestamp, and is authenticated with libsodium's crypto_auth (HMAC-SHA512-256) under a team
/// key. docs/results/reliability.md, "Authenticated messages", says why a team key and not
/// per-robot signatures.
///
/// Wire format (big-endian), sent on the same LCM channel in place of the bare LCM payload:
///
///     "IQA1" | sender length (u8, 1..64) | sender | counter (u64) | time (i64, µs since the
///     Unix epoch) | payload length (u32) | payload (the LCM-encoded message) | tag (32 bytes)
///
/// The tag covers the channel name (length-prefixed) and every byte before it, so a message is
/// not accepted on another channel than the one it was sealed for.
///
/// Seal and OpenEnvelope are pure: no clock, no network. AuthReceiver keeps the replay state per
/// (sender, channel): the counters it accepted within reorder_s (as ns) of the highest; a counter
/// already accepted, or at or below that floor, is a replay. Counters are wall-clock ns, so a
/// message overtaken by later ones for less than reorder_s is still accepted. A message whose
/// timestamp is more than window_s from the receiver's `now`, or before the receiver started
/// (not_before_us: it cannot have been sent to it, and it would have no replay state for it), is
/// stale. AuthSender's counter is max(previous + 1, wall-clock ns), so it keeps increasing
/// across a restart after kill -9.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace iq::net {

inline constexpr std::size_t kAuthKeyBytes = 32;  ///< crypto_auth_KEYBYTES
inline constexpr std::size_t kAuthTagBytes = 32;  ///< crypto_auth_BYTES
inline constexpr std::size_t kMaxSenderBytes = 64;
inline constexpr char kEnvelopeMagic[4] = {'I', 'Q', 'A', '1'};

/// The team key. Never printed: it has no operator<< and errors never show its text.
struct AuthKey {
  std::array<uint8_t, kAuthKeyBytes> bytes{};
};

/// Parses a key file's text: exactly one line of 64 hex digits (the 32 key bytes), blank lines
/// and lines starting with '#' ignored. Throws std::runtime_error "WHERE:LINE: ..." (the text of
/// the key is never part of the message).
AuthKey ParseAuthKey(const std::string& text, const std::string& where);
/// Reads and parses a key file; std::runtime_error "PATH: ..." or "PATH:LINE: ...".
AuthKey LoadAuthKey(const std::string& path);
/// A fresh random key as the file format (hex line), for `iq_keygen`-like use and tests.
std::string GenerateAuthKeyText();

struct EnvelopeHeader {
  std::string sender;
  uint64_t counter{0};
  int64_t time_us{0};
};

/// The envelope of `payload` for `channel`, sealed with `key`. Throws std::invalid_argument on
/// an empty sender or one longer than kMaxSenderBytes.
std::vector<uint8_t> Seal(const AuthKey& key, const std::string& channel, const EnvelopeHeader& header,
                          const uint8_t* payload, std::size_t size);

/// True if `data` starts like an envelope (the magic); an LCM payload starts with its 8-byte type
/// fingerprint, which is never this.
bool LooksLikeEnvelope(const uint8_t* data, std::size_t size);

/// Reasons a message is rejected (the keys of the drop counts).
inline constexpr const char* kRejectUnauthenticated = "auth: unauthenticated";  ///< no envelope
inline constexpr const char* kRejectMalformed = "auth: malformed";    ///< truncated, bad lengths
inline constexpr const char* kRejectForged = "auth: bad tag";         ///< wrong key, altered bytes
inline constexpr const char* kRejectReplay = "auth: replay";          ///< counter not increasing
inline constexpr const char* kRejectStale = "auth: out of window";    ///< timestamp too far from now

struct Opened {
  bool ok{false};
  const char* reason{nullptr};  ///< why not, one of kReject*
  bool verified{false};         ///< the tag was checked (false: no key, or a bare payload)
  EnvelopeHeader header;
  const uint8_t* payload{nullptr};  ///< inside the input buffer
  std::size_t size{0};
};

/// Parses an envelope and, with a key, checks its tag. No replay or time check (AuthReceiver).
/// Without a key: an envelope is unwrapped unverified, anything else passes as a bare payload.
/// With a key: a bare payload is kRejectUnauthenticated.
Opened OpenEnvelope(const AuthKey* key, const std::string& channel, const uint8_t* data, std::size_t size);

/// The sending side: one per process and sender id.
class AuthSender {
 public:
  AuthSender(AuthKey key, std::string sender);
  /// Seals `payload` at wall-clock time `wall_ns` (ns since the Unix epoch): counter
  /// max(previous + 1, wall_ns), timestamp wall_ns / 1000.
  std::vector<uint8_t> Seal(const std::string& channel, const uint8_t* payload, std::size_t size, int64_t wall_ns);
  uint64_t counter() const { return counter_; }
  const std::string& sender() const { return sender_; }

 private:
  AuthKey key_;
  std::string sender_;
  uint64_t counter_{0};
};

struct AuthCounts {
  int64_t accepted{0};    ///< verified and fresh
  int64_t unverified{0};  ///< accepted without a key (bare payloads and envelopes alike)
  int64_t rejected{0};
  std::map<std::string, int64_t> by_reason;
  std::map<std::string, std::map<std::string, int64_t>> by_channel;  ///< channel -> reason -> n
};

/// The receiving side: verification, replay and time-window checks, counts.
class AuthReceiver {
 public:
  static constexpr std::size_t kMaxSeen = 4096;  ///< per stream; beyond, the floor rises
  struct Options {
    std::optional<AuthKey> key;  ///< none: everything is accepted unverified
    double window_s{30.0};       ///< |now - timestamp| above this is stale
    int64_t not_before_us{0};    ///< timestamps before this are stale (0: no bound)
    double reorder_s{1.0};       ///< how far behind the newest counter a message may arrive
  };
  explicit AuthReceiver(Options options);
  /// Opens a datagram that arrived on `channel` at `now_us` (µs since the Unix epoch). A
  /// rejected one is counted by reason and channel; the replay state changes only for accepted
  /// messages.
  Opened Open(const std::string& channel, const uint8_t* data, std::size_t size, int64_t now_us);
  const AuthCounts& counts() const { return counts_; }
  bool keyed() const { return options_.key.has_value(); }
  const Options& options() const { return options_; }

 private:
  Opened Reject(const std::string& channel, const char* reason);
  Options options_;
  struct Stream {
    uint64_t floor{0};         ///< counters <= floor are replays
    std::set<uint64_t> seen;   ///< accepted counters above the floor
  };
  std::map<std::pair<std::string, std::string>, Stream> streams_;  ///< (sender, channel)
  AuthCounts counts_;
};

/// Wall-clock ns since the Unix epoch (the one clock the processes of a run share).
int64_t WallNs();

/// Both ends for one process: seals what it sends when it has a key (else sends bare payloads),
/// opens what arrives. The code at every LCM send and receive point.
class Authenticator {
 public:
  struct Options {
    std::optional<AuthKey> key;
    std::string sender;
    double window_s{30.0};
    /// Messages stamped before this are stale; -1: the wall clock at construction (a process's
    /// start), 0: no bound (a log reader).
    int64_t not_before_us{-1};
  };
  explicit Authenticator(Options options);
  bool keyed() const { return sender_.has_value(); }
  /// The bytes to publish for `payload` on `channel` at `wall_ns`.
  std::vector<uint8_t> Wrap(const std::string& channel, const uint8_t* payload, std::size_t size, int64_t wall_ns);
  std::vector<uint8_t> Wrap(const std::string& channel, const uint8_t* payload, std::size_t size) {
    return Wrap(channel, payload, size, WallNs());
  }
  /// Opens a received datagram (at `now_us`, or the wall clock).
  Opened Unwrap(const std::string& channel, const void* data, std::size_t size, int64_t now_us);
  Opened Unwrap(const std::string& channel, const void* data, std::size_t size) {
    return Unwrap(channel, data, size, WallNs() / 1000);
  }
  const AuthCounts& counts() const { return receiver_.counts(); }
  double window_s() const { return receiver_.options().window_s; }

 private:
  std::optional<AuthSender> sender_;
  AuthReceiver receiver_;
};

/// The auth counts as JSON text ({"keyed":..,"accepted":..,"unverified":..,"rejected":..,
/// "rejected_by_reason":{..},"rejected_by_channel":{..}}), for the processes' summaries.
std::string AuthCountsJson(const AuthCounts& c, bool keyed);

}  // namespace iq::net

#include "iq/agent/wire_codec.hpp"

#include <cmath>
#include <exception>

#include "iq_lcm/coalition_setup_t.hpp"
#include "iq_lcm/heartbeat_t.hpp"
#include "iq_lcm/info_instance_t.hpp"
#include "iq_lcm/info_request_t.hpp"
#include "iq_lcm/safe_decode.hpp"

namespace iq::agent {

namespace {

std::vector<iq_lcm::referent_t> ToWire(const InformationInstance& x) {
  std::vector<iq_lcm::referent_t> out;
  for (const auto& r : x.referents) {
    iq_lcm::referent_t w{};
    w.instantiated = r.instantiated;
    w.name = r.name;
    out.push_back(w);
  }
  return out;
}

bool Finite(double v) { return std::isfinite(v); }

/// Text a receiver passes on (into logs, JSON status details, reports): printable ASCII only, so
/// that a corrupt or hostile datagram cannot put control bytes or invalid UTF-8 there.
bool Printable(const std::string& s) {
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7e) return false;
  }
  return true;
}
/// A robot id or referent name: 1-64 printable ASCII characters, no spaces.
bool GoodName(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u > 0x7e) return false;
  }
  return true;
}
bool GoodNames(const std::vector<std::string>& v) {
  for (const auto& s : v)
    if (!GoodName(s)) return false;
  return true;
}

template <typename T>
WireMessage Bytes(const char* channel, const T& w) {
  WireMessage out;
  out.channel = channel;
  const int n = w.getEncodedSize();
  out.bytes.resize(static_cast<size_t>(n));
  w.encode(out.bytes.data(), 0, n);
  return out;
}

/// Validates a wire instance against the type table: "" when good, else the drop reason.
std::string FromWire(const TypeRegistry& types, const std::string& label, int16_t n,
                     const std::vector<iq_lcm::referent_t>& refs, InformationInstance& out) {
  auto t = types.Find(label);
  if (!t) return "unknown type";
  if (n != t->arity || static_cast<int>(refs.size()) != n) return "arity";
  out.type = label;
  out.referents.clear();
  for (const auto& r : refs) {
    if (!GoodName(r.name)) return "referent";
    const Referent parsed = ParseReferent(r.name);
    if (parsed.instantiated != r.instantiated) return "referent";
    out.referents.push_back(r.instantiated ? Referent::Entity(r.name) : Referent::Variable(r.name));
  }
  return "";
}

iq_lcm::info_key_t KeyToWire(const InformationInstance& x) {
  iq_lcm::info_key_t k{};
  k.type_label = x.type;
  k.referents = ToWire(x);
  k.num_referents = static_cast<int16_t>(k.referents.size());
  return k;
}

/// The set-up's solution trees, concatenated root first (children after their parents).
std::vector<iq_lcm::solution_node_t> SolutionToWire(const std::vector<SolutionTree>& trees) {
  std::vector<iq_lcm::solution_node_t> out;
  for (const auto& t : trees) {
    const int16_t base = static_cast<int16_t>(out.size());
    for (const auto& n : t.nodes) {
      iq_lcm::solution_node_t w{};
      w.kind = static_cast<int8_t>(n.kind);
      w.schema = n.schema;
      w.has_info = !n.info.type.empty();
      w.info = KeyToWire(n.info);
      w.provider = n.provider;
      for (int c : n.children) w.children.push_back(static_cast<int16_t>(base + c));
      w.num_children = static_cast<int16_t>(w.children.size());
      out.push_back(std::move(w));
    }
  }
  return out;
}

/// The trees of a set-up message, validated: node kinds, instances against the type table, and
/// a shape that is a forest (every child after its parent, within its tree, and used once). ""
/// when good, else the drop reason.
std::string SolutionFromWire(const TypeRegistry& types, const std::vector<iq_lcm::solution_node_t>& w,
                             std::vector<SolutionTree>& out) {
  const auto is_root = [](int8_t k) { return k == iq_lcm::solution_node_t::MS || k == iq_lcm::solution_node_t::CS_ROOT; };
  std::vector<int> parents(w.size(), 0);
  size_t begin = 0;
  while (begin < w.size()) {
    if (!is_root(w[begin].kind)) return "solution shape";
    size_t end = begin + 1;
    while (end < w.size() && !is_root(w[end].kind)) ++end;
    SolutionTree t;
    for (size_t i = begin; i < end; ++i) {
      const auto& n = w[i];
      if (n.kind < 0 || n.kind > iq_lcm::solution_node_t::A_PRIORI) return "solution node";
      if (n.num_children != static_cast<int16_t>(n.children.size())) return "solution node";
      if (!Printable(n.schema) || !Printable(n.provider)) return "solution node";
      SolutionNode node;
      node.kind = static_cast<SchemaKind>(n.kind);
      node.schema = n.schema;
      node.provider = n.provider;
      if (n.has_info) {
        if (auto why = FromWire(types, n.info.type_label, n.info.num_referents, n.info.referents, node.info);
            !why.empty())
          return "solution " + why;
      }
      for (int16_t c : n.children) {
        if (c <= static_cast<int16_t>(i) || static_cast<size_t>(c) >= end || parents[c]++ > 0) return "solution shape";
        node.children.push_back(c - static_cast<int>(begin));
      }
      t.nodes.push_back(std::move(node));
    }
    out.push_back(std::move(t));
    begin = end;
  }
  return "";
}

}  // namespace

WireCodec::WireCodec(std::string self_id, TypeRegistry types)
    : self_id_(std::move(self_id)), types_(std::move(types)),
      auth_(std::make_unique<net::Authenticator>(net::Authenticator::Options{std::nullopt, self_id_, 30.0})) {}

void WireCodec::SetAuth(const net::Authenticator::Options& options, std::function<int64_t()> clock_ns) {
  net::Authenticator::Options o = options;
  if (clock_ns && o.not_before_us < 0) o.not_before_us = clock_ns() / 1000;  // started now, on that clock
  auth_ = std::make_unique<net::Authenticator>(o);
  clock_ns_ = std::move(clock_ns);
}

std::vector<uint8_t> WireCodec::Seal(const WireMessage& w) {
  if (!auth_->keyed()) return w.bytes;
  return auth_->Wrap(w.channel, w.bytes.data(), w.bytes.size(), clock_ns_ ? clock_ns_() : net::WallNs());
}

void WireCodec::Drop(const char* channel, const std::string& why) {
  ++dropped_;
  ++dropped_by_reason_[why];
  ++dropped_by_channel_[channel][why];
}

bool WireCodec::Dispatch(const std::string& channel, const void* data, std::size_t size, double now_s) {
  const char* ours = channel == kInfoChannel      ? kInfoChannel
                     : channel == kRequestChannel ? kRequestChannel
                     : channel == kSetupChannel   ? kSetupChannel
                     : channel == kHeartbeatChannel ? kHeartbeatChannel
                                                    : nullptr;
  if (!ours) return false;
  const net::Opened o = auth_->Unwrap(channel, data, size, (clock_ns_ ? clock_ns_() : net::WallNs()) / 1000);
  if (!o.ok) {
    ++received_;
    Drop(ours, o.reason);
    return false;
  }
  data = o.payload;
  size = o.size;
  if (channel == kInfoChannel) return OnInfo(data, size, now_s);
  if (channel == kRequestChannel) return OnRequest(data, size, now_s);
  if (channel == kSetupChannel) return OnSetup(data, size, now_s);
  if (channel == kHeartbeatChannel) return OnHeartbeat(data, size, now_s);
  return false;
}

#define IQ_DECODE(w)                                                  \
  ++received_;                                                        \
  if (!iq_lcm::SafeDecode(data, size, (w))) {                         \
    Drop(kChannel, "decode");                                         \
    return false;                                                     \
  }

bool WireCodec::OnInfo(const void* data, std::size_t size, double now_s) {
  const char* const kChannel = kInfoChannel;
  iq_lcm::info_instance_t w{};
  IQ_DECODE(w);
  if (w.source_robot == self_id_) return false;
  InfoMessage m;
  if (auto why = FromWire(types_, w.type_label, w.num_referents, w.referents, m.info); !why.empty()) {
    Drop(kChannel, why);
    return false;
  }
  if (!m.info.FullyInstantiated()) { Drop(kChannel, "not instantiated"); return false; }
  if (!Finite(w.quality) || w.quality < 0 || w.quality > 1 || !Finite(w.cost) || w.cost < 0) {
    Drop(kChannel, "nan");
    return false;
  }
  for (double v : w.payload)
    if (!Finite(v)) { Drop(kChannel, "nan"); return false; }
  if (!GoodName(w.source_robot)) { Drop(kChannel, "sender"); return false; }
  if (!GoodNames(w.members)) { Drop(kChannel, "members"); return false; }
  m.utime_us = w.utime;
  m.source = w.source_robot;
  m.quality = w.quality;
  m.payload = w.payload;
  m.request_id = w.request_id;
  m.cost = w.cost;
  m.members = w.members;
  if (!sink_) return false;
  sink_->OnInfo(m, now_s);
  return true;
}

bool WireCodec::OnRequest(const void* data, std::size_t size, double now_s) {
  const char* const kChannel = kRequestChannel;
  iq_lcm::info_request_t w{};
  IQ_DECODE(w);
  if (w.requester == self_id_) return false;
  RequestMessage m;
  if (auto why = FromWire(types_, w.type_label, w.num_referents, w.referents, m.info); !why.empty()) {
    Drop(kChannel, why);
    return false;
  }
  if (!Finite(w.expiry_s) || w.expiry_s <= 0 || w.expiry_s > 3600 || !GoodName(w.requester) ||
      !GoodNames(w.targets)) {
    Drop(kChannel, "request");
    return false;
  }
  m.utime_us = w.utime;
  m.requester = w.requester;
  m.request_id = w.request_id;
  m.targets = w.targets;
  m.expiry_s = w.expiry_s;
  m.hops = w.hops;
  if (!sink_) return false;
  sink_->OnRequest(m, now_s);
  return true;
}

bool WireCodec::OnSetup(const void* data, std::size_t size, double now_s) {
  const char* const kChannel = kSetupChannel;
  iq_lcm::coalition_setup_t w{};
  IQ_DECODE(w);
  if (w.sender == self_id_) return false;
  if (w.kind < 0 || w.kind > 3 || !GoodName(w.sender) || !Finite(w.quality) ||
      (!w.receiver.empty() && !GoodName(w.receiver)) || !Printable(w.task_id) || !Printable(w.ms_name)) {
    Drop(kChannel, "setup");
    return false;
  }
  SetupMessage m;
  m.utime_us = w.utime;
  m.sender = w.sender;
  m.receiver = w.receiver;
  m.setup_id = w.setup_id;
  m.kind = static_cast<SetupMessage::Kind>(w.kind);
  m.task_id = w.task_id;
  m.ms_name = w.ms_name;
  m.quality = w.quality;
  if (w.num_items != static_cast<int16_t>(w.items.size()) || w.num_nodes != static_cast<int16_t>(w.solution.size())) {
    Drop(kChannel, "setup");
    return false;
  }
  for (const auto& item : w.items) {
    InformationInstance x;
    if (!FromWire(types_, item.type_label, item.num_referents, item.referents, x).empty()) {
      Drop(kChannel, "setup item");
      return false;
    }
    m.items.push_back(std::move(x));
  }
  if (auto why = SolutionFromWire(types_, w.solution, m.solution); !why.empty()) {
    Drop(kChannel, why);
    return false;
  }
  if (!sink_) return false;
  sink_->OnSetup(m, now_s);
  return true;
}

bool WireCodec::OnHeartbeat(const void* data, std::size_t size, double now_s) {
  const char* const kChannel = kHeartbeatChannel;
  iq_lcm::heartbeat_t w{};
  IQ_DECODE(w);
  if (w.robot == self_id_) return false;
  if (!GoodName(w.robot) || !Finite(w.x) || !Finite(w.y) || !Finite(w.yaw) || !GoodNames(w.members) ||
      !Printable(w.state) || !Printable(w.task_id) || w.incarnation < 0) {
    Drop(kChannel, "heartbeat");
    return false;
  }
  HeartbeatMessage m;
  m.utime_us = w.utime;
  m.robot = w.robot;
  m.state = w.state;
  m.task_id = w.task_id;
  m.members = w.members;
  m.x = w.x;
  m.y = w.y;
  m.yaw = w.yaw;
  m.localized = w.localized;
  m.messages_sent = w.messages_sent;
  m.messages_received = w.messages_received;
  m.messages_dropped = w.messages_dropped;
  m.messages_resent = w.messages_resent;
  m.incarnation = w.incarnation;
  if (!sink_) return false;
  sink_->OnHeartbeat(m, now_s);
  return true;
}

#undef IQ_DECODE

WireMessage WireCodec::Encode(const InfoMessage& m) {
  iq_lcm::info_instance_t w{};
  w.utime = m.utime_us;
  w.source_robot = m.source;
  w.type_label = m.info.type;
  w.referents = ToWire(m.info);
  w.num_referents = static_cast<int16_t>(w.referents.size());
  w.quality = m.quality;
  w.payload = m.payload;
  w.payload_size = static_cast<int32_t>(w.payload.size());
  w.request_id = m.request_id;
  w.cost = m.cost;
  w.members = m.members;
  w.num_members = static_cast<int16_t>(w.members.size());
  return Bytes(kInfoChannel, w);
}

WireMessage WireCodec::Encode(const RequestMessage& m) {
  iq_lcm::info_request_t w{};
  w.utime = m.utime_us;
  w.requester = m.requester;
  w.request_id = m.request_id;
  w.type_label = m.info.type;
  w.referents = ToWire(m.info);
  w.num_referents = static_cast<int16_t>(w.referents.size());
  w.targets = m.targets;
  w.num_targets = static_cast<int16_t>(w.targets.size());
  w.expiry_s = m.expiry_s;
  w.hops = static_cast<int16_t>(m.hops);
  return Bytes(kRequestChannel, w);
}

WireMessage WireCodec::Encode(const SetupMessage& m) {
  iq_lcm::coalition_setup_t w{};
  w.utime = m.utime_us;
  w.sender = m.sender;
  w.receiver = m.receiver;
  w.setup_id = m.setup_id;
  w.kind = static_cast<int8_t>(m.kind);
  w.task_id = m.task_id;
  w.ms_name = m.ms_name;
  for (const auto& x : m.items) w.items.push_back(KeyToWire(x));
  w.num_items = static_cast<int16_t>(w.items.size());
  w.quality = m.quality;
  w.solution = SolutionToWire(m.solution);
  w.num_nodes = static_cast<int16_t>(w.solution.size());
  return Bytes(kSetupChannel, w);
}

WireMessage WireCodec::Encode(const HeartbeatMessage& m) {
  iq_lcm::heartbeat_t w{};
  w.utime = m.utime_us;
  w.robot = m.robot;
  w.state = m.state;
  w.task_id = m.task_id;
  w.members = m.members;
  w.num_members = static_cast<int16_t>(w.members.size());
  w.x = m.x;
  w.y = m.y;
  w.yaw = m.yaw;
  w.localized = m.localized;
  w.messages_sent = m.messages_sent;
  w.messages_received = m.messages_received;
  w.messages_dropped = m.messages_dropped;
  w.messages_resent = m.messages_resent;
  w.incarnation = m.incarnation;
  return Bytes(kHeartbeatChannel, w);
}

}  // namespace iq::agent

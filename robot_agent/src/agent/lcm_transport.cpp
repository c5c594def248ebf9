#include "iq/agent/lcm_transport.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cmath>

#include "iq_lcm/coalition_setup_t.hpp"
#include "iq_lcm/heartbeat_t.hpp"
#include "iq_lcm/info_instance_t.hpp"
#include "iq_lcm/info_request_t.hpp"

namespace iq::agent {

namespace {

std::vector<iq_lcm::referent_t> ToWire(const InformationInstance& x) {
  std::vector<iq_lcm::referent_t> out;
  for (const auto& r : x.referents) {
    iq_lcm::referent_t w;
    w.instantiated = r.instantiated;
    w.name = r.name;
    out.push_back(w);
  }
  return out;
}

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

struct LcmTransport::Impl {
  Impl(const std::string& url, std::string self, TypeRegistry t)
      : lcm(url), self_id(std::move(self)), types(std::move(t)) {}
  lcm::LCM lcm;
  std::string self_id;
  TypeRegistry types;
  MessageSink* sink{nullptr};
  double now_s{0.0};
  int64_t sent{0}, received{0}, dropped{0};
  std::map<std::string, int64_t> dropped_by_reason;

  void Drop(const std::string& why) {
    ++dropped;
    ++dropped_by_reason[why];
  }

  /// Validates a wire instance against the type table; returns false and counts when bad.
  bool FromWire(const std::string& label, int16_t n, const std::vector<iq_lcm::referent_t>& refs,
                InformationInstance& out) {
    auto t = types.Find(label);
    if (!t) { Drop("unknown type"); return false; }
    if (n != t->arity || static_cast<int>(refs.size()) != n) { Drop("arity"); return false; }
    out.type = label;
    out.referents.clear();
    for (const auto& r : refs) {
      if (r.name.empty() || r.name.size() > 64) { Drop("referent"); return false; }
      const Referent parsed = ParseReferent(r.name);
      if (parsed.instantiated != r.instantiated) { Drop("referent"); return false; }
      out.referents.push_back(r.instantiated ? Referent::Entity(r.name) : Referent::Variable(r.name));
    }
    return true;
  }

  template <typename T>
  bool Decode(const lcm::ReceiveBuffer* rbuf, T& msg) {
    ++received;
    if (msg.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) {
      Drop("decode");
      return false;
    }
    return true;
  }

  void OnInfo(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    iq_lcm::info_instance_t w;
    if (!Decode(rbuf, w) || w.source_robot == self_id) return;
    InfoMessage m;
    if (!FromWire(w.type_label, w.num_referents, w.referents, m.info)) return;
    if (!m.info.FullyInstantiated()) { Drop("not instantiated"); return; }
    if (!Finite(w.quality) || w.quality < 0 || w.quality > 1 || !Finite(w.cost) || w.cost < 0) {
      Drop("nan");
      return;
    }
    for (double v : w.payload)
      if (!Finite(v)) { Drop("nan"); return; }
    if (w.source_robot.empty()) { Drop("sender"); return; }
    m.utime_us = w.utime;
    m.source = w.source_robot;
    m.quality = w.quality;
    m.payload = w.payload;
    m.request_id = w.request_id;
    m.cost = w.cost;
    m.members = w.members;
    if (sink) sink->OnInfo(m, now_s);
  }

  void OnRequest(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    iq_lcm::info_request_t w;
    if (!Decode(rbuf, w) || w.requester == self_id) return;
    RequestMessage m;
    if (!FromWire(w.type_label, w.num_referents, w.referents, m.info)) return;
    if (!Finite(w.expiry_s) || w.expiry_s <= 0 || w.expiry_s > 3600 || w.requester.empty()) {
      Drop("request");
      return;
    }
    m.utime_us = w.utime;
    m.requester = w.requester;
    m.request_id = w.request_id;
    m.targets = w.targets;
    m.expiry_s = w.expiry_s;
    m.hops = w.hops;
    if (sink) sink->OnRequest(m, now_s);
  }

  void OnSetup(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    iq_lcm::coalition_setup_t w;
    if (!Decode(rbuf, w) || w.sender == self_id) return;
    if (w.kind < 0 || w.kind > 3 || w.sender.empty() || !Finite(w.quality)) {
      Drop("setup");
      return;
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
    for (const auto& item : w.items) {
      try {
        InformationInstance x = ParseInstance(item, &types);
        m.items.push_back(std::move(x));
      } catch (const std::exception&) {
        Drop("setup item");
        return;
      }
    }
    if (sink) sink->OnSetup(m, now_s);
  }

  void OnHeartbeat(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    iq_lcm::heartbeat_t w;
    if (!Decode(rbuf, w) || w.robot == self_id) return;
    if (w.robot.empty() || !Finite(w.x) || !Finite(w.y) || !Finite(w.yaw)) {
      Drop("heartbeat");
      return;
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
    if (sink) sink->OnHeartbeat(m, now_s);
  }
};

LcmTransport::LcmTransport(const std::string& url, std::string self_id, TypeRegistry types)
    : impl_(std::make_unique<Impl>(url, std::move(self_id), std::move(types))) {
  if (!impl_->lcm.good()) return;
  impl_->lcm.subscribe(kInfoChannel, &Impl::OnInfo, impl_.get());
  impl_->lcm.subscribe(kRequestChannel, &Impl::OnRequest, impl_.get());
  impl_->lcm.subscribe(kSetupChannel, &Impl::OnSetup, impl_.get());
  impl_->lcm.subscribe(kHeartbeatChannel, &Impl::OnHeartbeat, impl_.get());
}

LcmTransport::~LcmTransport() = default;

bool LcmTransport::good() const { return impl_->lcm.good(); }
void LcmTransport::SetSink(MessageSink* sink) { impl_->sink = sink; }
int LcmTransport::fileno() const { return impl_->lcm.getFileno(); }

int LcmTransport::Handle(int timeout_ms, double now_s) {
  impl_->now_s = now_s;
  int handled = 0;
  int r = impl_->lcm.handleTimeout(timeout_ms);
  // At most a bounded batch per call, so a flood cannot starve the caller's loop.
  while (r > 0 && ++handled < 256) r = impl_->lcm.handleTimeout(0);
  return r < 0 ? -1 : handled;
}

void LcmTransport::Send(const InfoMessage& m) {
  iq_lcm::info_instance_t w;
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
  impl_->lcm.publish(kInfoChannel, &w);
  ++impl_->sent;
}

void LcmTransport::Send(const RequestMessage& m) {
  iq_lcm::info_request_t w;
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
  impl_->lcm.publish(kRequestChannel, &w);
  ++impl_->sent;
}

void LcmTransport::Send(const SetupMessage& m) {
  iq_lcm::coalition_setup_t w;
  w.utime = m.utime_us;
  w.sender = m.sender;
  w.receiver = m.receiver;
  w.setup_id = m.setup_id;
  w.kind = static_cast<int8_t>(m.kind);
  w.task_id = m.task_id;
  w.ms_name = m.ms_name;
  for (const auto& x : m.items) w.items.push_back(x.ToString());
  w.num_items = static_cast<int16_t>(w.items.size());
  w.quality = m.quality;
  impl_->lcm.publish(kSetupChannel, &w);
  ++impl_->sent;
}

void LcmTransport::Send(const HeartbeatMessage& m) {
  iq_lcm::heartbeat_t w;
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
  impl_->lcm.publish(kHeartbeatChannel, &w);
  ++impl_->sent;
}

int64_t LcmTransport::sent() const { return impl_->sent; }
int64_t LcmTransport::received() const { return impl_->received; }
int64_t LcmTransport::dropped() const { return impl_->dropped; }
const std::map<std::string, int64_t>& LcmTransport::dropped_by_reason() const {
  return impl_->dropped_by_reason;
}

}  // namespace iq::agent

#include "iq/agent/lcm_transport.hpp"

#include <lcm/lcm-cpp.hpp>

namespace iq::agent {

struct LcmTransport::Impl {
  Impl(const std::string& url, std::string self, TypeRegistry t) : lcm(url), codec(std::move(self), std::move(t)) {}
  lcm::LCM lcm;
  WireCodec codec;
  double now_s{0.0};
  int64_t sent{0};

  std::unique_ptr<net::FaultyLink> link;  ///< message faults on receive, if any

  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    if (link) {
      link->Arrive(channel, static_cast<const uint8_t*>(rbuf->data), rbuf->data_size, now_s);
      return;
    }
    codec.Dispatch(channel, rbuf->data, rbuf->data_size, now_s);
  }
  int DeliverDue() {
    if (!link) return 0;
    int n = 0;
    for (const auto& d : link->TakeDue(now_s)) {
      codec.Dispatch(d.channel, d.bytes.data(), d.bytes.size(), now_s);
      ++n;
    }
    return n;
  }
  void Publish(const WireMessage& w) {
    const std::vector<uint8_t> bytes = codec.Seal(w);  // the envelope with a key, else w.bytes
    lcm.publish(w.channel, bytes.data(), static_cast<unsigned int>(bytes.size()));
    ++sent;
  }
};

LcmTransport::LcmTransport(const std::string& url, std::string self_id, TypeRegistry types)
    : impl_(std::make_unique<Impl>(url, std::move(self_id), std::move(types))) {
  if (!impl_->lcm.good()) return;
  for (const char* channel : {kInfoChannel, kRequestChannel, kSetupChannel, kHeartbeatChannel})
    impl_->lcm.subscribe(channel, &Impl::OnMessage, impl_.get());
}

LcmTransport::~LcmTransport() = default;

bool LcmTransport::good() const { return impl_->lcm.good(); }
void LcmTransport::SetSink(MessageSink* sink) { impl_->codec.SetSink(sink); }
int LcmTransport::fileno() const { return impl_->lcm.getFileno(); }

int LcmTransport::Handle(int timeout_ms, double now_s) {
  impl_->now_s = now_s;
  int handled = 0;
  int r = impl_->lcm.handleTimeout(timeout_ms);
  // At most a bounded batch per call, so a flood cannot starve the caller's loop.
  while (r > 0 && ++handled < 256) r = impl_->lcm.handleTimeout(0);
  if (r < 0) return -1;
  impl_->DeliverDue();
  return handled;
}

void LcmTransport::SetFaults(const net::NetFaults& faults) {
  impl_->link = faults.active() ? std::make_unique<net::FaultyLink>(faults) : nullptr;
}

void LcmTransport::SetAuth(const net::Authenticator::Options& options) { impl_->codec.SetAuth(options); }
const net::AuthCounts& LcmTransport::auth_counts() const { return impl_->codec.auth_counts(); }
bool LcmTransport::authenticated() const { return impl_->codec.authenticated(); }

net::NetFaultCounts LcmTransport::fault_counts() const { return impl_->link ? impl_->link->counts() : net::NetFaultCounts{}; }

void LcmTransport::Send(const InfoMessage& m) { impl_->Publish(WireCodec::Encode(m)); }
void LcmTransport::Send(const RequestMessage& m) { impl_->Publish(WireCodec::Encode(m)); }
void LcmTransport::Send(const SetupMessage& m) { impl_->Publish(WireCodec::Encode(m)); }
void LcmTransport::Send(const HeartbeatMessage& m) { impl_->Publish(WireCodec::Encode(m)); }

int64_t LcmTransport::sent() const { return impl_->sent; }
int64_t LcmTransport::received() const { return impl_->codec.received(); }
int64_t LcmTransport::dropped() const { return impl_->codec.dropped(); }
const std::map<std::string, int64_t>& LcmTransport::dropped_by_reason() const {
  return impl_->codec.dropped_by_reason();
}
const std::map<std::string, std::map<std::string, int64_t>>& LcmTransport::dropped_by_channel() const {
  return impl_->codec.dropped_by_channel();
}

}  // namespace iq::agent

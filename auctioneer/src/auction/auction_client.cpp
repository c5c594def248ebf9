#include "iq/auction/auction_client.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

namespace iq::auction {

namespace {

std::int64_t NowMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

struct AuctionClient::Impl {
  Impl(const std::string& url, Options o)
      : options(std::move(o)),
        auth(net::Authenticator::Options{options.auth_key, options.robot_id, options.auth_window_s,
                                         options.clock_us ? options.clock_us() : -1}) {
    options.faults.Validate();
    if (options.faults.active()) link = std::make_unique<net::FaultyLink>(options.faults);
    if (!options.publish) lcm = std::make_unique<lcm::LCM>(url);
  }

  std::unique_ptr<lcm::LCM> lcm;  ///< null with Options::publish
  Options options;
  std::function<void(const Announcement&)> on_announce;
  std::function<void(const Assignment&)> on_assign;
  std::function<void(const ImsPlan&)> on_plan;
  std::vector<Announcement> announcements;
  std::vector<Assignment> assignments;
  std::vector<ImsPlan> plans;
  std::optional<Assignment> current;
  /// (task, auction id) of the tasks whose end this robot saw or sent: an assignment of one of
  /// them again (a restarted auctioneer re-sends what it has not seen end) is passed on but does
  /// not make the robot busy.
  std::set<std::pair<std::string, int>> ended;
  void End() {
    if (!current) return;
    ended.insert({current->task_id, current->auction_id});
    current.reset();
  }
  std::int64_t received{0};
  std::int64_t sent{0};
  DropCounter dropped;
  std::unique_ptr<net::FaultyLink> link;  ///< injected faults on receive, if any
  net::Authenticator auth;
  std::int64_t AuthNowNs() const { return options.clock_us ? options.clock_us() * 1000 : net::WallNs(); }

  double NowS() const { return static_cast<double>(Utime()) * 1e-6; }
  /// Everything received comes here: through the faulty link when there is one, else handled.
  void Route(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    if (link) {
      link->Arrive(channel, static_cast<const std::uint8_t*>(rbuf->data), rbuf->data_size, NowS());
      return;
    }
    Dispatch(channel, rbuf);
  }
  void Dispatch(const std::string& channel, const lcm::ReceiveBuffer* raw) {
    const char* ours = channel == kAnnounceChannel ? kAnnounceChannel
                       : channel == kAssignChannel ? kAssignChannel
                       : channel == kStatusChannel ? kStatusChannel
                       : channel == kImsPlanChannel ? kImsPlanChannel
                                                    : nullptr;
    if (!ours) return;
    // Authentication after the injected faults (the radio), before decoding.
    const net::Opened o = auth.Unwrap(channel, raw->data, raw->data_size, AuthNowNs() / 1000);
    if (!o.ok) {
      ++received;
      dropped.Drop(ours, o.reason);
      return;
    }
    lcm::ReceiveBuffer opened = *raw;
    opened.data = const_cast<std::uint8_t*>(o.payload);
    opened.data_size = static_cast<std::uint32_t>(o.size);
    const lcm::ReceiveBuffer* rbuf = &opened;
    if (channel == kAnnounceChannel) OnAnnounceMsg(rbuf, channel);
    else if (channel == kAssignChannel) OnAssignMsg(rbuf, channel);
    else if (channel == kStatusChannel) OnStatusMsg(rbuf, channel);
    else if (channel == kImsPlanChannel) OnPlanMsg(rbuf, channel);
  }
  /// Hands on what the faulty link holds that is due now; returns how many.
  int DeliverDue() {
    if (!link) return 0;
    int n = 0;
    for (auto& d : link->TakeDue(NowS())) {
      lcm::ReceiveBuffer rbuf{};
      rbuf.data = d.bytes.data();
      rbuf.data_size = static_cast<std::uint32_t>(d.bytes.size());
      rbuf.recv_utime = Utime();
      Dispatch(d.channel, &rbuf);
      ++n;
    }
    return n;
  }

  template <typename T>
  bool Decode(const lcm::ReceiveBuffer* rbuf, const char* channel, T& msg) {
    ++received;
    if (!SafeDecode(rbuf->data, rbuf->data_size, msg)) {
      dropped.Drop(channel, "decode");
      return false;
    }
    return true;
  }

  void OnAnnounceMsg(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    iq_lcm::task_announce_t w{};
    if (!Decode(rbuf, kAnnounceChannel, w)) return;
    const std::string why = ValidateAnnounce(w);
    if (!why.empty()) { dropped.Drop(kAnnounceChannel, why); return; }
    Announcement a;
    a.auction_id = w.auction_id;
    a.task_id = w.task_id;
    a.task_type = w.task_type;
    a.ms_class = w.ms_class;
    a.reward = w.reward;
    a.goal_x = w.goal_x;
    a.goal_y = w.goal_y;
    a.target = w.target;
    a.bid_deadline_s = w.bid_deadline_s;
    a.phase = w.ims ? Phase::kIms : Phase::kEasy;
    a.parent_task_id = w.parent_task_id;
    for (const auto& e : w.missing) a.missing.push_back(*ParseMissingInfo(e));
    if (on_announce) on_announce(a);
    else if (options.queue_when_no_callback) announcements.push_back(std::move(a));
  }

  void OnAssignMsg(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    iq_lcm::task_assign_t w{};
    if (!Decode(rbuf, kAssignChannel, w)) return;
    const std::string why = ValidateAssign(w);
    if (!why.empty()) { dropped.Drop(kAssignChannel, why); return; }
    Assignment a;
    a.auction_id = w.auction_id;
    a.task_id = w.task_id;
    a.winner = w.winner;
    a.members = w.members;
    a.utility = w.utility;
    a.i_lead = w.winner == options.robot_id;
    a.i_am_member = std::find(w.members.begin(), w.members.end(), options.robot_id) != w.members.end();
    if (a.i_am_member && !ended.count({a.task_id, a.auction_id})) current = a;
    // The auction this robot's task came from, now with no winner: the auctioneer took the task
    // back (its winner restarted, and its new run knows nothing of it). This robot is free.
    else if (current && w.winner.empty() && current->task_id == w.task_id && current->auction_id == w.auction_id) End();
    if (on_assign) on_assign(a);
    else if (options.queue_when_no_callback) assignments.push_back(std::move(a));
  }

  void OnStatusMsg(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    iq_lcm::task_status_t w{};
    if (!Decode(rbuf, kStatusChannel, w)) return;
    const std::string why = ValidateStatus(w);
    if (!why.empty()) { dropped.Drop(kStatusChannel, why); return; }
    // The leader's end of the task frees its members too.
    if (current && current->task_id == w.task_id && current->winner == w.robot &&
        w.status != iq_lcm::task_status_t::STARTED) {
      End();
    }
  }

  void OnPlanMsg(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    iq_lcm::ims_plan_t w{};
    if (!Decode(rbuf, kImsPlanChannel, w)) return;
    const std::string why = ValidatePlan(w);
    if (!why.empty()) { dropped.Drop(kImsPlanChannel, why); return; }
    ImsPlan p;
    p.task_id = w.task_id;
    for (const auto& s : w.steps) p.steps.push_back(PlanStep{s.step_id, s.task_id, s.robot, s.after});
    if (on_plan) on_plan(p);
    else if (options.queue_when_no_callback) plans.push_back(std::move(p));
  }

  std::int64_t Utime() const { return options.clock_us ? options.clock_us() : NowMicros(); }

  template <typename T>
  void Send(const char* channel, const T& m) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    if (auth.keyed()) bytes = auth.Wrap(channel, bytes.data(), bytes.size(), AuthNowNs());
    if (options.publish) options.publish(channel, bytes);
    else lcm->publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size()));
    ++sent;
  }

  void Publish(iq_lcm::bid_t& b) {
    FixCounts(b);
    Send(kBidChannel, b);
  }
};

AuctionClient::AuctionClient(const std::string& lcm_url, Options options) {
  if (options.robot_id.empty()) throw std::invalid_argument("AuctionClient: empty robot id");
  impl_ = std::make_unique<Impl>(lcm_url, std::move(options));
  if (!impl_->lcm || !impl_->lcm->good()) return;
  for (const char* channel : {kAnnounceChannel, kAssignChannel, kStatusChannel, kImsPlanChannel})
    impl_->lcm->subscribe(channel, &Impl::Route, impl_.get());
}

AuctionClient::~AuctionClient() = default;

bool AuctionClient::good() const { return !impl_->lcm || impl_->lcm->good(); }
const std::string& AuctionClient::robot_id() const { return impl_->options.robot_id; }

int AuctionClient::Handle(int timeout_ms) {
  if (!good()) return -1;
  if (!impl_->lcm) return impl_->DeliverDue();  // Options::publish: messages come through Deliver()
  int n = 0;
  // handleTimeout dispatches one message; drain what is already there. With injected faults the
  // wait is short, so that held messages are handed on when due.
  const int wait = impl_->link && impl_->link->pending() > 0 ? std::min(std::max(0, timeout_ms), 5)
                                                             : std::max(0, timeout_ms);
  for (int r = impl_->lcm->handleTimeout(wait); r > 0; r = impl_->lcm->handleTimeout(0)) {
    ++n;
  }
  impl_->DeliverDue();
  return n;
}

int AuctionClient::HandleAll(int timeout_ms) {
  int total = 0;
  for (int n = Handle(timeout_ms); n > 0; n = Handle(timeout_ms)) total += n;
  return total;
}

int AuctionClient::fileno() const { return impl_->lcm && good() ? impl_->lcm->getFileno() : -1; }

void AuctionClient::Deliver(const std::string& channel, const void* data, std::size_t size) {
  lcm::ReceiveBuffer rbuf{};
  rbuf.data = const_cast<void*>(data);
  rbuf.data_size = static_cast<std::uint32_t>(size);
  rbuf.recv_utime = impl_->Utime();
  impl_->Route(&rbuf, channel);
  impl_->DeliverDue();
}

const net::AuthCounts& AuctionClient::auth_counts() const { return impl_->auth.counts(); }
bool AuctionClient::authenticated() const { return impl_->auth.keyed(); }

net::NetFaultCounts AuctionClient::fault_counts() const {
  return impl_->link ? impl_->link->counts() : net::NetFaultCounts{};
}

void AuctionClient::OnAnnounce(std::function<void(const Announcement&)> cb) { impl_->on_announce = std::move(cb); }
void AuctionClient::OnAssign(std::function<void(const Assignment&)> cb) { impl_->on_assign = std::move(cb); }
void AuctionClient::OnPlan(std::function<void(const ImsPlan&)> cb) { impl_->on_plan = std::move(cb); }

std::vector<Announcement> AuctionClient::TakeAnnouncements() { return std::exchange(impl_->announcements, {}); }
std::vector<Assignment> AuctionClient::TakeAssignments() { return std::exchange(impl_->assignments, {}); }
std::vector<ImsPlan> AuctionClient::TakePlans() { return std::exchange(impl_->plans, {}); }

bool AuctionClient::Bid(const Announcement& a, std::vector<std::string> members, double cost,
                        double quality) {
  if (!std::isfinite(cost) || cost < 0.0 || !(quality >= 0.0 && quality <= 1.0)) return false;
  const std::string& self = impl_->options.robot_id;
  if (std::find(members.begin(), members.end(), self) == members.end()) members.push_back(self);
  if (static_cast<int>(members.size()) > kMaxMembers) return false;
  const double expected = ExpectedCost(cost, quality, a.task_type);
  if (!std::isfinite(expected)) return false;
  iq_lcm::bid_t b{};
  b.utime = impl_->Utime();
  b.auction_id = a.auction_id;
  b.task_id = a.task_id;
  b.robot = self;
  b.members = std::move(members);
  b.cost = cost;
  b.quality = quality;
  b.expected_cost = expected;
  b.reward = a.reward;
  FixCounts(b);
  if (!ValidateBid(b).empty()) return false;
  impl_->Publish(b);
  return true;
}

bool AuctionClient::RequestInformation(const Announcement& a, const std::vector<MissingInfo>& missing) {
  if (missing.empty() || static_cast<int>(missing.size()) > kMaxMissing) return false;
  iq_lcm::bid_t b{};
  b.utime = impl_->Utime();
  b.auction_id = a.auction_id;
  b.task_id = a.task_id;
  b.robot = impl_->options.robot_id;
  b.cost = 0.0;
  b.quality = 0.0;
  b.expected_cost = 0.0;
  b.reward = a.reward;
  for (const auto& m : missing) {
    if (!ParseMissingInfo(m.Encode())) return false;
    b.missing.push_back(m.Encode());
  }
  FixCounts(b);
  if (!ValidateBid(b).empty()) return false;
  impl_->Publish(b);
  return true;
}

void AuctionClient::ReportStatus(const std::string& task_id, int8_t status, double progress,
                                 const std::string& detail) {
  iq_lcm::task_status_t s{};
  s.utime = impl_->Utime();
  s.task_id = task_id;
  s.robot = impl_->options.robot_id;
  s.status = status;
  s.progress = progress;
  s.detail = detail;
  impl_->Send(kStatusChannel, s);
  if (status != iq_lcm::task_status_t::STARTED && impl_->current && impl_->current->task_id == task_id) {
    impl_->End();
  }
}

double AuctionClient::ExpectedCost(double cost, double quality, const std::string& task_type) const {
  return impl_->options.success.ExpectedCost(cost, quality, task_type);
}

const SuccessModel& AuctionClient::success_model() const { return impl_->options.success; }
std::optional<Assignment> AuctionClient::current_task() const { return impl_->current; }
std::int64_t AuctionClient::received() const { return impl_->received; }
std::int64_t AuctionClient::sent() const { return impl_->sent; }
const DropCounter& AuctionClient::dropped() const { return impl_->dropped; }

}  // namespace iq::auction

#include "iq/exec/auction_session.hpp"

#include <ostream>
#include <utility>

namespace iq::exec {

AuctionSession::AuctionSession(agent::TaskBidder& bidder, TaskSession& session, Options options, std::ostream* log)
    : bidder_(bidder), session_(session), options_(std::move(options)), log_(log) {}

void AuctionSession::BeforeStep(double now_s, double t0_s) {
  if (now_s - t0_s < options_.start_delay_s) {
    bidder_.Discard();  // still warming up its sensing: the task comes again
    return;
  }
  bidder_.Step(now_s);
  const auto& lead = bidder_.leading();
  const auto* a = bidder_.leading_announcement() ? &*bidder_.leading_announcement() : nullptr;
  if (!lead || !a || (session_.assigned() && session_.task()->task_id == lead->task_id)) return;
  // Won a task: execute it with the coalition it bid (Alg. 12, then Alg. 7).
  const std::string& self = bidder_.robot_id();
  MsTask t;
  t.task_id = a->task_id;
  t.ms_class = a->ms_class;
  t.goal = Eigen::Vector2d(a->goal_x, a->goal_y);
  t.goal_entity = options_.goal_entity;
  t.tolerance = options_.goal_tolerance;
  // An IMS task (Sec. 6.1.2): find one of the entities of the alternatives this robot bid for.
  const bool ims = !a->parent_task_id.empty() && !a->missing.empty();
  if (ims) {
    t.find_entities = bidder_.ims_entities();
    t.search_time_s = options_.search_time_s;
    t.search_omega = options_.search_omega;
  }
  try {
    session_.Assign(t);
  } catch (const std::exception& e) {
    // It won what it cannot execute: FAILED with the reason, never DONE (a DONE would satisfy
    // the preconditions of the tasks that wait on this one).
    if (log_) *log_ << "[" << self << "] cannot execute " << t.task_id << ": " << e.what() << "\n";
    session_.Reset();
    bidder_.ReportFailed(now_s, std::string("cannot execute: ") + e.what());
    return;
  }
  ++won_;
  end_reported_ = false;
  waiting_since_s_ = -1.0;
  if (log_) {
    *log_ << "[" << self << "] won " << t.task_id << " (" << t.ms_class << ") with";
    for (const auto& m : lead->members) *log_ << " " << m;
    *log_ << "\n";
  }
  if (ims) {
    // Its coalition is its own sensors: searched for now (no coalition was bid).
    if (log_) {
      *log_ << "[" << self << "] executes the IMS " << t.ms_class << " for " << a->parent_task_id << ", looking for";
      for (const auto& e : t.find_entities) *log_ << " " << e;
      *log_ << "\n";
    }
    session_.Start(now_s, {{"auction_id", lead->auction_id}, {"parent", a->parent_task_id}});
  } else {
    session_.StartWithCoalition(now_s, {{"auction_id", lead->auction_id}});
  }
}

void AuctionSession::AfterStep(double now_s, const ExecutionStep& s) {
  if (!session_.assigned() || !bidder_.leading()) return;
  const std::string& self = bidder_.robot_id();
  if (session_.finished() && !end_reported_) {
    end_reported_ = true;
    const IqExecutor& x = *session_.executor();
    if (x.failed()) bidder_.ReportFailed(now_s, x.failure());
    else bidder_.ReportDone(now_s, x.result().empty() ? "at goal" : "found: " + x.result());  // frees the robot and its helpers for the next task
    session_.Reset();  // the robot helps teammates again (MS^Delta) until it wins another task
    return;
  }
  if (s.action != Alg7Action::kWaiting) {
    waiting_since_s_ = -1.0;
  } else if (waiting_since_s_ < 0) {
    waiting_since_s_ = now_s;
  } else if (now_s - waiting_since_s_ >= options_.release_after_s) {
    // The coalition broke and neither relaxation nor a new search found another: give the task
    // back so that the auctioneer announces it again (Sec. 4.2, Alg. 11).
    if (log_)
      *log_ << "[" << self << "] t=" << now_s << " gives " << session_.task()->task_id << " back after "
            << now_s - waiting_since_s_ << " s without a coalition\n";
    bidder_.Release(now_s, "no coalition");
    session_.Reset();
    waiting_since_s_ = -1.0;
  }
}

}  // namespace iq::exec

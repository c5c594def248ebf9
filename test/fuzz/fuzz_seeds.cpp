/// @file
/// fuzz_seeds OUT_DIR: writes the seed corpora of the LCM fuzz targets (test/fuzz/corpus/),
/// one directory per target, each file a valid message as production encodes it. Deterministic
/// (utime 0), so `fuzz_seeds_reproduce` can check the committed seeds against the wire format.

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "fuzz_auction.hpp"
#include "iq/agent/wire_codec.hpp"
#include "iq/net/auth.hpp"
#include "iq_lcm/ground_truth_t.hpp"
#include "iq_lcm/heartbeat_t.hpp"

namespace fs = std::filesystem;
using namespace iq;

namespace {

void Put(const fs::path& dir, const std::string& name, const std::vector<uint8_t>& bytes) {
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void Agent(const fs::path& root) {
  using namespace iq::agent;
  InfoMessage info;
  info.source = "r4";
  info.info = ParseInstance("F_R(r4, r1)");
  info.quality = 0.8;
  info.payload = {1.0, 0.5, 0.1, 0.01, 0.0, 0.0, 0.01, 0.0, 0.01};
  info.request_id = 1;
  info.cost = 2.0;
  info.members = {"r4"};
  Put(root / "agent_info", "f_r.bin", WireCodec::Encode(info).bytes);
  info.info = ParseInstance("F_G(r4)");
  info.payload = {3.0, -1.0, 0.2};
  Put(root / "agent_info", "f_g.bin", WireCodec::Encode(info).bytes);

  RequestMessage req;
  req.requester = "r2";
  req.request_id = 3;
  req.info = ParseInstance("F_G(r1)");
  req.expiry_s = 5.0;
  Put(root / "agent_request", "f_g.bin", WireCodec::Encode(req).bytes);
  req.info = ParseInstance("F_R(X, r2)");
  req.targets = {"r1", "r4"};
  req.hops = 1;
  Put(root / "agent_request", "f_r_var.bin", WireCodec::Encode(req).bytes);

  SetupMessage s;
  s.sender = "r2";
  s.receiver = "r1";
  s.setup_id = 7;
  s.kind = SetupMessage::Kind::kRequest;
  s.task_id = "t_r2";
  s.ms_name = "goto";
  s.items = {ParseInstance("F_G(r1)")};
  s.quality = 0.9;
  SolutionTree cs;
  SolutionNode root_node;
  root_node.kind = SchemaKind::kCsRoot;
  root_node.schema = "cs";
  root_node.info = ParseInstance("F_G(r1)");
  root_node.children = {1};
  SolutionNode leaf;
  leaf.kind = SchemaKind::kEsEps;
  leaf.schema = "gps";
  leaf.info = ParseInstance("F_G(r1)");
  cs.nodes = {root_node, leaf};
  s.solution = {cs};
  Put(root / "agent_setup", "request.bin", WireCodec::Encode(s).bytes);
  s.kind = SetupMessage::Kind::kAccept;
  s.solution.clear();
  Put(root / "agent_setup", "accept.bin", WireCodec::Encode(s).bytes);
  s.kind = SetupMessage::Kind::kRelease;
  s.items.clear();
  Put(root / "agent_setup", "release.bin", WireCodec::Encode(s).bytes);

  HeartbeatMessage hb;
  hb.robot = "r4";
  hb.state = "executing";
  hb.task_id = "t_r1";
  hb.members = {"r1", "r4"};
  hb.x = 1.0;
  hb.y = -2.0;
  hb.yaw = 0.5;
  hb.localized = true;
  hb.messages_sent = 10;
  hb.messages_received = 12;
  hb.incarnation = 1766052000123456;  // wall-clock us at the robot's start (docs/robot_restarts.md)
  Put(root / "agent_heartbeat", "executing.bin", WireCodec::Encode(hb).bytes);
}

void Auction(const fs::path& root) {
  fuzz::RecordingOutput out;
  auction::Auctioneer a(fuzz::Fig71Tasks(), fuzz::FuzzAuctionOptions(), out, 0.0);
  a.Step(0.0);
  const auto& ann = out.announces;
  Put(root / "auctioneer_bid", "coalition.bin", fuzz::Encode(fuzz::CoalitionBid(ann[0], "r2", {"r2", "r5"}, 5.0, 0.9)));
  Put(root / "auctioneer_bid", "other_task.bin", fuzz::Encode(fuzz::CoalitionBid(ann[1], "r3", {"r3"}, 3.0, 0.6)));
  Put(root / "auctioneer_bid", "request.bin", fuzz::Encode(fuzz::InformationRequest(ann[2], "r3", {"find-entity:F_R(r6,r3)"})));
  const auto bid = fuzz::Encode(fuzz::CoalitionBid(ann[0], "r1", {"r1", "r4"}, 6.0, 0.8));
  a.HandleBid(bid.data(), bid.size(), 0.2);
  a.Step(1.1);
  int k = 0;
  for (const auto& [channel, bytes] : out.sent) {
    const std::string c = channel;
    const std::string n = "msg" + std::to_string(k++) + ".bin";
    if (c == auction::kAnnounceChannel) Put(root / "client_announce", n, bytes);
    if (c == auction::kAssignChannel) Put(root / "client_assign", n, bytes);
  }
  iq_lcm::task_announce_t ims = ann[0];
  ims.ims = true;
  ims.task_id = "t_r1.ims1";
  ims.parent_task_id = "t_r1";
  ims.task_type = "find-entity";
  ims.ms_class = "find-entity";
  ims.missing = {"find-entity:F_R(r4,r1)"};
  auction::FixCounts(ims);
  Put(root / "client_announce", "ims.bin", fuzz::Encode(ims));

  using S = iq_lcm::task_status_t;
  Put(root / "auctioneer_status", "done.bin", fuzz::Encode(fuzz::Status("t_r1", "r1", S::DONE, 0.1, "{\"event\":\"done\"}")));
  Put(root / "auctioneer_status", "started.bin", fuzz::Encode(fuzz::Status("t_r1", "r1", S::STARTED, 2.5, "{\"event\":\"progress\"}")));
  Put(root / "auctioneer_status", "released.bin", fuzz::Encode(fuzz::Status("t_r1", "r1", S::RELEASED, 2.0, "")));
  Put(root / "auctioneer_status", "failed.bin", fuzz::Encode(fuzz::Status("t_r1", "r1", S::FAILED, 2.0, "{\"reason\":\"x\"}")));
  Put(root / "client_status", "done.bin", fuzz::Encode(fuzz::Status("t_r1", "r1", S::DONE, 0.1, "")));
  Put(root / "client_status", "other.bin", fuzz::Encode(fuzz::Status("t_r2", "r2", S::FAILED, 1.0, "")));

  iq_lcm::ims_plan_t plan{};
  plan.task_id = "t_r1";
  iq_lcm::ims_step_t s1{};
  s1.step_id = "s1";
  s1.task_id = "t_r1.ims1";
  s1.robot = "r4";
  iq_lcm::ims_step_t s2{};
  s2.step_id = "s2";
  s2.task_id = "t_r1";
  s2.after = {"s1"};
  s2.num_after = 1;
  plan.steps = {s1, s2};
  auction::FixCounts(plan);
  Put(root / "client_plan", "two_steps.bin", fuzz::Encode(plan));
}

/// A short run.lcm: ground truth of two robots and a goal, a coalition and a done status, heartbeats.
void ReplayLog(const fs::path& root) {
  fs::create_directories(root / "replay_log");
  const std::string path = (root / "replay_log" / "short_run.lcm").string();
  fs::remove(path);
  lcm::LogFile log(path, "w");
  int64_t n = 0;
  auto put = [&](const std::string& channel, const std::vector<uint8_t>& bytes, int64_t t_us) {
    lcm::LogEvent ev{};
    ev.eventnum = n++;
    ev.timestamp = t_us;
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(bytes.size());
    ev.data = const_cast<uint8_t*>(bytes.data());
    log.writeEvent(&ev);
  };
  for (int k = 0; k < 3; ++k) {
    iq_lcm::ground_truth_t g{};
    g.utime = k * 500000;
    g.world = "fuzz";
    for (const char* id : {"r1", "r4", "goal"}) {
      g.name.push_back(id);
      g.kind.push_back(std::string(id) == "goal" ? "goal" : "robot");
      g.x.push_back(0.3 * k + (id[0] == 'g' ? 3.0 : 0.0));
      g.y.push_back(id[1] == '4' ? 1.0 : 0.0);
      for (auto* v : {&g.z, &g.qx, &g.qy, &g.qz, &g.yaw, &g.vx, &g.vy, &g.wz}) v->push_back(0.0);
      g.qw.push_back(1.0);
      g.alive.push_back(true);
    }
    g.num_bodies = static_cast<int32_t>(g.name.size());
    put(iq::kGroundTruthChannel, fuzz::Encode(g), g.utime);
    iq_lcm::heartbeat_t h{};
    h.utime = g.utime;
    h.robot = "r1";
    h.state = "executing";
    h.messages_sent = 5 * k;
    h.messages_received = 7 * k;
    h.incarnation = 1766052000123456;
    put(iq::kHeartbeatChannel, fuzz::Encode(h), h.utime);
  }
  using S = iq_lcm::task_status_t;
  put(iq::kStatusChannel, fuzz::Encode(fuzz::Status("t1", "r1", S::STARTED, -1.0, "{\"event\":\"search\",\"ms_class\":\"goto-global\"}")), 0);
  put(iq::kStatusChannel,
      fuzz::Encode(fuzz::Status("t1", "r1", S::STARTED, 2.5,
                                "{\"event\":\"coalition\",\"members\":[\"r1\",\"r4\"],\"cost\":6.0,\"quality\":0.8,"
                                "\"formed_at\":0.5,\"search_started\":0.0,\"feasible\":2,\"executable\":1,\"leaves\":[]}")),
      500000);
  put(iq::kStatusChannel, fuzz::Encode(fuzz::Status("t1", "r1", S::DONE, 0.2, "{\"relaxations\":0}")), 1000000);
}

/// fuzz_auth_open: envelopes sealed with its key (0x42 * 32) at time 1000 µs, and a bare payload.
void Auth(const fs::path& root) {
  using namespace iq::agent;
  net::AuthKey key;
  key.bytes.fill(0x42);
  SetupMessage s;
  s.sender = "r2";
  s.receiver = "r1";
  s.setup_id = 7;
  s.task_id = "t_r2";
  s.ms_name = "goto-global";
  const auto payload = WireCodec::Encode(s).bytes;
  Put(root / "auth_open", "setup.bin", net::Seal(key, "IQ_SETUP", {"r2", 1000000, 1000}, payload.data(), payload.size()));
  Put(root / "auth_open", "empty_payload.bin", net::Seal(key, "IQ_SETUP", {"auctioneer", 1, 1000}, nullptr, 0));
  Put(root / "auth_open", "bare.bin", payload);
}

}  // namespace

int main(int argc, char** argv) {
  fuzz::QuietLogs();
  if (argc != 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::printf("usage: fuzz_seeds OUT_DIR\n"
                "Writes the seed corpora of the LCM fuzz targets (valid messages, utime 0), one\n"
                "directory per target: agent_*, auctioneer_*, client_*, replay_log, auth_open. test/fuzz/corpus/ holds them.\n");
    return argc == 2 ? 0 : 2;
  }
  Agent(argv[1]);
  Auction(argv[1]);
  ReplayLog(argv[1]);
  Auth(argv[1]);
  return 0;
}

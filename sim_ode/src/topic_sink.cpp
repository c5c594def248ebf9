// sim_topic_sink: a C++ subscriber on every camera image and laser scan topic of a running
// sim_ode, for the simulator density benchmark (issue 18, docs/benchmarks.md "Simulator
// density"): it finds the topics on the ROS master, subscribes to each with the real message
// types (so every message is transported and deserialised as a robot's perception node would),
// counts messages and bytes, and on SIGINT/SIGTERM (or after --duration wall seconds) prints,
// and writes as JSON, what each topic delivered per wall second and per simulated second.
// A C++ node, so that the measuring tool is not the bottleneck (rostopic hz is Python).
#include <ros/callback_queue.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

struct TopicCount {
  std::string type;  ///< "image" or "scan"
  long messages{0};
  long long bytes{0};
  double first_stamp{-1}, last_stamp{-1};  ///< header stamps: simulated time
  unsigned checksum{0};                    ///< a byte of each message, so that nothing is skipped
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sim_topic_sink: subscribes to every sensor_msgs/Image and sensor_msgs/LaserScan topic on the\n"
               "ROS master (ROS_MASTER_URI), counts what arrives, and on SIGINT/SIGTERM or after --duration\n"
               "prints messages and bytes per topic type, per wall second and per simulated second."};
  double duration = 0.0, discover_s = 30.0;
  int expect = 0;
  std::string json_path;
  app.add_option("--duration", duration, "stop after this many wall seconds from the first message (0: at a signal)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--expect", expect, "keep looking for topics until this many image and this many scan topics exist")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--discover-timeout", discover_s, "give up looking for the --expect topics after this many wall seconds")
      ->check(CLI::PositiveNumber);
  app.add_option("--json", json_path, "also write the summary as JSON to this file");
  // ROS remappings (name:=value) are for ros::init, not for CLI11.
  std::vector<char*> ros_args{argv[0]}, cli_args{argv[0]};
  for (int i = 1; i < argc; ++i) (std::string(argv[i]).find(":=") != std::string::npos ? ros_args : cli_args).push_back(argv[i]);
  try {
    app.parse(static_cast<int>(cli_args.size()), cli_args.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  int ros_argc = static_cast<int>(ros_args.size());
  ros::init(ros_argc, ros_args.data(), "sim_topic_sink", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  if (!ros::master::check()) {
    std::fprintf(stderr, "sim_topic_sink: no ROS master at %s\n", ros::master::getURI().c_str());
    return 2;
  }
  ros::NodeHandle nh;
  std::map<std::string, TopicCount> counts;
  std::vector<ros::Subscriber> subs;
  using Clock = std::chrono::steady_clock;
  Clock::time_point first_wall{}, last_wall{};
  bool any = false;
  auto note = [&](TopicCount& c, const ros::Time& stamp, size_t bytes, unsigned char byte) {
    const auto now = Clock::now();
    if (!any) first_wall = now;
    any = true;
    last_wall = now;
    ++c.messages;
    c.bytes += static_cast<long long>(bytes);
    c.checksum += byte;
    const double t = stamp.toSec();
    if (c.first_stamp < 0) c.first_stamp = t;
    c.last_stamp = t;
  };
  auto discover = [&]() {
    ros::master::V_TopicInfo topics;
    if (!ros::master::getTopics(topics)) return;
    for (const auto& t : topics) {
      if (counts.count(t.name)) continue;
      if (t.datatype == "sensor_msgs/Image") {
        TopicCount& c = counts[t.name];
        c.type = "image";
        subs.push_back(nh.subscribe<sensor_msgs::Image>(t.name, 4, [&c, &note](const sensor_msgs::Image::ConstPtr& m) {
          note(c, m->header.stamp, m->data.size(), m->data.empty() ? 0 : m->data[m->data.size() / 2]);
        }));
      } else if (t.datatype == "sensor_msgs/LaserScan") {
        TopicCount& c = counts[t.name];
        c.type = "scan";
        subs.push_back(nh.subscribe<sensor_msgs::LaserScan>(t.name, 8, [&c, &note](const sensor_msgs::LaserScan::ConstPtr& m) {
          note(c, m->header.stamp, m->ranges.size() * sizeof(float),
               m->ranges.empty() ? 0 : static_cast<unsigned char>(m->ranges.front() * 10));
        }));
      }
    }
  };
  auto found = [&](const std::string& type) {
    int n = 0;
    for (const auto& [name, c] : counts) n += c.type == type;
    return n;
  };
  const auto start = Clock::now();
  auto last_discover = start - std::chrono::seconds(10);
  while (ros::ok() && !g_stop) {
    const auto now = Clock::now();
    const bool complete = found("image") >= expect && found("scan") >= expect && !counts.empty();
    if (!complete && now - last_discover > std::chrono::milliseconds(250)) {
      discover();
      last_discover = now;
      if (std::chrono::duration<double>(now - start).count() > discover_s && !(found("image") >= expect && found("scan") >= expect)) {
        std::fprintf(stderr, "sim_topic_sink: found %d image and %d scan topics of the %d expected in %.0f s\n",
                     found("image"), found("scan"), expect, discover_s);
        return 3;
      }
    }
    if (any && duration > 0 && std::chrono::duration<double>(now - first_wall).count() >= duration) break;
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  }
  const double wall = any ? std::chrono::duration<double>(last_wall - first_wall).count() : 0.0;
  nlohmann::json out;
  out["wall_s"] = wall;
  std::printf("sim_topic_sink: %.2f wall s from the first message to the last\n", wall);
  for (const std::string type : {"image", "scan"}) {
    long messages = 0;
    long long bytes = 0;
    int topics = 0;
    double min_rate = -1, max_rate = 0, sim_span = 0;
    for (const auto& [name, c] : counts) {
      if (c.type != type) continue;
      ++topics;
      messages += c.messages;
      bytes += c.bytes;
      const double span = c.last_stamp - c.first_stamp;
      sim_span = std::max(sim_span, span);
      const double rate = span > 0 ? (c.messages - 1) / span : 0.0;  // per simulated second
      min_rate = min_rate < 0 ? rate : std::min(min_rate, rate);
      max_rate = std::max(max_rate, rate);
    }
    const double per_wall = wall > 0 ? messages / wall : 0.0;
    std::printf("  %-5s %2d topics, %7ld messages, %8.1f MB, %7.1f messages per wall s, per topic %.2f-%.2f per simulated s\n",
                type.c_str(), topics, messages, bytes / 1e6, per_wall, std::max(0.0, min_rate), max_rate);
    out[type] = {{"topics", topics},
                 {"messages", messages},
                 {"bytes", bytes},
                 {"messages_per_wall_s", per_wall},
                 {"min_rate_per_sim_s", std::max(0.0, min_rate)},
                 {"max_rate_per_sim_s", max_rate},
                 {"sim_span_s", sim_span}};
  }
  if (!json_path.empty()) {
    std::ofstream f(json_path);
    if (!(f << out.dump(2) << "\n")) {
      std::fprintf(stderr, "sim_topic_sink: cannot write %s\n", json_path.c_str());
      return 2;
    }
  }
  return any ? 0 : 1;
}

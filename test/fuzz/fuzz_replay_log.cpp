/// @file
/// libFuzzer target for the LCM log reader of iq_replay and iq_run's report (BuildReport): the
/// fuzzed bytes are a run.lcm; ground truth, task status and heartbeat events are decoded inside
/// SafeDecode, and the report, trajectories.png and timeline.png are made from whatever decodes.
/// BuildReport may refuse the file with its documented std::runtime_error naming the log; any
/// other exception, a crash or a sanitizer report fails the target.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "fuzz_support.hpp"
#include "run_report.hpp"

namespace {

struct Scratch {
  Scratch() {
    char tmpl[] = "/tmp/iq_fuzz_replay_XXXXXX";
    if (!mkdtemp(tmpl)) iq::fuzz::Fail("mkdtemp failed");
    dir = tmpl;
    log = dir + "/run.lcm";
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::string dir, log;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const Scratch s;
  {
    std::FILE* f = std::fopen(s.log.c_str(), "wb");
    if (!f) iq::fuzz::Fail("cannot write " + s.log);
    if (size > 0 && std::fwrite(data, 1, size, f) != size) iq::fuzz::Fail("cannot write " + s.log);
    std::fclose(f);
  }
  try {
    const nlohmann::json r = iq::node::BuildReport(s.log, s.dir + "/out", nullptr, "");
    iq::fuzz::Check(r.contains("undecodable_log_events"), "a report without undecodable_log_events");
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find(s.log) == std::string::npos)
      iq::fuzz::Fail(std::string("a ") + typeid(e).name() + " that does not name the log: " + e.what());
  } catch (const std::exception& e) {
    iq::fuzz::Fail(std::string("unexpected exception ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    iq::fuzz::Fail("unexpected exception of an unknown type");
  }
  return 0;
}

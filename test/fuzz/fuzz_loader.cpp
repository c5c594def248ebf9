/// @file
/// libFuzzer target for one file loader, chosen at compile time (test/fuzz/CMakeLists.txt):
/// the fuzzed bytes are written as a file inside a scratch copy of config/ and loaded through the
/// loader's public function, the one the executables call. The loader may accept the file or
/// throw its documented error, which must name a file; any other exception, a crash or a
/// sanitizer report fails the target.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <typeinfo>

#include "fuzz_support.hpp"
#include "iq/yaml/reader.hpp"

#if defined(IQ_FUZZ_TOLERATE_LOADER_LEAKS)
#include <ios>
#include <yaml-cpp/exceptions.h>
#endif

#if defined(IQ_FUZZ_ROBOT_CONFIG)
#include "iq/core/config.hpp"
#include "iq/yaml/reader.hpp"
#include "iq/core/rule_parser.hpp"
#include "iq/perception/tag_map.h"
#include "robot_config.hpp"
#define IQ_FUZZ_SUBDIR "robots"
#define IQ_FUZZ_FILE "fuzzed.yaml"
#elif defined(IQ_FUZZ_SCENARIO)
#include "report_scene.hpp"
#define IQ_FUZZ_SUBDIR "scenarios"
#define IQ_FUZZ_FILE "fuzzed.yaml"
#elif defined(IQ_FUZZ_WORLD)
#include "iq/perception/tag_map.h"
#include "iq/sim/world.h"
#define IQ_FUZZ_SUBDIR "worlds"
#define IQ_FUZZ_FILE "fuzzed.yaml"
#elif defined(IQ_FUZZ_TAG_MAP)
#include "iq/perception/tag_map.h"
#define IQ_FUZZ_SUBDIR "tags"
#define IQ_FUZZ_FILE "fuzzed.yaml"
#elif defined(IQ_FUZZ_TASKS)
#include <stdexcept>
#include "iq/auction/task_file.hpp"
#define IQ_FUZZ_SUBDIR "tasks"
#define IQ_FUZZ_FILE "fuzzed.yaml"
#elif defined(IQ_FUZZ_RULES)
#include <yaml-cpp/yaml.h>
#include "iq/core/config.hpp"
#include "iq/core/rule_parser.hpp"
#define IQ_FUZZ_SUBDIR "rules"
#define IQ_FUZZ_FILE "fuzzed.rules"
#elif defined(IQ_FUZZ_EXPERIMENT)
#include "iq/core/config.hpp"
#include "iq/core/rule_parser.hpp"
#define IQ_FUZZ_SUBDIR "experiments"
#define IQ_FUZZ_FILE "fuzzed.yaml"
#elif defined(IQ_FUZZ_ALLOC_INSTANCE)
#include "iq/alloc/instance_io.hpp"
#define IQ_FUZZ_SUBDIR "alloc"
#define IQ_FUZZ_FILE "fuzzed.json"
#else
#error "define one IQ_FUZZ_<LOADER>"
#endif

namespace {

const iq::fuzz::ConfigScratch& Scratch() {
  static const iq::fuzz::ConfigScratch s(IQ_CONFIG_DIR, IQ_FUZZ_SUBDIR, IQ_FUZZ_FILE);
  return s;
}

void Expected(const std::exception& e, const char* kind) {
  iq::fuzz::CheckNamesAFile(e.what(), Scratch(), IQ_CONFIG_DIR, kind);
}

#if defined(IQ_FUZZ_RULES)
const iq::TypeRegistry& Types() {
  static const iq::TypeRegistry t =
      iq::LoadTypes(iq::yaml::LoadFile(std::string(IQ_CONFIG_DIR) + "/types/navigation.yaml"));
  return t;
}
#endif

void Load(const std::string& path) {
#if defined(IQ_FUZZ_ROBOT_CONFIG)
  (void)iq::node::LoadRobotConfig(path, "");
#elif defined(IQ_FUZZ_SCENARIO)
  (void)iq::node::LoadReportScene(path);
#elif defined(IQ_FUZZ_WORLD)
  (void)iq::sim::LoadWorld(path);
#elif defined(IQ_FUZZ_TAG_MAP)
  (void)iq::perception::LoadTagMap(path);
#elif defined(IQ_FUZZ_TASKS)
  (void)iq::auction::LoadTasks(path);
#elif defined(IQ_FUZZ_RULES)
  (void)iq::LoadRulesFile(path, Types());
#elif defined(IQ_FUZZ_EXPERIMENT)
  (void)iq::LoadReasoningExperiment(path);
#elif defined(IQ_FUZZ_ALLOC_INSTANCE)
  (void)iq::alloc::LoadProblem(path);
#endif
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = Scratch().Write(data, size);
  try {
    Load(path);
  }
  // The loader's documented errors ("clear errors"): expected, if they name a file.
#if defined(IQ_FUZZ_ROBOT_CONFIG)
  catch (const iq::ConfigError& e) { Expected(e, "ConfigError"); }
  catch (const iq::ParseError& e) { Expected(e, "ParseError"); }
  catch (const iq::perception::TagMapError& e) { Expected(e, "TagMapError"); }
#elif defined(IQ_FUZZ_SCENARIO)
  catch (const iq::node::SceneError& e) { Expected(e, "SceneError"); }
#elif defined(IQ_FUZZ_WORLD)
  catch (const iq::sim::WorldError& e) { Expected(e, "WorldError"); }
  catch (const iq::perception::TagMapError& e) { Expected(e, "TagMapError"); }
#elif defined(IQ_FUZZ_TAG_MAP)
  catch (const iq::perception::TagMapError& e) { Expected(e, "TagMapError"); }
#elif defined(IQ_FUZZ_TASKS)
  // LoadTasks documents std::runtime_error "FILE:LINE:COLUMN: problem" or "FILE: problem".
  catch (const std::runtime_error& e) { Expected(e, "std::runtime_error"); }
#elif defined(IQ_FUZZ_RULES)
  catch (const iq::ParseError& e) { Expected(e, "ParseError"); }
#elif defined(IQ_FUZZ_EXPERIMENT)
  catch (const iq::ConfigError& e) { Expected(e, "ConfigError"); }
  catch (const iq::ParseError& e) { Expected(e, "ParseError"); }
#elif defined(IQ_FUZZ_ALLOC_INSTANCE)
  catch (const iq::alloc::InstanceError& e) { Expected(e, "InstanceError"); }
#endif
#if defined(IQ_FUZZ_TOLERATE_LOADER_LEAKS)
  // Known loader bugs, fixed on the yamlreader branch (test/fuzz/CMakeLists.txt,
  // IQ_FUZZ_KNOWN_FAILING): yaml-cpp's own exceptions and a read error of std::ifstream escape
  // instead of the documented error. Tolerated here so that the target still runs in CI for
  // crashes, sanitizer reports and every other exception type.
  catch (const YAML::Exception&) {
  } catch (const std::ios_base::failure&) {
  }
#endif
  catch (const std::exception& e) {
    iq::fuzz::Fail(std::string("unexpected exception ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    iq::fuzz::Fail("unexpected exception of an unknown type");
  }
  return 0;
}

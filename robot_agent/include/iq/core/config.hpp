#pragma once
/// @file
/// Loading of types, robot capabilities and reasoning experiments from YAML, with errors that
/// name the file, line and problem (ConfigError).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "iq/core/schema.hpp"
#include "iq/yaml/error.hpp"
#include "iq/core/solution_space.hpp"

namespace iq {

/// "FILE:LINE: message" for configuration problems: the shared reader's one error type.
using ConfigError = yaml::Error;

/// A reasoning experiment for `iq_reason`: the domain, one robot, and what its MS requires.
struct ReasoningExperiment {
  std::string file;
  TypeRegistry types;
  SchemaCosts costs;
  EntityCatalog entities;
  ReasoningOptions options;
  RobotCapabilities robot;
  Iis require;                  ///< required IIS (may be empty when ms_class is given)
  std::optional<MsClass> ms_class;
  /// With an ms_class: reason on a kernel of the approximated MinIIS (Alg. 6) instead of `require`.
  bool use_min_iis{false};
};

/// Loads an experiment file. Paths inside it are relative to the file. Throws ConfigError or
/// ParseError naming the file and line.
ReasoningExperiment LoadReasoningExperiment(const std::string& path);

/// Loads a type table: a YAML map label -> arity in [0, 8]. Throws ConfigError.
TypeRegistry LoadTypes(const yaml::Node& node);
/// `types:` of a config: a file name (relative to `base_dir`) or the table itself.
TypeRegistry LoadTypesAt(const yaml::Node& node, const std::string& base_dir);

/// Loads a robot's capabilities from a YAML node (`id`, `sensors`, `rules`, `a_priori`,
/// `ms_classes`, `communication`). `base_dir` resolves relative rule-file paths.
RobotCapabilities LoadRobot(const yaml::Node& node, const TypeRegistry& types, const std::string& base_dir);

/// Loads schema costs (`rps`, `es_eps`, `cs`, `ms`, `a_priori`, each >= 0), defaulting to
/// Sec. 7.1.1 (an absent node gives the defaults).
SchemaCosts LoadCosts(const yaml::Node& node);

/// `objects:` of a config: a list of entity names (absent: the catalog's default).
void LoadObjects(const yaml::Node& node, EntityCatalog* entities);

/// `p` relative to `base_dir` unless absolute (lexically normalised).
std::string ResolvePath(const std::string& base_dir, const std::string& p);

}  // namespace iq

#pragma once
/// @file
/// Loading of types, robot capabilities and reasoning experiments from YAML, with errors that
/// name the file, line and problem (ConfigError).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "iq/core/schema.hpp"
#include "iq/core/solution_space.hpp"

namespace YAML {
class Node;
}

namespace iq {

/// "FILE:LINE: message" for configuration problems.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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

/// Loads a type table: a YAML map label -> arity. Throws ConfigError.
TypeRegistry LoadTypes(const YAML::Node& node, const std::string& file);

/// Loads a robot's capabilities from a YAML node (`id`, `sensors`, `rules`, `a_priori`,
/// `ms_classes`, `communication`). `base_dir` resolves relative rule-file paths.
RobotCapabilities LoadRobot(const YAML::Node& node, const TypeRegistry& types,
                            const std::string& file, const std::string& base_dir);

/// Loads schema costs (`rps`, `es_eps`, `cs`, `ms`, `a_priori`), defaulting to Sec. 7.1.1.
SchemaCosts LoadCosts(const YAML::Node& node, const std::string& file);

/// Reads a YAML file; throws ConfigError with the parser's line on a syntax error.
YAML::Node ReadYamlFile(const std::string& path);

/// Throws ConfigError if `node` has keys outside `allowed`.
void CheckKeys(const YAML::Node& node, const std::vector<std::string>& allowed,
               const std::string& file, const std::string& where);

/// "FILE:LINE" of a node (1-based line).
std::string Where(const YAML::Node& node, const std::string& file);

}  // namespace iq

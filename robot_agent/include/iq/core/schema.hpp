#pragma once
/// @file
/// Schemas of IQ-ASyMTRe (Sec. 3.1, 3.2): environmental sensors with their perceptual schemas
/// (ES-EPS pairs), reduction perceptual schemas (RPS), motor schemas (MS) and communication
/// schemas (CS), their costs, and what one robot has of them.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "iq/core/information.hpp"
#include "iq/core/rule_parser.hpp"

namespace iq {

/// The kinds of schema nodes in a solution space (Sec. 3.2.3).
enum class SchemaKind {
  kMs,       ///< motor schema: the root that consumes the required IIS
  kCsRoot,   ///< communication schema as root: providing information to another robot
  kEsEps,    ///< a sensor with its perceptual schema: an information source
  kRps,      ///< an information conversion (reduction PS)
  kCs,       ///< communication schema: information requested from others
  kAPriori,  ///< information given a priori (a dummy sensor of cost 0, Def. 3.2.9)
};

/// Short display name: "MS", "CS", "EPS", "RPS", "a priori".
const char* SchemaKindName(SchemaKind kind);

/// Costs per schema kind. Defaults are those of Sec. 7.1.1.
struct SchemaCosts {
  double rps{0.5};
  double es_eps{1.0};
  double cs{2.0};
  double ms{4.0};
  double a_priori{0.0};
};

/// An environmental sensor and the information instances its EPS can yield, as patterns whose
/// variables the EPS instantiates from the data (e.g. a fiducial camera yields F_R(X, local)).
struct SensorSpec {
  std::string name;
  std::vector<InformationInstance> yields;
  std::optional<double> cost;  ///< overrides SchemaCosts::es_eps when set
};

/// A motor schema: a name and its information requirement (an IIS, Def. 4.1.2).
struct MotorSchema {
  std::string name;
  Iis requires;
};

/// A class of motor schemas with the same behaviour (Sec. 4.1.4), e.g. goto-relative.
struct MsClass {
  std::string name;
  std::vector<MotorSchema> implementations;
};

/// What one robot has: sensors, conversions, a-priori information, motor schemas.
struct RobotCapabilities {
  std::string id;
  std::vector<SensorSpec> sensors;
  std::vector<Rps> rules;
  Iis a_priori;
  std::vector<MsClass> ms_classes;
  bool can_communicate{true};
};

/// Which entities are robots matters for the Localness in Reasoning constraint. Entities named in
/// `objects` are non-robot entities (goal, box, ...); `local` and every other entity is a robot.
struct EntityCatalog {
  std::set<std::string> objects{"goal", "box"};
  bool IsObject(const Referent& r) const { return r.instantiated && objects.count(r.name) > 0; }
};

}  // namespace iq

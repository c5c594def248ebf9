#pragma once
/// @file
/// Algorithm 3 of Zhang 2012 (Sec. 4.1.1): which robots of a coalition activate MS^Delta so that
/// the coalition's sensor constraints stay satisfied, and which sensor robot must send its
/// constrained information to whom.

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "iq/core/information.hpp"
#include "iq/core/schema.hpp"

namespace iq::exec {

/// One sensor constraint C_jk: the robots R_jk it involves and the robot r^S_jk whose sensor
/// introduces it, with the constrained information F_jk (referents named by robot id).
struct ConstraintLink {
  InformationInstance info;
  std::string sensor_robot;
  std::set<std::string> robots;  ///< R_jk, including sensor_robot
  /// True when a referent is a non-robot *mobile* entity (a moving target); only such
  /// constraints make robots of R^N_j activate MS^Delta.
  bool mobile_non_robot{false};
};

/// One step of Algorithm 3's outcome.
struct Activation {
  std::string robot;
  bool ms_delta{true};          ///< false for MS_j itself on r^L_j
  int constraint{-1};           ///< index of the C_jk that caused it (-1 for MS_j)
  std::string linked_to;        ///< the robot r already managed that r is linked to
  /// Non-empty when r^S_jk must send F_jk to `robot` because `robot` cannot retrieve it.
  std::string info_from;
};

/// Algorithm 3: breadth-first from `leader` (r^L_j, which activates MS_j) over the constraints;
/// every robot linked directly or indirectly to the leader without an active MS gets MS^Delta,
/// and receives F_jk from r^S_jk when `can_retrieve(robot, info)` is false. Robots of
/// constraints not linked to the leader (R^N_j) get MS^Delta only for a mobile non-robot
/// referent. `already_active` robots (executing their own MS) are never given MS^Delta.
/// O(|R_j|^2 |C_j|).
std::vector<Activation> MaintainConstraints(
    const std::string& leader, const std::vector<ConstraintLink>& constraints,
    const std::set<std::string>& already_active,
    const std::function<bool(const std::string&, const InformationInstance&)>& can_retrieve);

/// Builds the constraint link of an instantiated constraint `info` as this robot reports it
/// (`local` is `self_id`): robot referents form R_jk; the sensor robot is `self_id` when the
/// instance mentions `local`, otherwise its last robot referent (F_R(a, b) is what b's sensor
/// sees of a). `mobile_objects` names non-robot entities that move.
ConstraintLink LinkOf(const InformationInstance& info, const std::string& self_id,
                      const EntityCatalog& entities,
                      const std::set<std::string>& mobile_objects = {});

/// `info` with `local` renamed to `self_id` (for sending it to other robots).
InformationInstance Globalize(const InformationInstance& info, const std::string& self_id);
/// `info` with `self_id` renamed to `local`.
InformationInstance Localize(const InformationInstance& info, const std::string& self_id);

}  // namespace iq::exec

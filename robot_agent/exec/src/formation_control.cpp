#include "iq/exec/formation_control.hpp"

#include <deque>
#include <map>

namespace iq::exec {

std::vector<Activation> MaintainConstraints(
    const std::string& leader, const std::vector<ConstraintLink>& constraints,
    const std::set<std::string>& already_active,
    const std::function<bool(const std::string&, const InformationInstance&)>& can_retrieve) {
  std::vector<Activation> out;
  std::set<std::string> has_ms = already_active;
  std::deque<std::string> queue{leader};
  has_ms.insert(leader);
  out.push_back(Activation{leader, false, -1, "", ""});
  std::set<std::string> managed{leader};
  while (!queue.empty()) {
    const std::string r = queue.front();
    queue.pop_front();
    for (size_t k = 0; k < constraints.size(); ++k) {
      const auto& c = constraints[k];
      if (!c.robots.count(r)) continue;
      for (const auto& other : c.robots) {
        if (other == r) continue;
        managed.insert(other);
        if (has_ms.count(other)) continue;
        Activation a{other, true, static_cast<int>(k), r, ""};
        if (other != c.sensor_robot && !(can_retrieve && can_retrieve(other, c.info))) {
          a.info_from = c.sensor_robot;
        }
        out.push_back(a);
        has_ms.insert(other);
        queue.push_back(other);
      }
    }
  }
  // R^N_j: robots of constraints that are not linked to the leader.
  for (size_t k = 0; k < constraints.size(); ++k) {
    const auto& c = constraints[k];
    bool linked = false;
    for (const auto& r : c.robots) linked = linked || managed.count(r) > 0;
    if (linked || !c.mobile_non_robot) continue;
    for (const auto& r : c.robots) {
      if (has_ms.count(r)) continue;
      Activation a{r, true, static_cast<int>(k), "", ""};
      if (r != c.sensor_robot && !(can_retrieve && can_retrieve(r, c.info))) {
        a.info_from = c.sensor_robot;
      }
      out.push_back(a);
      has_ms.insert(r);
    }
  }
  return out;
}

InformationInstance Globalize(const InformationInstance& info, const std::string& self_id) {
  InformationInstance g = info;
  for (auto& r : g.referents) {
    if (r.IsLocal()) r.name = self_id;
  }
  return g;
}

InformationInstance Localize(const InformationInstance& info, const std::string& self_id) {
  InformationInstance l = info;
  for (auto& r : l.referents) {
    if (r.instantiated && r.name == self_id) r.name = kLocal;
  }
  return l;
}

ConstraintLink LinkOf(const InformationInstance& info, const std::string& self_id,
                      const EntityCatalog& entities, const std::set<std::string>& mobile_objects) {
  ConstraintLink link;
  link.info = Globalize(info, self_id);
  std::string last_robot;
  for (const auto& r : info.referents) {
    if (!r.instantiated) continue;
    const std::string name = r.IsLocal() ? self_id : r.name;
    if (entities.IsObject(r)) {
      if (mobile_objects.count(r.name)) link.mobile_non_robot = true;
      continue;
    }
    link.robots.insert(name);
    last_robot = name;
  }
  link.sensor_robot = info.MentionsLocal() ? self_id : last_robot;
  if (!link.sensor_robot.empty()) link.robots.insert(link.sensor_robot);
  return link;
}

}  // namespace iq::exec

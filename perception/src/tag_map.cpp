#include "iq/perception/tag_map.h"

#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>

namespace iq::perception {

void TagMap::Add(int tag_id, const std::string& entity) {
  if (!entity_of_.emplace(tag_id, entity).second) {
    throw std::invalid_argument("tag id " + std::to_string(tag_id) + " is mapped twice");
  }
}

std::optional<std::string> TagMap::EntityOf(int tag_id) const {
  const auto it = entity_of_.find(tag_id);
  if (it == entity_of_.end()) return std::nullopt;
  return it->second;
}

namespace {

[[noreturn]] void Fail(const std::string& path, const YAML::Node& node, const std::string& what) {
  std::ostringstream os;
  os << path << ":" << (node.Mark().line + 1) << ": " << what;
  throw TagMapError(os.str());
}

void CheckKeys(const std::string& path, const YAML::Node& map, const std::set<std::string>& allowed,
               const std::string& where) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (!allowed.count(key)) Fail(path, kv.first, "unknown key '" + key + "' in " + where);
  }
}

}  // namespace

TagMap LoadTagMap(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw TagMapError(path + ":0: cannot open tag map file");
  } catch (const YAML::Exception& e) {
    throw TagMapError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) Fail(path, root, "tag map must be a mapping");
  CheckKeys(path, root, {"family", "size", "tags"}, "tag map");
  TagMap map;
  try {
    if (root["family"]) map.set_family(root["family"].as<std::string>());
    if (map.family() != "tag36h11") Fail(path, root["family"], "only family tag36h11 is supported");
    if (!root["size"]) Fail(path, root, "missing 'size' (black square edge in metres)");
    map.set_tag_size(root["size"].as<double>());
    if (!(map.tag_size() > 0.0)) Fail(path, root["size"], "'size' must be positive");
    const YAML::Node tags = root["tags"];
    if (!tags || !tags.IsSequence()) Fail(path, root, "missing 'tags' list");
    for (const auto& t : tags) {
      CheckKeys(path, t, {"id", "entity"}, "tag entry");
      if (!t["id"] || !t["entity"]) Fail(path, t, "tag entry needs 'id' and 'entity'");
      const int id = t["id"].as<int>();
      if (id < 0 || id >= 587) Fail(path, t["id"], "tag36h11 ids are 0..586");
      if (map.EntityOf(id)) Fail(path, t["id"], "tag id " + std::to_string(id) + " used twice");
      map.Add(id, t["entity"].as<std::string>());
    }
  } catch (const YAML::Exception& e) {
    throw TagMapError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return map;
}

}  // namespace iq::perception

#include "iq/perception/tag_map.h"
#include "iq/yaml/reader.hpp"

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

TagMap LoadTagMap(const std::string& path) {
  const yaml::Node root = yaml::LoadFile(path);
  root.CheckKeys({"family", "size", "tags"}, "tag map");
  TagMap map;
  map.set_family(root.Get<std::string>("family", map.family()));
  if (map.family() != "tag36h11") root["family"].Fail("only family tag36h11 is supported");
  if (!root.Has("size")) root.Fail("missing 'size' (black square edge in metres)");
  map.set_tag_size(root["size"].As<double>(yaml::Range::Positive()));
  const yaml::Node tags = root["tags"];
  if (!tags.IsSequence()) root.Fail("missing 'tags' list");
  for (const auto& t : tags.Items()) {
    t.CheckKeys({"id", "entity"}, "tag entry");
    if (!t.Has("id") || !t.Has("entity")) t.Fail("tag entry needs 'id' and 'entity'");
    const int id = t["id"].As<int>(yaml::Range::Closed(0, 586));  // the tag36h11 ids
    if (map.EntityOf(id)) t["id"].Fail("tag id " + std::to_string(id) + " used twice");
    map.Add(id, t.Get<std::string>("entity"));
  }
  return map;
}

}  // namespace iq::perception

#pragma once

/// @file
/// Which AprilTag id belongs to which entity. The world file places tags on bodies; the tag map
/// file (config/tags/*.yaml) names the entity each id belongs to, and the agent side reads the
/// same file, so simulator and perception agree by construction (the world loader checks it).

#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "iq/yaml/error.hpp"

namespace iq::perception {

/// Error in a tag map file; what() reads "FILE:LINE: problem" (the shared reader's error type).
using TagMapError = yaml::Error;

/// Mapping tag id -> entity name for one tag family and one physical tag size.
class TagMap {
 public:
  TagMap() = default;

  /// Adds id -> entity. Throws std::invalid_argument if the id is already mapped.
  void Add(int tag_id, const std::string& entity);

  /// The entity a tag id belongs to, or nullopt for an unknown id.
  std::optional<std::string> EntityOf(int tag_id) const;

  /// Number of mapped ids.
  int size() const { return static_cast<int>(entity_of_.size()); }

  /// All entries, ordered by id.
  const std::map<int, std::string>& entries() const { return entity_of_; }

  /// Tag family name (only "tag36h11" is supported).
  const std::string& family() const { return family_; }
  void set_family(const std::string& family) { family_ = family; }

  /// Edge length of the tag's black square in metres (what AprilTag pose estimation calls
  /// tagsize). The printed tag adds a one-cell white border and a one-cell quiet zone on each side.
  double tag_size() const { return tag_size_; }
  void set_tag_size(double size) { tag_size_ = size; }

 private:
  std::string family_{"tag36h11"};
  double tag_size_{0.2};
  std::map<int, std::string> entity_of_;
};

/// Loads a tag map file:
/// ```yaml
/// family: tag36h11
/// size: 0.2          # black square edge, metres
/// tags:
///   - {id: 0, entity: r1}
/// ```
/// Throws TagMapError naming file, line and problem (unknown key, duplicate id, bad value).
TagMap LoadTagMap(const std::string& path);

}  // namespace iq::perception

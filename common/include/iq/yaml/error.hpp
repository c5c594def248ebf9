#pragma once
/// @file
/// The input error of the shared YAML reader (iq/yaml/reader.hpp), on its own: it needs no
/// yaml-cpp, so that public headers which only throw or catch it (iq/core/config.hpp,
/// iq/core/rule_parser.hpp, iq/perception/tag_map.h) keep yaml-cpp out of their users' build.

#include <stdexcept>
#include <string>

namespace iq::yaml {

/// An input error: what() is "FILE:LINE: message" ("FILE: message" when the line is unknown).
/// The one exception type of the loaders (iq::ConfigError, iq::sim::WorldError and
/// iq::perception::TagMapError are this type; iq::ParseError of the rule language derives from it).
class Error : public std::runtime_error {
 public:
  /// A message that is already located (or has no location).
  explicit Error(const std::string& what);
  Error(std::string file, int line, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based; 0 when unknown
  const std::string& message() const { return message_; }

 protected:
  /// For subclasses with a finer location (ParseError adds the column).
  Error(std::string file, int line, std::string message, const std::string& what);

 private:
  std::string file_;
  int line_{0};
  std::string message_;
};

/// "FILE:LINE", or "FILE" when line <= 0.
std::string Location(const std::string& file, int line);

class Node;  // iq/yaml/reader.hpp

}  // namespace iq::yaml

#pragma once
/// @file
/// The one YAML reader of the stack: every loader (rules/types/experiments, robot configs,
/// scenarios, worlds, tag maps, marker files, task files, the summary tools) reads its file
/// through it, so every input error reads the same way and every CLI prints it and exits non-zero:
///
///   FILE:LINE: key 'execution.keep_view_quality': must be in [0, 1] (got 1.5)
///   FILE:LINE: unknown key 'robts' in scenario (allowed: name, world, robots, ...)
///   FILE:LINE: YAML syntax error: end of map not found
///   FILE: cannot open the file
///
/// LINE is 1-based (yaml-cpp's Mark + 1). A Node carries its file and a dotted name
/// ("robots[2].task.goal") so that a getter can say which key is wrong; a missing key is reported
/// at the line of the map that lacks it. No yaml-cpp exception leaves the reader: conversions are
/// checked and turned into Error.

#include <yaml-cpp/yaml.h>

#include "iq/yaml/error.hpp"

#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace iq::yaml {

/// A closed, open or half-open interval for range checks; the default admits every number.
struct Range {
  double lo{-std::numeric_limits<double>::infinity()};
  double hi{std::numeric_limits<double>::infinity()};
  bool lo_open{false};
  bool hi_open{false};

  static Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range NonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }  ///< [lo, hi]
  static Range Open(double lo, double hi) { return {lo, hi, true, true}; }      ///< (lo, hi)
  static Range LeftOpen(double lo, double hi) { return {lo, hi, true, false}; } ///< (lo, hi]
  static Range RightOpen(double lo, double hi) { return {lo, hi, false, true}; }///< [lo, hi)
  static Range AtLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  static Range AtMost(double hi) { return {-std::numeric_limits<double>::infinity(), hi, false, false}; }

  bool Contains(double v) const;
  /// "> 0", ">= 0", "<= 0.05", "in [0, 1]", "in (0, 171)"; empty for the unbounded range.
  std::string Describe() const;
};

/// A YAML node with the file it came from and its name for messages.
class Node {
 public:
  Node();
  /// `fallback_line` (1-based) is used when `node` has no mark (an absent key: its map's line).
  Node(YAML::Node node, std::string file, std::string name = "", int fallback_line = 0);

  const YAML::Node& raw() const { return *node_; }
  const std::string& file() const { return file_; }
  /// Dotted name: "" for the root, "agent.t_g", "robots[2].task".
  const std::string& name() const { return name_; }
  /// 1-based line of the node (its map's line when it is absent; 0 if unknown).
  int line() const;
  /// "FILE:LINE".
  std::string Where() const { return Location(file_, line()); }
  /// The same node under another name in messages (e.g. "robot 'r1'" for "robots[0]").
  Node Named(std::string name) const;

  /// Throws "FILE:LINE: message".
  [[noreturn]] void Fail(const std::string& message) const;
  /// Throws "FILE:LINE: key 'NAME': problem" (or "FILE:LINE: problem" for the unnamed root).
  [[noreturn]] void FailKey(const std::string& problem) const;

  // Shape.
  bool Defined() const { return node_->IsDefined(); }
  explicit operator bool() const { return Defined(); }
  bool IsMap() const { return node_->IsMap(); }
  bool IsSequence() const { return node_->IsSequence(); }
  bool IsScalar() const { return node_->IsScalar(); }
  bool IsNull() const { return node_->IsNull(); }
  std::size_t size() const { return node_->size(); }
  /// Fails "must be a map" unless a map.
  const Node& ExpectMap() const;
  /// Fails unless a list of min_size..max_size entries ("must be a list", "must be a non-empty
  /// list", "must be a list of 1..8 entries").
  const Node& ExpectList(std::size_t min_size = 0,
                         std::size_t max_size = std::numeric_limits<std::size_t>::max()) const;

  // Children.
  /// True if this is a map holding `key`.
  bool Has(const std::string& key) const;
  /// The child `key` (possibly absent: test with Defined()/bool). Never inserts.
  Node operator[](const std::string& key) const;
  /// The child `key`; fails "key 'NAME.key': missing" at this map's line when absent.
  Node Required(const std::string& key) const;
  /// Entry i of a list.
  Node operator[](std::size_t i) const;
  /// The entries of a list (fails "must be a list" otherwise); an absent node has none.
  std::vector<Node> Items() const;
  /// The (key, value) pairs of a map, keys as strings (fails unless a map with string keys).
  std::vector<std::pair<std::string, Node>> Entries() const;

  /// Fails on a key outside `allowed`: "unknown key 'k' in WHAT (allowed: a, b)", at the key's
  /// line, and on a key given twice. WHAT defaults to the node's name. Keys starting with '_'
  /// are let through when `allow_underscore` (comment keys of task files).
  const Node& CheckKeys(const std::vector<std::string>& allowed, const std::string& what = "",
                        bool allow_underscore = false) const;

  // Typed values. T is std::string (a non-empty-or-empty scalar), bool, int, unsigned,
  // std::uint64_t (alias unsigned long) or double (finite). A wrong type fails
  // "key 'NAME': must be a number (got 'abc')".
  template <typename T>
  T As() const;
  /// As<T> with a range check: "must be in [0, 1] (got 1.5)".
  template <typename T>
  T As(const Range& range) const;
  /// One of `names`: "must be one of a, b (got 'c')".
  std::string OneOf(const std::vector<std::string>& names) const;
  /// A list of exactly N numbers, each in `range`: "must be [x, y]" with `shape` "[x, y]".
  template <std::size_t N>
  std::array<double, N> Numbers(const std::string& shape, const Range& range = Range{}) const;
  /// A list of numbers (any length unless given), each in `range`.
  std::vector<double> NumberList(const Range& range = Range{}) const;
  /// A list of strings.
  std::vector<std::string> StringList() const;

  // Keyed getters: required (fails "missing") and optional (the fallback when absent).
  template <typename T>
  T Get(const std::string& key) const { return Required(key).template As<T>(); }
  template <typename T>
  T Get(const std::string& key, const Range& range) const { return Required(key).template As<T>(range); }
  template <typename T>
  T Get(const std::string& key, T fallback) const {
    const Node n = (*this)[key];
    return n ? n.template As<T>() : fallback;
  }
  template <typename T>
  T Get(const std::string& key, T fallback, const Range& range) const {
    const Node n = (*this)[key];
    return n ? n.template As<T>(range) : fallback;
  }
  template <typename T>
  std::optional<T> Opt(const std::string& key) const {
    const Node n = (*this)[key];
    if (!n) return std::nullopt;
    return n.template As<T>();
  }
  template <typename T>
  std::optional<T> Opt(const std::string& key, const Range& range) const {
    const Node n = (*this)[key];
    if (!n) return std::nullopt;
    return n.template As<T>(range);
  }
  /// Sets `*out` from `key` when present (leaves it otherwise); true if present.
  template <typename T>
  bool Read(const std::string& key, T* out) const {
    const Node n = (*this)[key];
    if (n) *out = n.template As<T>();
    return static_cast<bool>(n);
  }
  template <typename T>
  bool Read(const std::string& key, T* out, const Range& range) const {
    const Node n = (*this)[key];
    if (n) *out = n.template As<T>(range);
    return static_cast<bool>(n);
  }

 private:
  std::string ChildName(const std::string& key) const;
  // Held by pointer: assigning a YAML::Node re-points the node it refers to (yaml-cpp's reference
  // semantics), so a Node rebinds a pointer instead, and never hands out a zombie node.
  std::shared_ptr<const YAML::Node> node_;
  std::string file_;
  std::string name_;
  int fallback_line_{0};
};

/// Reads a file: "FILE: cannot open the file" when it is missing or unreadable,
/// "FILE:LINE: YAML syntax error: ..." on a syntax error.
Node LoadFile(const std::string& path);
/// Parses text; `source` names it in messages (e.g. "inject").
Node LoadString(const std::string& text, const std::string& source);

template <std::size_t N>
std::array<double, N> Node::Numbers(const std::string& shape, const Range& range) const {
  if (!IsSequence() || size() != N) FailKey("must be " + shape);
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = (*this)[i].template As<double>(range);
  return out;
}

template <>
std::string Node::As<std::string>() const;
template <>
bool Node::As<bool>() const;
template <>
int Node::As<int>() const;
template <>
unsigned Node::As<unsigned>() const;
template <>
unsigned long Node::As<unsigned long>() const;
template <>
double Node::As<double>() const;
extern template int Node::As<int>(const Range&) const;
extern template unsigned Node::As<unsigned>(const Range&) const;
extern template double Node::As<double>(const Range&) const;

}  // namespace iq::yaml

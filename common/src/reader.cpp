#include "iq/yaml/reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace iq::yaml {

std::string Location(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

Error::Error(const std::string& what) : std::runtime_error(what), message_(what) {}

Error::Error(std::string file, int line, std::string message)
    : std::runtime_error(Location(file, line) + ": " + message),
      file_(std::move(file)), line_(line > 0 ? line : 0), message_(std::move(message)) {}

Error::Error(std::string file, int line, std::string message, const std::string& what)
    : std::runtime_error(what), file_(std::move(file)), line_(line > 0 ? line : 0),
      message_(std::move(message)) {}

namespace {

std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

/// The scalar text for "(got ...)", shortened.
std::string Got(const YAML::Node& n) {
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  if (n.IsNull()) return "nothing";
  std::string s = n.Scalar();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return "'" + s + "'";
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

/// Integer text (decimal, optional sign; yaml-cpp's own octal/hex forms are not accepted).
bool ParseInteger(const std::string& s, long long* out) {
  if (s.empty()) return false;
  size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
  if (i == s.size()) return false;
  for (size_t j = i; j < s.size(); ++j)
    if (s[j] < '0' || s[j] > '9') return false;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno == ERANGE || *end != '\0') return false;
  *out = v;
  return true;
}

bool ParseUnsigned(const std::string& s, unsigned long long* out) {
  if (s.empty()) return false;
  size_t i = s[0] == '+' ? 1 : 0;
  if (i == s.size()) return false;
  for (size_t j = i; j < s.size(); ++j)
    if (s[j] < '0' || s[j] > '9') return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (errno == ERANGE || *end != '\0') return false;
  *out = v;
  return true;
}

}  // namespace

bool Range::Contains(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::Describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    return std::string("in ") + (lo_open ? "(" : "[") + Num(lo) + ", " + Num(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + Num(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + Num(hi);
  return "";
}

Node::Node(YAML::Node node, std::string file, std::string name, int fallback_line)
    : node_(std::make_shared<const YAML::Node>(node.IsDefined() ? node : YAML::Node(YAML::NodeType::Undefined))),
      file_(std::move(file)), name_(std::move(name)), fallback_line_(fallback_line) {
  // An absent key of yaml-cpp is an invalid ("zombie") node whose queries throw: it is replaced
  // by a plain undefined node above, so that absent children of absent nodes are absent too.
}

Node::Node() : node_(std::make_shared<const YAML::Node>(YAML::NodeType::Undefined)) {}

int Node::line() const {
  if (node_->IsDefined()) {
    const YAML::Mark m = node_->Mark();
    if (m.line >= 0 && !m.is_null()) return m.line + 1;
  }
  return fallback_line_;
}

Node Node::Named(std::string name) const {
  Node n = *this;
  n.name_ = std::move(name);
  return n;
}

void Node::Fail(const std::string& message) const { throw Error(file_, line(), message); }

void Node::FailKey(const std::string& problem) const {
  if (name_.empty()) Fail(problem);
  Fail("key '" + name_ + "': " + problem);
}

const Node& Node::ExpectMap() const {
  if (!IsMap()) FailKey("must be a map (got " + Got(*node_) + ")");
  return *this;
}

const Node& Node::ExpectList(std::size_t min_size, std::size_t max_size) const {
  const bool ok = IsSequence() && size() >= min_size && size() <= max_size;
  if (ok) return *this;
  if (max_size == std::numeric_limits<std::size_t>::max()) {
    if (min_size == 0) FailKey("must be a list");
    if (min_size == 1) FailKey("must be a non-empty list");
    FailKey("must be a list of at least " + std::to_string(min_size) + " entries");
  }
  FailKey("must be a list of " + std::to_string(min_size) + ".." + std::to_string(max_size) + " entries");
}

std::string Node::ChildName(const std::string& key) const { return name_.empty() ? key : name_ + "." + key; }

bool Node::Has(const std::string& key) const {
  if (!IsMap()) return false;
  const YAML::Node& c = *node_;
  return static_cast<bool>(c[key]);
}

Node Node::operator[](const std::string& key) const {
  if (!IsMap()) return Node(YAML::Node(YAML::NodeType::Undefined), file_, ChildName(key), line());
  const YAML::Node& c = *node_;
  return Node(c[key], file_, ChildName(key), line());
}

Node Node::Required(const std::string& key) const {
  if (!IsMap()) FailKey("must be a map holding '" + key + "' (got " + Got(*node_) + ")");
  Node n = (*this)[key];
  if (!n) n.FailKey("missing");
  return n;
}

Node Node::operator[](std::size_t i) const {
  const YAML::Node& c = *node_;
  return Node(IsSequence() && i < size() ? c[i] : YAML::Node(YAML::NodeType::Undefined), file_,
              name_ + "[" + std::to_string(i) + "]", line());
}

std::vector<Node> Node::Items() const {
  std::vector<Node> out;
  if (!Defined()) return out;
  if (!IsSequence()) FailKey("must be a list (got " + Got(*node_) + ")");
  for (std::size_t i = 0; i < size(); ++i) out.push_back((*this)[i]);
  return out;
}

std::vector<std::pair<std::string, Node>> Node::Entries() const {
  ExpectMap();
  std::vector<std::pair<std::string, Node>> out;
  for (const auto& kv : *node_) {
    const Node key(kv.first, file_, name_, line());
    if (!kv.first.IsScalar()) key.Fail("a key of " + (name_.empty() ? std::string("the file") : "'" + name_ + "'") +
                                       " is not a string");
    const std::string k = kv.first.Scalar();
    out.emplace_back(k, Node(kv.second, file_, ChildName(k), key.line()));
  }
  return out;
}

const Node& Node::CheckKeys(const std::vector<std::string>& allowed, const std::string& what,
                            bool allow_underscore) const {
  const std::string where = what.empty() ? (name_.empty() ? std::string("the file") : name_) : what;
  if (!IsMap()) Fail(where + " must be a map (got " + Got(*node_) + ")");
  std::map<std::string, int> seen;
  for (const auto& kv : *node_) {
    const Node key(kv.first, file_, name_, line());
    if (!kv.first.IsScalar()) key.Fail("a key of " + where + " is not a string");
    const std::string k = kv.first.Scalar();
    const auto [it, fresh] = seen.emplace(k, key.line());
    if (!fresh) {
      key.Fail("key '" + k + "' given twice in " + where + " (first at line " + std::to_string(it->second) + ")");
    }
    if (allow_underscore && !k.empty() && k[0] == '_') continue;
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      key.Fail("unknown key '" + k + "' in " + where + " (allowed: " + Join(allowed) + ")");
    }
  }
  return *this;
}

template <>
std::string Node::As<std::string>() const {
  if (!Defined()) FailKey("missing");
  if (!IsScalar()) FailKey("must be a string (got " + Got(*node_) + ")");
  return node_->Scalar();
}

template <>
bool Node::As<bool>() const {
  if (!Defined()) FailKey("missing");
  bool v = false;
  if (!IsScalar() || !YAML::convert<bool>::decode(*node_, v)) FailKey("must be true or false (got " + Got(*node_) + ")");
  return v;
}

template <>
double Node::As<double>() const {
  if (!Defined()) FailKey("missing");
  double v = 0;
  if (!IsScalar() || !YAML::convert<double>::decode(*node_, v)) FailKey("must be a number (got " + Got(*node_) + ")");
  if (!std::isfinite(v)) FailKey("must be a finite number (got " + Got(*node_) + ")");
  return v;
}

template <>
int Node::As<int>() const {
  if (!Defined()) FailKey("missing");
  long long v = 0;
  if (!IsScalar() || !ParseInteger(node_->Scalar(), &v)) FailKey("must be an integer (got " + Got(*node_) + ")");
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    FailKey("integer out of range (got " + Got(*node_) + ")");
  }
  return static_cast<int>(v);
}

template <>
unsigned long Node::As<unsigned long>() const {
  if (!Defined()) FailKey("missing");
  unsigned long long v = 0;
  if (!IsScalar() || !ParseUnsigned(node_->Scalar(), &v)) {
    FailKey("must be a non-negative integer (got " + Got(*node_) + ")");
  }
  if (v > std::numeric_limits<unsigned long>::max()) FailKey("integer out of range (got " + Got(*node_) + ")");
  return static_cast<unsigned long>(v);
}

template <>
unsigned Node::As<unsigned>() const {
  const unsigned long v = As<unsigned long>();
  if (v > std::numeric_limits<unsigned>::max()) FailKey("integer out of range (got " + Got(*node_) + ")");
  return static_cast<unsigned>(v);
}

template <typename T>
T Node::As(const Range& range) const {
  const T v = As<T>();
  if (!range.Contains(static_cast<double>(v))) {
    FailKey("must be " + range.Describe() + " (got " + Got(*node_) + ")");
  }
  return v;
}

template int Node::As<int>(const Range&) const;
template unsigned Node::As<unsigned>(const Range&) const;
template double Node::As<double>(const Range&) const;

std::string Node::OneOf(const std::vector<std::string>& names) const {
  const std::string v = As<std::string>();
  if (std::find(names.begin(), names.end(), v) == names.end()) {
    std::string list;
    for (size_t i = 0; i < names.size(); ++i) {
      list += (i == 0 ? "'" : i + 1 == names.size() ? "' or '" : "', '") + names[i];
    }
    FailKey("must be " + (names.size() > 1 ? "one of " : std::string()) + list + "' (got '" + v + "')");
  }
  return v;
}

std::vector<double> Node::NumberList(const Range& range) const {
  std::vector<double> out;
  for (const Node& x : Items()) out.push_back(x.As<double>(range));
  return out;
}

std::vector<std::string> Node::StringList() const {
  std::vector<std::string> out;
  for (const Node& x : Items()) out.push_back(x.As<std::string>());
  return out;
}

Node LoadFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path, 0, "cannot open the file (a directory)");
  std::ifstream in(path);
  if (!in) throw Error(path, 0, "cannot open the file");
  try {
    return Node(YAML::Load(in), path);
  } catch (const YAML::ParserException& e) {
    throw Error(path, e.mark.line + 1, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw Error(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML error: " + e.msg);
  }
}

Node LoadString(const std::string& text, const std::string& source) {
  try {
    return Node(YAML::Load(text), source);
  } catch (const YAML::ParserException& e) {
    throw Error(source, e.mark.line + 1, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw Error(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML error: " + e.msg);
  }
}

}  // namespace iq::yaml

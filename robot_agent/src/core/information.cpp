#include "iq/core/information.hpp"

#include <cctype>
#include <stdexcept>

#include "iq/core/rule_parser.hpp"

namespace iq {

void TypeRegistry::Add(const InformationType& type) {
  auto it = types_.find(type.label);
  if (it != types_.end() && it->second.arity != type.arity) {
    throw std::invalid_argument("information type " + type.label + " declared with arity " +
                                std::to_string(it->second.arity) + " and " +
                                std::to_string(type.arity));
  }
  types_[type.label] = type;
}

std::optional<InformationType> TypeRegistry::Find(const std::string& label) const {
  auto it = types_.find(label);
  if (it == types_.end()) return std::nullopt;
  return it->second;
}

Referent ParseReferent(const std::string& token) {
  bool variable = !token.empty() && std::isupper(static_cast<unsigned char>(token[0]));
  for (size_t i = 1; variable && i < token.size(); ++i) {
    const char c = token[i];
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != '\'') variable = false;
  }
  return variable ? Referent::Variable(token) : Referent::Entity(token);
}

bool InformationInstance::FullyInstantiated() const {
  for (const auto& r : referents)
    if (!r.instantiated) return false;
  return true;
}

int InformationInstance::NumInstantiated() const {
  int n = 0;
  for (const auto& r : referents) n += r.instantiated ? 1 : 0;
  return n;
}

bool InformationInstance::MentionsLocal() const {
  for (const auto& r : referents)
    if (r.IsLocal()) return true;
  return false;
}

std::string InformationInstance::ToString() const {
  if (referents.empty()) return type;
  std::string s = type + "(";
  for (size_t i = 0; i < referents.size(); ++i) {
    if (i) s += ", ";
    s += referents[i].name;
  }
  return s + ")";
}

Generality CompareGenerality(const InformationInstance& x, const InformationInstance& y) {
  if (x.type != y.type || x.referents.size() != y.referents.size())
    return Generality::kIncomparable;
  bool y_has_extra = false;   // some Ref_k instantiated in y but not in x
  bool x_has_extra = false;   // some Ref_k instantiated in x but not in y
  for (size_t k = 0; k < x.referents.size(); ++k) {
    const bool xi = x.referents[k].instantiated, yi = y.referents[k].instantiated;
    if (yi && !xi) y_has_extra = true;
    if (xi && !yi) x_has_extra = true;
  }
  if (!x_has_extra && !y_has_extra) return Generality::kSame;
  if (y_has_extra && !x_has_extra) return Generality::kMoreGeneral;
  if (x_has_extra && !y_has_extra) return Generality::kLessGeneral;
  return Generality::kIncomparable;
}

namespace {

bool IsIdentChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '\'' || c == '-';
}

}  // namespace

InformationInstance ParseInstance(const std::string& text, const TypeRegistry* types) {
  size_t i = 0;
  auto skip = [&] {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  };
  auto fail = [&](const std::string& msg) -> void {
    throw ParseError("<instance>", 1, static_cast<int>(i) + 1, msg + " in '" + text + "'");
  };
  skip();
  size_t start = i;
  while (i < text.size() && IsIdentChar(text[i])) ++i;
  if (i == start) fail("expected an information type label");
  InformationInstance inst;
  inst.type = text.substr(start, i - start);
  skip();
  if (i < text.size() && text[i] == '(') {
    ++i;
    while (true) {
      skip();
      size_t s = i;
      while (i < text.size() && IsIdentChar(text[i])) ++i;
      if (i == s) fail("expected a referent");
      inst.referents.push_back(ParseReferent(text.substr(s, i - s)));
      skip();
      if (i < text.size() && text[i] == ',') { ++i; continue; }
      if (i < text.size() && text[i] == ')') { ++i; break; }
      fail("expected ',' or ')'");
    }
  }
  skip();
  if (i != text.size()) fail("unexpected text after the instance");
  if (types) {
    auto t = types->Find(inst.type);
    if (!t) fail("unknown information type '" + inst.type + "'");
    if (t->arity != static_cast<int>(inst.referents.size()))
      fail("information type " + inst.type + " takes " + std::to_string(t->arity) +
           " referents, got " + std::to_string(inst.referents.size()));
  }
  return inst;
}

std::string ToString(const Iis& iis) {
  std::string s = "{";
  for (size_t i = 0; i < iis.size(); ++i) {
    if (i) s += ", ";
    s += iis[i].ToString();
  }
  return s + "}";
}

InformationInstance RenameEntity(InformationInstance x, const std::string& from, const std::string& to) {
  for (auto& r : x.referents)
    if (r.instantiated && r.name == from) r.name = to;
  return x;
}

InformationInstance BindVariables(InformationInstance x, const std::map<std::string, std::string>& binding) {
  for (auto& r : x.referents)
    if (!r.instantiated) {
      auto it = binding.find(r.name);
      if (it != binding.end()) r = Referent::Entity(it->second);
    }
  return x;
}

}  // namespace iq

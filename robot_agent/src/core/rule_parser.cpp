#include "iq/core/rule_parser.hpp"

#include <cctype>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

namespace iq {

ParseError::ParseError(std::string file, int line, int column, const std::string& message)
    : yaml::Error(file, line, message,
                  file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message),
      column_(column) {}

std::string Rps::ToString() const {
  std::string s;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (i) s += " + ";
    s += inputs[i].ToString();
  }
  return s + " => " + output.ToString();
}

namespace {

enum class Tok { kIdent, kLParen, kRParen, kComma, kAnd, kOr, kArrow, kEnd };

struct Token {
  Tok kind;
  std::string text;
  int column;  // 1-based
};

/// Splits a rule line into tokens; `iAND`/`iOR` are keywords, `+`/`|` their symbols.
std::vector<Token> Lex(const std::string& s, const std::string& file, int line) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    const int col = static_cast<int>(i) + 1;
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    if (c == '(') { out.push_back({Tok::kLParen, "(", col}); ++i; continue; }
    if (c == ')') { out.push_back({Tok::kRParen, ")", col}); ++i; continue; }
    if (c == ',') { out.push_back({Tok::kComma, ",", col}); ++i; continue; }
    if (c == '+') { out.push_back({Tok::kAnd, "+", col}); ++i; continue; }
    if (c == '|') { out.push_back({Tok::kOr, "|", col}); ++i; continue; }
    if (c == '=' && i + 1 < s.size() && s[i + 1] == '>') {
      out.push_back({Tok::kArrow, "=>", col});
      i += 2;
      continue;
    }
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' ||
                              s[j] == '\'' || s[j] == '-'))
        ++j;
      std::string word = s.substr(i, j - i);
      if (word == "iAND") out.push_back({Tok::kAnd, word, col});
      else if (word == "iOR") out.push_back({Tok::kOr, word, col});
      else out.push_back({Tok::kIdent, word, col});
      i = j;
      continue;
    }
    throw ParseError(file, line, col, std::string("unexpected character '") + c + "'");
  }
  out.push_back({Tok::kEnd, "", static_cast<int>(s.size()) + 1});
  return out;
}

/// A composite instance in disjunctive normal form: a list of conjunctive clauses.
using Dnf = std::vector<std::vector<InformationInstance>>;

class Parser {
 public:
  Parser(std::vector<Token> toks, const TypeRegistry& types, const std::string& file, int line)
      : toks_(std::move(toks)), types_(types), file_(file), line_(line) {}

  std::vector<Rps> ParseRule(const std::string& text) {
    Dnf lhs = ParseOr();
    Expect(Tok::kArrow, "expected '=>' or an operator");
    std::vector<InformationInstance> rhs = ParseRhs();
    if (Peek().kind == Tok::kOr)
      Fail(Peek(), "iOR is not allowed on the right-hand side of a conversion (Def. 3.2.4)");
    Expect(Tok::kEnd, "unexpected token after the right-hand side");
    std::vector<Rps> out;
    for (const auto& r : rhs) {
      for (const auto& clause : lhs) {
        Rps rps;
        rps.inputs = clause;
        rps.output = r;
        rps.source = text;
        rps.source_line = line_;
        CheckOutputVariables(rps);
        out.push_back(std::move(rps));
      }
    }
    return out;
  }

 private:
  const Token& Peek() const { return toks_[pos_]; }
  Token Next() { return toks_[pos_++]; }
  [[noreturn]] void Fail(const Token& t, const std::string& msg) const {
    throw ParseError(file_, line_, t.column, msg + (t.text.empty() ? "" : " (at '" + t.text + "')"));
  }
  void Expect(Tok k, const std::string& msg) {
    if (Peek().kind != k) Fail(Peek(), msg);
    ++pos_;
  }

  Dnf ParseOr() {
    Dnf result = ParseAnd();
    while (Peek().kind == Tok::kOr) {
      ++pos_;
      Dnf rhs = ParseAnd();
      result.insert(result.end(), rhs.begin(), rhs.end());
    }
    return result;
  }

  Dnf ParseAnd() {
    Dnf result = ParseFactor();
    while (Peek().kind == Tok::kAnd) {
      ++pos_;
      Dnf rhs = ParseFactor();
      Dnf product;  // distributive law: (a|b)(c|d) = ac|ad|bc|bd
      for (const auto& a : result)
        for (const auto& b : rhs) {
          auto clause = a;
          clause.insert(clause.end(), b.begin(), b.end());
          product.push_back(std::move(clause));
        }
      result = std::move(product);
    }
    return result;
  }

  Dnf ParseFactor() {
    if (Peek().kind == Tok::kLParen) {
      ++pos_;
      Dnf inner = ParseOr();
      Expect(Tok::kRParen, "expected ')'");
      return inner;
    }
    return Dnf{{ParseInstanceTokens()}};
  }

  std::vector<InformationInstance> ParseRhs() {
    std::vector<InformationInstance> out = ParseRhsFactor();
    while (Peek().kind == Tok::kAnd) {
      ++pos_;
      auto more = ParseRhsFactor();
      out.insert(out.end(), more.begin(), more.end());
    }
    return out;
  }

  std::vector<InformationInstance> ParseRhsFactor() {
    if (Peek().kind == Tok::kLParen) {
      ++pos_;
      auto inner = ParseRhs();
      if (Peek().kind == Tok::kOr)
        Fail(Peek(), "iOR is not allowed on the right-hand side of a conversion (Def. 3.2.4)");
      Expect(Tok::kRParen, "expected ')'");
      return inner;
    }
    return {ParseInstanceTokens()};
  }

  InformationInstance ParseInstanceTokens() {
    const Token label = Peek();
    if (label.kind != Tok::kIdent) Fail(label, "expected an information instance");
    ++pos_;
    InformationInstance inst;
    inst.type = label.text;
    // A '(' right after a label opens its referent list.
    if (Peek().kind == Tok::kLParen && toks_[pos_ + 1].kind == Tok::kIdent &&
        (toks_[pos_ + 2].kind == Tok::kComma || toks_[pos_ + 2].kind == Tok::kRParen)) {
      ++pos_;
      while (true) {
        const Token r = Next();
        if (r.kind != Tok::kIdent) Fail(r, "expected a referent");
        inst.referents.push_back(ParseReferent(r.text));
        if (Peek().kind == Tok::kComma) { ++pos_; continue; }
        Expect(Tok::kRParen, "expected ',' or ')' in the referent list");
        break;
      }
    }
    auto type = types_.Find(inst.type);
    if (!type) Fail(label, "unknown information type '" + inst.type + "'");
    if (type->arity != static_cast<int>(inst.referents.size()))
      Fail(label, "information type " + inst.type + " takes " + std::to_string(type->arity) +
                      " referent(s), got " + std::to_string(inst.referents.size()));
    return inst;
  }

  void CheckOutputVariables(const Rps& rps) const {
    std::set<std::string> in_vars;
    for (const auto& in : rps.inputs)
      for (const auto& r : in.referents)
        if (!r.instantiated) in_vars.insert(r.name);
    for (const auto& r : rps.output.referents)
      if (!r.instantiated && !in_vars.count(r.name))
        throw ParseError(file_, line_, 1,
                         "variable " + r.name + " of the output " + rps.output.ToString() +
                             " does not appear among the inputs");
  }

  std::vector<Token> toks_;
  size_t pos_{0};
  const TypeRegistry& types_;
  const std::string& file_;
  int line_;
};

}  // namespace

std::vector<Rps> ParseConversion(const std::string& text, const TypeRegistry& types,
                                 const std::string& file, int line) {
  Parser p(Lex(text, file, line), types, file, line);
  return p.ParseRule(text);
}

std::vector<Rps> ParseRules(const std::string& text, const TypeRegistry& types,
                            const std::string& file) {
  std::vector<Rps> out;
  std::istringstream in(text);
  std::string l;
  int line = 0;
  while (std::getline(in, l)) {
    ++line;
    const auto hash = l.find('#');
    if (hash != std::string::npos) l = l.substr(0, hash);
    if (l.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto rules = ParseConversion(l, types, file, line);
    out.insert(out.end(), rules.begin(), rules.end());
  }
  return out;
}

std::vector<Rps> LoadRulesFile(const std::string& path, const TypeRegistry& types) {
  std::ifstream f(path);
  if (!f) throw ParseError(path, 0, 0, "cannot open rules file");
  std::stringstream ss;
  ss << f.rdbuf();
  return ParseRules(ss.str(), types, path);
}

}  // namespace iq

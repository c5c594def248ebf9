#include "iq/auction/protocol.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace iq::auction {

namespace {

bool Finite(double v) { return std::isfinite(v); }

/// A usable identifier: non-empty, at most kMaxIdLength, printable ASCII without whitespace
/// (bytes above 0x7f are refused too: they may not be UTF-8, and the summaries are JSON).
bool GoodId(const std::string& s) {
  if (s.empty() || s.size() > kMaxIdLength) return false;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u >= 0x7f) return false;
  }
  return true;
}

/// Members: non-empty, unique, usable ids.
bool GoodMembers(const std::vector<std::string>& members) {
  std::set<std::string> seen;
  for (const auto& m : members) {
    if (!GoodId(m) || !seen.insert(m).second) return false;
  }
  return true;
}

void CheckFunction(const SuccessFunction& f) {
  if (!(f.floor >= 0.0 && f.floor <= 1.0)) {
    throw std::invalid_argument("success function floor must be in [0, 1]");
  }
  if (!(f.exponent > 0.0) || !Finite(f.exponent)) {
    throw std::invalid_argument("success function exponent must be positive and finite");
  }
}

}  // namespace

SuccessModel SuccessModel::Standard() {
  SuccessModel m;
  for (const char* nav : {"goto", "goto-global", "goto-relative", "navigate"}) {
    m.Set(nav, SuccessFunction{0.8, 1.0});
  }
  m.Set("track", SuccessFunction{0.0, 2.0});
  m.Set("push-box", SuccessFunction{0.5, 1.0});
  m.Set("find-entity", SuccessFunction{0.9, 1.0});
  return m;
}

void SuccessModel::Set(const std::string& task_type, SuccessFunction f) {
  CheckFunction(f);
  by_type_[task_type] = f;
}

void SuccessModel::SetDefault(SuccessFunction f) {
  CheckFunction(f);
  default_ = f;
}

double SuccessModel::F(double quality, const std::string& task_type) const {
  if (!(quality >= 0.0 && quality <= 1.0)) {
    throw std::invalid_argument("coalition quality must be in [0, 1]");
  }
  const auto it = by_type_.find(task_type);
  const SuccessFunction& f = it == by_type_.end() ? default_ : it->second;
  return f.floor + (1.0 - f.floor) * std::pow(quality, f.exponent);
}

double SuccessModel::ExpectedCost(double cost, double quality, const std::string& task_type) const {
  if (!Finite(cost) || cost < 0.0) throw std::invalid_argument("coalition cost must be finite and >= 0");
  const double f = F(quality, task_type);
  if (f <= 0.0) return std::numeric_limits<double>::infinity();
  return cost / f;
}

std::optional<MissingInfo> ParseMissingInfo(const std::string& entry) {
  if (!GoodId(entry)) return std::nullopt;
  const auto colon = entry.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == entry.size()) return std::nullopt;
  return MissingInfo{entry.substr(0, colon), entry.substr(colon + 1)};
}

std::string ValidateAnnounce(const iq_lcm::task_announce_t& m) {
  if (!GoodId(m.task_id) || !GoodId(m.task_type) || !GoodId(m.ms_class)) return "empty id";
  if ((!m.target.empty() && !GoodId(m.target)) || (!m.parent_task_id.empty() && !GoodId(m.parent_task_id)))
    return "range";
  if (!Finite(m.reward) || !Finite(m.goal_x) || !Finite(m.goal_y) || !Finite(m.bid_deadline_s)) {
    return "nan";
  }
  if (m.reward <= 0.0 || m.bid_deadline_s < 0.0 || m.auction_id < 0) return "range";
  if (m.num_missing < 0 || m.num_missing > kMaxMissing ||
      static_cast<std::size_t>(m.num_missing) != m.missing.size()) {
    return "count";
  }
  for (const auto& e : m.missing) {
    if (!ParseMissingInfo(e)) return "missing";
  }
  return "";
}

std::string ValidateBid(const iq_lcm::bid_t& m) {
  if (!GoodId(m.task_id) || !GoodId(m.robot)) return "empty id";
  if (m.num_members < 0 || m.num_members > kMaxMembers ||
      static_cast<std::size_t>(m.num_members) != m.members.size() || m.num_missing < 0 ||
      m.num_missing > kMaxMissing || static_cast<std::size_t>(m.num_missing) != m.missing.size()) {
    return "count";
  }
  if (m.num_members == 0 && m.num_missing == 0) return "count";
  if (!Finite(m.cost) || !Finite(m.quality) || !Finite(m.expected_cost) || !Finite(m.reward)) {
    return "nan";
  }
  if (m.num_members > 0) {
    if (!GoodMembers(m.members)) return "members";
    bool leader_in = false;
    for (const auto& r : m.members) leader_in = leader_in || r == m.robot;
    if (!leader_in) return "members";
    if (m.cost < 0.0 || m.quality < 0.0 || m.quality > 1.0 || m.reward <= 0.0 ||
        m.expected_cost < m.cost * (1.0 - 1e-9)) {
      return "range";
    }
  }
  for (const auto& e : m.missing) {
    if (!ParseMissingInfo(e)) return "missing";
  }
  return "";
}

std::string ValidateAssign(const iq_lcm::task_assign_t& m) {
  if (!GoodId(m.task_id)) return "empty id";
  if (m.num_members < 0 || m.num_members > kMaxMembers ||
      static_cast<std::size_t>(m.num_members) != m.members.size()) {
    return "count";
  }
  if (!Finite(m.utility)) return "nan";
  if (m.auction_id < 0) return "range";
  if (m.winner.empty()) return m.members.empty() ? "" : "members";
  if (!GoodId(m.winner) || !GoodMembers(m.members)) return "members";
  for (const auto& r : m.members) {
    if (r == m.winner) return "";
  }
  return "members";
}

namespace {
/// Whether `s` is well-formed UTF-8 (what JSON output needs: a status detail goes into the
/// auctioneer's summary and journal as a string).
bool ValidUtf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n;
    unsigned char lo = 0x80, hi = 0xbf;  // the allowed range of the second byte
    if (c < 0x80) {
      n = 0;
    } else if (c >= 0xc2 && c <= 0xdf) {
      n = 1;
    } else if (c >= 0xe0 && c <= 0xef) {
      n = 2;
      if (c == 0xe0) lo = 0xa0;  // no overlong forms
      if (c == 0xed) hi = 0x9f;  // no surrogates
    } else if (c >= 0xf0 && c <= 0xf4) {
      n = 3;
      if (c == 0xf0) lo = 0x90;
      if (c == 0xf4) hi = 0x8f;  // at most U+10FFFF
    } else {
      return false;
    }
    for (int k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return false;
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (b < lo || b > hi) : (b & 0xc0) != 0x80) return false;
    }
    i += static_cast<std::size_t>(n) + 1;
  }
  return true;
}
}  // namespace

std::string ValidateStatus(const iq_lcm::task_status_t& m) {
  if (!GoodId(m.task_id) || !GoodId(m.robot)) return "empty id";
  if (m.status < iq_lcm::task_status_t::STARTED || m.status > iq_lcm::task_status_t::RELEASED) {
    return "range";
  }
  if (!Finite(m.progress)) return "nan";
  if (m.detail.size() > 4096) return "range";
  if (!ValidUtf8(m.detail)) return "utf8";
  return "";
}

std::string ValidateHeartbeat(const iq_lcm::heartbeat_t& m) {
  if (!GoodId(m.robot)) return "empty id";
  if (m.incarnation < 0) return "range";
  return "";
}

std::string ValidatePlan(const iq_lcm::ims_plan_t& m) {
  if (!GoodId(m.task_id)) return "empty id";
  if (m.num_steps <= 0 || m.num_steps > kMaxPlanSteps ||
      static_cast<std::size_t>(m.num_steps) != m.steps.size()) {
    return "count";
  }
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < m.steps.size(); ++i) {
    const auto& s = m.steps[i];
    if (!GoodId(s.step_id) || !GoodId(s.task_id)) return "empty id";
    if (!s.robot.empty() && !GoodId(s.robot)) return "empty id";
    if (s.num_after < 0 || s.num_after > kMaxPlanSteps ||
        static_cast<std::size_t>(s.num_after) != s.after.size()) {
      return "count";
    }
    if (!index.emplace(s.step_id, i).second) return "steps";
  }
  for (const auto& s : m.steps) {
    for (const auto& a : s.after) {
      if (index.find(a) == index.end() || a == s.step_id) return "steps";
    }
  }
  // Kahn's algorithm: a partial order has no cycle. O(steps + edges).
  std::vector<int> indegree(m.steps.size(), 0);
  std::vector<std::vector<std::size_t>> next(m.steps.size());
  for (std::size_t i = 0; i < m.steps.size(); ++i) {
    for (const auto& a : m.steps[i].after) {
      next[index[a]].push_back(i);
      ++indegree[i];
    }
  }
  std::vector<std::size_t> ready;
  for (std::size_t i = 0; i < indegree.size(); ++i) {
    if (indegree[i] == 0) ready.push_back(i);
  }
  std::size_t seen = 0;
  while (!ready.empty()) {
    const std::size_t i = ready.back();
    ready.pop_back();
    ++seen;
    for (const std::size_t j : next[i]) {
      if (--indegree[j] == 0) ready.push_back(j);
    }
  }
  return seen == m.steps.size() ? "" : "steps";
}

void FixCounts(iq_lcm::task_announce_t& m) { m.num_missing = static_cast<int16_t>(m.missing.size()); }

void FixCounts(iq_lcm::bid_t& m) {
  m.num_members = static_cast<int16_t>(m.members.size());
  m.num_missing = static_cast<int16_t>(m.missing.size());
}

void FixCounts(iq_lcm::task_assign_t& m) { m.num_members = static_cast<int16_t>(m.members.size()); }

void FixCounts(iq_lcm::ims_plan_t& m) {
  m.num_steps = static_cast<int16_t>(m.steps.size());
  for (auto& s : m.steps) s.num_after = static_cast<int16_t>(s.after.size());
}

}  // namespace iq::auction

#include "models/gearbox/json_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "lib/error.h"
#include "models/gearbox/spelling.h"

namespace edrive::json {

namespace {

// Refuses a key given twice in one object while parsing: nlohmann::json would keep the last value silently.
// Follows the path of the current value (object keys, array indices) to name where it happened.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string file) : file_(std::move(file)) {}

  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start || event == E::array_start || event == E::value) count_array_element();
    if (event == E::object_start) frames_.push_back({false, 0, {}, ""});
    if (event == E::array_start) frames_.push_back({true, 0, {}, ""});
    if (event == E::object_end || event == E::array_end) frames_.pop_back();
    if (event == E::key) {
      Frame& f = frames_.back();
      f.key = parsed.get<std::string>();
      if (!f.keys.insert(f.key).second)
        throw InputError(fmt::format("{}: {}: duplicate key (the later value would silently replace the first)", file_, path()));
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t next_index;
    std::set<std::string> keys;
    std::string key;
  };
  void count_array_element() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().next_index;
  }
  std::string path() const {
    std::string p;
    for (const auto& f : frames_) p += "/" + (f.array ? std::to_string(f.next_index - 1) : f.key);
    return p;
  }
  std::string file_;
  std::vector<Frame> frames_;
};

}  // namespace

nlohmann::json parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(fmt::format("{}: empty file", path));
  try {
    return nlohmann::json::parse(text, DuplicateKeyCheck(path), true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::parse_error& e) {
    // Translate the byte offset into line and column.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    int line = 1, col = 1;
    for (std::size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    std::string what = e.what();
    const auto pos = what.find("parse error");
    throw InputError(fmt::format("{}:{}:{}: malformed JSON: {}", path, line, col, pos == std::string::npos ? what : what.substr(pos)));
  } catch (const nlohmann::json::exception& e) {
    // Not a parse_error: a number too large for a double (out_of_range.406, e.g. 1e400). Found by fuzzing.
    throw InputError(fmt::format("{}: malformed JSON: {}", path, e.what()));
  }
}

void Node::fail(const std::string& key, const std::string& problem) const {
  throw InputError(fmt::format("{}: {}{}{}: {}", file_, path_.empty() ? "" : path_, key.empty() ? "" : "/", key, problem));
}

bool Node::has(const std::string& key) const {
  note(key);
  return j_->is_object() && j_->contains(key);
}

const nlohmann::json& Node::raw() const {
  ledger_->whole.insert(path_);
  return *j_;
}

std::vector<std::string> Node::keys() const {
  if (!j_->is_object()) fail("", "must be an object");
  std::vector<std::string> out;
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    if (it.key() == "comment") continue;
    note(it.key());
    out.push_back(it.key());
  }
  return out;
}

void Node::reject_if_present(const std::string& key, const std::string& why) const {
  if (has(key)) fail(key, why);
}

void Node::check_known_keys() const { check_object(*j_, path_); }

void Node::check_object(const nlohmann::json& j, const std::string& path) const {
  if (ledger_->whole.count(path) != 0) return;
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_object(j[i], fmt::format("{}/{}", path, i));
    return;
  }
  if (!j.is_object()) return;
  const auto found = ledger_->asked.find(path);
  const std::set<std::string> none;
  const std::set<std::string>& asked = found == ledger_->asked.end() ? none : found->second;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "comment") continue;
    if (asked.count(it.key()) == 0) {
      const std::vector<std::string> known(asked.begin(), asked.end());
      const auto suggestion = closest_name(it.key(), known);
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(fmt::format("{}: {}/{}: unknown key{}", file_, path, it.key(),
                                   suggestion ? fmt::format("; did you mean '{}'?", *suggestion)
                                              : fmt::format(" (known here: {})", list.empty() ? "comment" : list + ", comment")));
    }
    check_object(it.value(), path + "/" + it.key());
  }
}

const nlohmann::json& Node::member(const std::string& key) const {
  note(key);
  if (!j_->is_object()) fail("", "must be an object");
  auto it = j_->find(key);
  if (it == j_->end()) fail(key, "required field is missing");
  return *it;
}

Node Node::child(const std::string& key) const {
  const auto& m = member(key);
  if (!m.is_object()) fail(key, "must be an object");
  return Node(m, file_, path_ + "/" + key, ledger_);
}

std::vector<Node> Node::array(const std::string& key) const {
  const auto& m = member(key);
  if (!m.is_array()) fail(key, "must be an array");
  std::vector<Node> out;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!m[i].is_object()) fail(fmt::format("{}/{}", key, i), "must be an object");
    out.push_back(Node(m[i], file_, fmt::format("{}/{}/{}", path_, key, i), ledger_));
  }
  return out;
}

std::vector<Node> Node::optional_array(const std::string& key) const {
  if (!has(key)) return {};
  return array(key);
}

std::vector<std::string> Node::string_array(const std::string& key) const {
  if (!has(key)) return {};
  const auto& m = member(key);
  if (!m.is_array()) fail(key, "must be an array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!m[i].is_string()) fail(fmt::format("{}/{}", key, i), "must be a string");
    out.push_back(m[i].get<std::string>());
  }
  return out;
}

std::string Node::string(const std::string& key) const {
  const auto& m = member(key);
  if (!m.is_string()) fail(key, fmt::format("must be a string (got {})", m.dump()));
  return m.get<std::string>();
}

std::string Node::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

double Node::number(const std::string& key, double lo, double hi, bool lo_open) const {
  const auto& m = member(key);
  if (!m.is_number()) fail(key, fmt::format("must be a number (got {})", m.dump()));
  const double v = m.get<double>();
  if (!std::isfinite(v)) fail(key, "must be finite");
  if (lo_open ? !(v > lo) : !(v >= lo)) fail(key, fmt::format("must be {} {} (got {})", lo_open ? ">" : ">=", lo, v));
  if (!(v <= hi)) fail(key, fmt::format("must be <= {} (got {})", hi, v));
  return v;
}

double Node::number_or(const std::string& key, double fallback, double lo, double hi, bool lo_open) const {
  return has(key) ? number(key, lo, hi, lo_open) : fallback;
}

int Node::integer(const std::string& key, int lo, int hi) const {
  const auto& m = member(key);
  if (!m.is_number_integer()) fail(key, fmt::format("must be an integer (got {})", m.dump()));
  const auto v = m.get<long long>();
  if (v < lo || v > hi) fail(key, fmt::format("must be in {}..{} (got {})", lo, hi, v));
  return static_cast<int>(v);
}

std::pair<double, double> Node::interval(const std::string& key, double lo, double hi) const {
  const auto& m = member(key);
  if (!m.is_array() || m.size() != 2 || !m[0].is_number() || !m[1].is_number())
    fail(key, fmt::format("must be a pair of numbers [low, high] (got {})", m.dump()));
  const double a = m[0].get<double>(), b = m[1].get<double>();
  if (!(a >= lo && b <= hi)) fail(key, fmt::format("must lie within [{}, {}] (got [{}, {}])", lo, hi, a, b));
  if (!(a < b)) fail(key, fmt::format("low end {} must be below the high end {}", a, b));
  return {a, b};
}

bool Node::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto& m = member(key);
  if (!m.is_boolean()) fail(key, fmt::format("must be true or false (got {})", m.dump()));
  return m.get<bool>();
}

std::string Node::one_of(const std::string& key, const std::vector<std::string>& allowed) const {
  const std::string v = string(key);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, fmt::format("unknown value '{}' (allowed: {})", v, list));
}

}  // namespace edrive::json

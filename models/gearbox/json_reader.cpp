#include "models/gearbox/json_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive::json {

nlohmann::json parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(fmt::format("{}: empty file", path));
  try {
    return nlohmann::json::parse(text, nullptr, true, /*ignore_comments=*/true);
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

bool Node::has(const std::string& key) const { return j_->is_object() && j_->contains(key); }

const nlohmann::json& Node::member(const std::string& key) const {
  if (!j_->is_object()) fail("", "must be an object");
  auto it = j_->find(key);
  if (it == j_->end()) fail(key, "required field is missing");
  return *it;
}

Node Node::child(const std::string& key) const {
  const auto& m = member(key);
  if (!m.is_object()) fail(key, "must be an object");
  return Node(m, file_, path_ + "/" + key);
}

std::vector<Node> Node::array(const std::string& key) const {
  const auto& m = member(key);
  if (!m.is_array()) fail(key, "must be an array");
  std::vector<Node> out;
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!m[i].is_object()) fail(fmt::format("{}/{}", key, i), "must be an object");
    out.emplace_back(m[i], file_, fmt::format("{}/{}/{}", path_, key, i));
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

std::string Node::one_of_or(const std::string& key, const std::vector<std::string>& allowed, const std::string& fallback) const {
  return has(key) ? one_of(key, allowed) : fallback;
}

}  // namespace edrive::json

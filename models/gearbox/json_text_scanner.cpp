#include "models/gearbox/json_text_scanner.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/error.h"

namespace edrive::json {

namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
// Characters that end a number or literal.
bool ends_scalar(char c) { return is_space(c) || c == ',' || c == ']' || c == '}' || c == ':' || c == '/'; }
}  // namespace

const TextMember* TextObject::find(const std::string& key) const {
  const TextMember* found = nullptr;
  for (const auto& m : members)
    if (m.key == key) found = &m;  // nlohmann::json keeps the last of repeated keys
  return found;
}

TextScanner::TextScanner(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

void TextScanner::fail(std::size_t pos, const std::string& problem) const {
  int line = 1, col = 1;
  for (std::size_t i = 0; i < pos && i < text_.size(); ++i) {
    if (text_[i] == '\n') { ++line; col = 1; } else { ++col; }
  }
  throw InputError(fmt::format("{}:{}:{}: {}", file_, line, col, problem));
}

TextSpan TextScanner::root() const {
  const std::size_t start = text_.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  const std::size_t begin = skip_blank(start);
  return {begin, value_end(begin)};
}

std::size_t TextScanner::skip_blank(std::size_t pos) const {
  while (pos < text_.size()) {
    if (is_space(text_[pos])) {
      ++pos;
    } else if (is_comment_at(pos)) {
      pos = comment_end(pos);
      if (pos < text_.size() && text_[pos] == '\0') ++pos;  // the NUL that ended a line comment belongs to it
    } else {
      break;
    }
  }
  return pos;
}

bool TextScanner::is_comment_at(std::size_t pos) const {
  return pos + 1 < text_.size() && text_[pos] == '/' && (text_[pos + 1] == '/' || text_[pos + 1] == '*');
}

std::size_t TextScanner::comment_end(std::size_t pos) const {
  if (text_[pos + 1] == '/') {
    // As nlohmann::json reads it: a line comment ends at a line feed, a carriage return or a NUL byte.
    const auto end = text_.find_first_of(std::string_view("\n\r\0", 3), pos + 2);
    return end == std::string_view::npos ? text_.size() : end;
  }
  const auto close = text_.find("*/", pos + 2);
  if (close == std::string_view::npos) fail(pos, "unterminated comment");
  return close + 2;
}

std::size_t TextScanner::string_end(std::size_t open) const {
  for (std::size_t i = open + 1; i < text_.size(); ++i) {
    if (text_[i] == '\\') ++i;  // the escaped character cannot end the string
    else if (text_[i] == '"') return i + 1;
  }
  fail(open, "unterminated string");
}

std::size_t TextScanner::container_end(std::size_t open) const {
  std::string closers;  // a stack, not recursion: deep nesting cannot overflow the call stack
  std::size_t i = open;
  while (i < text_.size()) {
    const char c = text_[i];
    if (c == '"') {
      i = string_end(i);
      continue;
    }
    if (is_comment_at(i)) {
      i = comment_end(i);
      continue;
    }
    if (c == '{' || c == '[') closers.push_back(c == '{' ? '}' : ']');
    if (c == '}' || c == ']') {
      if (closers.empty() || closers.back() != c) fail(i, fmt::format("unexpected '{}'", c));
      closers.pop_back();
      if (closers.empty()) return i + 1;
    }
    ++i;
  }
  fail(open, "unterminated object or array");
}

std::size_t TextScanner::value_end(std::size_t pos) const {
  if (pos >= text_.size()) fail(pos, "value expected");
  if (text_[pos] == '"') return string_end(pos);
  if (text_[pos] == '{' || text_[pos] == '[') return container_end(pos);
  std::size_t end = pos;
  while (end < text_.size() && !ends_scalar(text_[end])) ++end;
  if (end == pos) fail(pos, "value expected");
  return end;
}

TextObject TextScanner::object_at(std::size_t open) const {
  if (open >= text_.size() || text_[open] != '{') fail(open, "object expected");
  TextObject obj;
  std::size_t pos = skip_blank(open + 1);
  if (pos < text_.size() && text_[pos] == '}') {
    obj.span = {open, pos + 1};
    return obj;
  }
  while (true) {
    if (pos >= text_.size() || text_[pos] != '"') fail(pos, "key expected");
    TextMember m;
    m.key_span = {pos, string_end(pos)};
    try {
      m.key = nlohmann::json::parse(text_.substr(pos, m.key_span.end - pos)).get<std::string>();
    } catch (const nlohmann::json::exception&) {
      fail(pos, "malformed key");
    }
    pos = skip_blank(m.key_span.end);
    if (pos >= text_.size() || text_[pos] != ':') fail(pos, "':' expected");
    const std::size_t value = skip_blank(pos + 1);
    m.value = {value, value_end(value)};
    obj.members.push_back(std::move(m));
    pos = skip_blank(obj.members.back().value.end);
    if (pos < text_.size() && text_[pos] == ',') {
      pos = skip_blank(pos + 1);
      continue;
    }
    if (pos < text_.size() && text_[pos] == '}') break;
    fail(pos, "',' or '}' expected");
  }
  obj.span = {open, pos + 1};
  return obj;
}

std::optional<TextSpan> TextScanner::find(const std::vector<std::string>& path) const {
  TextSpan span = root();
  std::string where;
  for (const auto& key : path) {
    if (text_[span.begin] != '{') fail(span.begin, fmt::format("{}: must be an object", where.empty() ? "the root" : where));
    const TextObject obj = object_at(span.begin);
    const TextMember* m = obj.find(key);
    if (m == nullptr) return std::nullopt;
    span = m->value;
    where += "/" + key;
  }
  return span;
}

}  // namespace edrive::json

#include "models/gearbox/json_text_patch.h"

#include <fmt/format.h>

#include "lib/error.h"
#include "models/gearbox/json_text_scanner.h"

namespace edrive::json {

namespace {

// How the members of an object are laid out, read off its existing members.
struct Layout {
  bool multi_line = false;
  std::string indent;         // multi-line: in front of each member
  std::string unit = "  ";    // multi-line: one more nesting level
  std::string gap = " ";      // one line: after each comma
  std::string colon = ": ";   // between a key and its value
  std::string newline = "\n";
};

bool is_blank(std::string_view s) { return s.find_first_not_of(" \t") == std::string_view::npos; }
// nlohmann::json ends a line comment at a carriage return too, so a lone CR is a line break here as well.
bool has_line_break(std::string_view s) { return s.find_first_of("\r\n") != std::string_view::npos; }

// The spaces and tabs that start the line containing `pos`.
std::string line_indent(std::string_view text, std::size_t pos) {
  const auto nl = pos == 0 ? std::string_view::npos : text.find_last_of("\r\n", pos - 1);
  const std::size_t start = nl == std::string_view::npos ? 0 : nl + 1;
  std::size_t end = start;
  while (end < pos && (text[end] == ' ' || text[end] == '\t')) ++end;
  return std::string(text.substr(start, end - start));
}

std::string_view between(std::string_view text, std::size_t begin, std::size_t end) { return text.substr(begin, end - begin); }

// One line: the spacing after the commas (or after the '{' if there is one member only).
std::string one_line_gap(std::string_view lead, std::size_t members, const std::string& colon) {
  const std::string_view gap = lead.substr(lead.find_first_of(",{") + 1);
  if (!is_blank(gap)) return " ";  // a comment in between: no spacing to copy
  if (members > 1 || !gap.empty()) return std::string(gap);
  return colon.find(' ') == std::string::npos ? "" : " ";  // {"a":1} is compact, {"a": 1} is not
}

Layout layout_of(std::string_view text, const TextObject& obj) {
  Layout l;
  if (text.find("\r\n") != std::string_view::npos) l.newline = "\r\n";
  const std::string own = line_indent(text, obj.span.begin);
  if (obj.members.empty()) {
    l.multi_line = has_line_break(between(text, obj.span.begin, obj.span.end));
    l.indent = own + l.unit;
    return l;
  }
  const TextMember& last = obj.members.back();
  const std::size_t before = obj.members.size() > 1 ? obj.members[obj.members.size() - 2].value.end : obj.span.begin;
  const std::string_view lead = between(text, before, last.key_span.begin);
  const std::string_view colon = between(text, last.key_span.end, last.value.begin);
  if (colon.find_first_of("/\r\n") == std::string_view::npos) l.colon = std::string(colon);
  l.multi_line = has_line_break(lead);
  l.indent = line_indent(text, last.key_span.begin);
  if (l.indent.size() > own.size() && l.indent.compare(0, own.size(), own) == 0) l.unit = l.indent.substr(own.size());
  if (!l.multi_line) l.gap = one_line_gap(lead, obj.members.size(), l.colon);
  return l;
}

// `value` as JSON text; objects in the layout `l`, their members at `indent` + one unit when multi-line.
std::string render(const nlohmann::ordered_json& value, const Layout& l, const std::string& indent) {
  if (!value.is_object() || value.empty()) return value.dump();
  const std::string inner = indent + l.unit;
  std::string out = "{";
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (!first) out += l.multi_line ? "," : "," + l.gap;
    if (l.multi_line) out += l.newline + inner;
    out += nlohmann::json(it.key()).dump() + l.colon + render(it.value(), l, inner);
    first = false;
  }
  return out + (l.multi_line ? l.newline + indent : "") + "}";
}

bool same_value(std::string_view old_text, const nlohmann::ordered_json& value) {
  try {
    return nlohmann::json::parse(old_text, nullptr, true, /*ignore_comments=*/true) == nlohmann::json::parse(value.dump());
  } catch (const nlohmann::json::exception&) {
    return false;  // not comparable: replace it
  }
}

// The end of the comments that follow `pos` on the same line (a new member goes after them, not inside them).
std::size_t after_trailing_comments(const TextScanner& scanner, std::size_t pos) {
  const std::string_view text = scanner.text();
  std::size_t end = pos;
  while (true) {
    std::size_t p = end;
    while (p < text.size() && (text[p] == ' ' || text[p] == '\t')) ++p;
    if (!scanner.is_comment_at(p)) return end;
    const std::size_t close = scanner.comment_end(p);
    if (text[p + 1] == '/') return close < text.size() && text[close] == '\0' ? close + 1 : close;  // up to the line break
    if (has_line_break(between(text, p, close))) return end;  // a block comment over lines: the member goes before it
    end = close;
  }
}

std::string insert_into_empty(std::string_view text, const TextObject& obj, const Layout& l, const std::string& member) {
  std::string out(text);
  const std::size_t close = obj.span.end - 1;
  if (!l.multi_line) return out.insert(close, member);
  // The new member on its own line above the closing brace (after any comment lines inside the braces).
  const std::size_t nl = text.find_last_of("\r\n", close);  // after the '{': the object spans lines
  if (is_blank(between(text, nl + 1, close))) {
    const std::size_t at = text[nl] == '\n' && text[nl - 1] == '\r' ? nl - 1 : nl;
    return out.insert(at, l.newline + l.indent + member);
  }
  return out.insert(close, l.newline + l.indent + member + l.newline + line_indent(text, obj.span.begin));
}

std::string insert_member(const TextScanner& scanner, const TextObject& obj, const Layout& l, const std::string& member) {
  const std::string_view text = scanner.text();
  if (obj.members.empty()) return insert_into_empty(text, obj, l, member);
  std::string out(text);
  const std::size_t last_end = obj.members.back().value.end;
  if (!l.multi_line) return out.insert(last_end, "," + l.gap + member);
  out.insert(after_trailing_comments(scanner, last_end), l.newline + l.indent + member);
  return out.insert(last_end, ",");  // the comma belongs right after the value, before a trailing comment
}

std::string pointer(const std::vector<std::string>& path) {
  std::string p;
  for (const auto& k : path) p += "/" + k;
  return p.empty() ? "the root" : p;
}

}  // namespace

std::string set_member(std::string_view text, const std::vector<std::string>& object_path, const std::string& key,
                       const nlohmann::ordered_json& value, const std::string& file) {
  const TextScanner scanner(text, file);
  const auto at = scanner.find(object_path);
  if (!at) throw InputError(fmt::format("{}: {}: no such object", file, pointer(object_path)));
  if (text[at->begin] != '{') throw InputError(fmt::format("{}: {}: must be an object", file, pointer(object_path)));
  const TextObject obj = scanner.object_at(at->begin);
  const Layout l = layout_of(text, obj);
  if (const TextMember* m = obj.find(key)) {
    if (same_value(between(text, m->value.begin, m->value.end), value)) return std::string(text);
    const std::string replacement = render(value, l, line_indent(text, m->key_span.begin));
    return std::string(text).replace(m->value.begin, m->value.end - m->value.begin, replacement);
  }
  return insert_member(scanner, obj, l, nlohmann::json(key).dump() + l.colon + render(value, l, l.indent));
}

}  // namespace edrive::json

// Byte positions of the values in a JSON text, so a data file can be edited without re-serialising it
// (json_text_patch.h keeps the user's key order, comments and number spelling). Reads what json::parse_file
// accepts: strings with escapes, numbers, literals, nested objects and arrays, // and /* */ comments, a UTF-8
// byte-order mark. It does not validate scalars: callers parse the text with nlohmann::json first.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace edrive::json {

// Bytes [begin, end) of the text.
struct TextSpan {
  std::size_t begin = 0, end = 0;
};

struct TextMember {
  std::string key;  // decoded (escapes resolved)
  TextSpan key_span;  // with the quotes
  TextSpan value;
};

struct TextObject {
  TextSpan span;  // from the '{' to after the '}'
  std::vector<TextMember> members;  // in text order
  // The member a parser keeps for `key` (the last one if a key repeats); nullptr if there is none.
  const TextMember* find(const std::string& key) const;
};

class TextScanner {
 public:
  // Errors name `file` with line and column.
  TextScanner(std::string_view text, std::string file);

  std::string_view text() const { return text_; }
  TextSpan root() const;
  // The object whose '{' is at `open`.
  TextObject object_at(std::size_t open) const;
  // The value at `path` (object keys from the root; the root for an empty path), nullopt if a key is missing.
  // Throws InputError if a value on the way is not an object.
  std::optional<TextSpan> find(const std::vector<std::string>& path) const;
  // First byte at or after `pos` that is not whitespace or inside a comment.
  std::size_t skip_blank(std::size_t pos) const;
  // The end of the value that starts at `pos`.
  std::size_t value_end(std::size_t pos) const;
  // A "//" or "/*" at `pos`.
  bool is_comment_at(std::size_t pos) const;
  // The end of the comment at `pos`: after the "*/", or at the character that ends a line comment (line feed,
  // carriage return or NUL, as nlohmann::json reads it).
  std::size_t comment_end(std::size_t pos) const;

 private:
  std::size_t string_end(std::size_t open) const;
  std::size_t container_end(std::size_t open) const;
  [[noreturn]] void fail(std::size_t pos, const std::string& problem) const;

  std::string_view text_;
  std::string file_;
};

}  // namespace edrive::json

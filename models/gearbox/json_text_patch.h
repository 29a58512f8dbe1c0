// Edits a JSON text instead of re-serialising it (`edrive diagnose --apply`): every byte outside the edited
// value stays as it was (key order, comments, line breaks, the spelling of untouched numbers), so a diff against
// the user's file shows the edit only.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace edrive::json {

// Sets `key` in the object at `object_path` (keys from the root; {} = the root) to `value`:
//  - key present with an equal value (compared as JSON): the text is returned unchanged;
//  - key present with another value: the value's bytes are replaced;
//  - key absent: a member is added after the last one in the layout of its neighbours (on its own line at their
//    indentation, or on the same line with their spacing; an empty object: one line unless it spans lines).
// An object in `value` is written in that layout too, its members in their order. Throws InputError naming
// `file` if the object is missing or not an object, or the text is malformed.
std::string set_member(std::string_view text, const std::vector<std::string>& object_path, const std::string& key,
                       const nlohmann::ordered_json& value, const std::string& file);

}  // namespace edrive::json

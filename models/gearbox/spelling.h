// Suggestions for misspelled names: "did you mean 'R_a_um'?" for "R_a_mu".
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace edrive::json {

// Levenshtein distance (insert, delete, substitute one character), ignoring ASCII case.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate closest to `word`, if it is close enough to be a plausible misspelling: distance at most
// max(2, len(word) / 3). Ties go to the first candidate.
std::optional<std::string> closest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace edrive::json

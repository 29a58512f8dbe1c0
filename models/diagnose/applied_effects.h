// `edrive diagnose --apply`: a copy of the gearbox data file with the accepted effects switched on,
// "effects": {"comment": ..., "<id>": beta}. The copy is the user's text with only those values changed or added
// (json_text_patch.h), so a diff against the original shows the effects and nothing else.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace edrive::diagnose {

// The note written into the "effects" object.
inline constexpr const char* kAppliedEffectsComment =
    "effects accepted by edrive diagnose (beta values); remove an entry to switch the effect off";

// `text` (the data file `file`) with each beta set in the root's "effects" object and the comment set there; an
// "effects" that is missing or not an object is replaced by a new object. Checks that the result parses to the
// same JSON as the parsed file with those values set; throws Error naming `file` if not, InputError if the text is
// malformed or its root is not an object.
std::string apply_effects_to_text(std::string_view text, const std::vector<std::pair<std::string, double>>& betas,
                                  const std::string& file);

// Reads `model_path`, writes the patched copy to `out` through `out`.part, renamed when complete. Errors name the
// file.
void write_applied_effects(const std::string& model_path, const std::string& out,
                           const std::vector<std::pair<std::string, double>>& betas);

}  // namespace edrive::diagnose

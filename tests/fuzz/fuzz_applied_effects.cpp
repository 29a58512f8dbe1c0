// libFuzzer harness: any bytes as a gearbox data file for diagnose::apply_effects_to_text, the text patcher behind
// `edrive diagnose --apply` (json_text_patch). Bad input is answered with an InputError; the patcher's own check
// (the patched text must parse to the re-serialised document) throws a plain edrive::Error, which is a finding here:
// the patch changed more or less than the effects. So is anything else escaping, a crash, a report or a hang.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lib/error.h"
#include "models/diagnose/applied_effects.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    edrive::diagnose::apply_effects_to_text(text, {{"windage_w3", 0.25}, {"mesh_mu_scale", -1e-3}}, "fuzz.json");
  } catch (const edrive::InputError&) {
  } catch (const edrive::Error&) {
    __builtin_trap();  // the patched text is not the document with the effects set
  }
  return 0;
}

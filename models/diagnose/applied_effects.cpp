#include "models/diagnose/applied_effects.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "models/gearbox/json_reader.h"
#include "models/gearbox/json_text_patch.h"
#include "models/gearbox/json_text_scanner.h"

namespace edrive::diagnose {

namespace {

using Betas = std::vector<std::pair<std::string, double>>;

nlohmann::json parse_text(std::string_view text, const std::string& file) {
  try {
    return nlohmann::json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for a number like 1e400
    throw InputError(fmt::format("{}: malformed JSON: {}", file, e.what()));
  }
}

// The document --apply wrote when it re-serialised the file: the reference the patched text must parse to.
nlohmann::json expected_document(nlohmann::json doc, const Betas& betas) {
  nlohmann::json fx = doc.contains("effects") && doc["effects"].is_object() ? doc["effects"] : nlohmann::json::object();
  for (const auto& [id, beta] : betas) fx[id] = beta;
  fx["comment"] = kAppliedEffectsComment;
  doc["effects"] = fx;
  return doc;
}

std::string with_effects(std::string_view text, const Betas& betas, const std::string& file) {
  const json::TextScanner scanner(text, file);
  const auto fx = scanner.find({"effects"});
  if (fx && text[fx->begin] == '{') {
    std::string out(text);
    for (const auto& [id, beta] : betas) out = json::set_member(out, {"effects"}, id, beta, file);
    return json::set_member(out, {"effects"}, "comment", kAppliedEffectsComment, file);
  }
  nlohmann::ordered_json block = nlohmann::ordered_json::object();
  block["comment"] = kAppliedEffectsComment;  // first: it says what the entries below are
  for (const auto& [id, beta] : betas) block[id] = beta;
  return json::set_member(text, {}, "effects", block, file);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string apply_effects_to_text(std::string_view text, const Betas& betas, const std::string& file) {
  const nlohmann::json original = parse_text(text, file);
  if (!original.is_object()) throw InputError(fmt::format("{}: the root must be an object", file));
  std::string out = with_effects(text, betas, file);
  if (parse_text(out, file) != expected_document(original, betas))
    throw Error(fmt::format("{}: the patched copy does not parse to the data file with the effects set (json_text_patch bug)", file));
  return out;
}

void write_applied_effects(const std::string& model_path, const std::string& out, const Betas& betas) {
  json::parse_file(model_path);  // malformed JSON is reported with line and column
  const std::string text = apply_effects_to_text(read_text(model_path), betas, model_path);
  const std::string tmp = out + ".part";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw InputError(fmt::format("{}: cannot open for writing", out));
    f << text;
    f.close();
    if (!f) {
      std::remove(tmp.c_str());
      throw InputError(fmt::format("{}: write failed", out));
    }
  }
  if (std::rename(tmp.c_str(), out.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(fmt::format("{}: cannot write (rename from {})", out, tmp));
  }
}

}  // namespace edrive::diagnose

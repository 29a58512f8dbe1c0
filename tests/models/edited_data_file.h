// The shipped eRAD2450 data file with an edit applied (nlohmann::json), written to the test temp dir: the small
// bad copies the strictness and consistency tests read.
#pragma once

#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace edrive::test {

inline std::string shipped_erad2450() { return std::string(EDRIVE_SOURCE_DIR) + "/models/erad2450/erad2450.json"; }

inline nlohmann::json shipped_erad2450_json() {
  std::ifstream in(shipped_erad2450());
  return nlohmann::json::parse(in, nullptr, true, /*ignore_comments=*/true);
}

inline std::string write_temp_text(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

inline std::string edited_erad2450(const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = shipped_erad2450_json();
  edit(j);
  return write_temp_text(name, j.dump(1));
}

}  // namespace edrive::test

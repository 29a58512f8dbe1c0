// What the commands share: where the bundled data lives, and options of the form NAME=VALUE.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "lib/error.h"

#ifndef EDRIVE_MODELS_DIR
#define EDRIVE_MODELS_DIR "models"
#endif

namespace edrive::cli {

// The project's models/ directory (bundled gearbox data, measurements, cycles).
inline std::string models_dir() { return EDRIVE_MODELS_DIR; }
inline std::string default_model() { return models_dir() + "/erad2450/erad2450.json"; }
inline std::string default_measured() { return models_dir() + "/erad2450/measured_loss_40C.csv"; }

// Splits "NAME=VALUE" with VALUE a finite number (the whole text after '=': "5x", "nan" and "" are refused).
// Errors name the option and the text: "--set 'a=x': 'x' is not a finite number" ("value" is what VALUE is called
// in the message, e.g. "beta").
inline std::pair<std::string, double> parse_name_value(const std::string& text, const std::string& option,
                                                       const std::string& value = "value") {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("{} '{}': expected NAME={}", option, text, value));
  const std::string number = text.substr(eq + 1);
  double x = 0.0;
  std::size_t used = 0;
  try {
    x = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (number.empty() || used != number.size() || !std::isfinite(x))
    throw InputError(fmt::format("{} '{}': {} '{}' is not a finite number", option, text, value, number));
  return {text.substr(0, eq), x};
}

}  // namespace edrive::cli

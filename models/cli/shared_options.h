// The options every command spells the same way (README "Command line", the options table), and the
// deprecated spellings kept for users' scripts: hidden from --help, same value, a one-line note on stderr.
#pragma once

#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace edrive::cli {

// Help texts of the shared options.
inline constexpr const char* kNoiseKHelp = "standard deviation of the oil temperature noise [K]";
inline constexpr const char* kQuietHelp = "short report: no tables on the terminal";

// The type of one value of an option bound to T (a vector option takes its values one at a time).
template <typename T>
struct OptionValue {
  using type = T;
};
template <typename U>
struct OptionValue<std::vector<U>> {
  using type = U;
};

// Adds `old_name` as a hidden alias of `new_name`, writing the same variable and held to `check` (the new
// option's check); using it prints "edrive: note: OLD is deprecated, use NEW" on stderr. A refused value is
// reported as "OLD: why", a value of the wrong type as "OLD: 'TEXT' is not a valid value" (CLI11 leaves the
// name of a hidden option out of its own messages). Returns the option (for a delimiter).
template <typename T>
CLI::Option* add_deprecated_alias(CLI::App* command, const std::string& old_name, const std::string& new_name, T& value,
                                  const CLI::Validator& check = CLI::Validator()) {
  return command->add_option(old_name, value, "deprecated spelling of " + new_name)
      ->group("")
      ->each([old_name, new_name, check, noted = false](const std::string& text) mutable {
        if (!noted) std::cerr << "edrive: note: " << old_name << " is deprecated, use " << new_name << "\n";
        noted = true;
        typename OptionValue<T>::type converted{};
        if (!CLI::detail::lexical_cast(text, converted))
          throw CLI::ParseError(old_name + ": '" + text + "' is not a valid value", CLI::ExitCodes::ConversionError);
        std::string copy = text;
        const std::string why = check(copy);
        if (!why.empty()) throw CLI::ParseError(old_name + ": " + why, CLI::ExitCodes::ValidationError);
      });
}

}  // namespace edrive::cli

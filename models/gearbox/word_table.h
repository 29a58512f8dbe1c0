// A vocabulary of a data file: the words a field may take and the enum value each one means, e.g.
// {"tapered_roller", BearingType::TaperedRoller}. The reader turns a word into its value once
// (json::Node::word); later code works with the enum and can print the word back (word_for).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace edrive {

template <class E>
struct Word {
  std::string_view text;
  E value;
};

template <class E, std::size_t N>
using WordTable = std::array<Word<E>, N>;

// The value a word means, or nothing if the word is not in the table.
template <class E, std::size_t N>
constexpr std::optional<E> value_for(std::string_view text, const WordTable<E, N>& table) {
  for (const auto& w : table)
    if (w.text == text) return w.value;
  return std::nullopt;
}

// The word of a value (every value of a table has one; a value outside it gives "?").
template <class E, std::size_t N>
constexpr std::string_view word_for(E value, const WordTable<E, N>& table) {
  for (const auto& w : table)
    if (w.value == value) return w.text;
  return "?";
}

// The words in table order (for "allowed: ..." in error messages).
template <class E, std::size_t N>
std::vector<std::string> words_of(const WordTable<E, N>& table) {
  std::vector<std::string> out;
  for (const auto& w : table) out.emplace_back(w.text);
  return out;
}

}  // namespace edrive

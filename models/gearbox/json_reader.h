// Reading validated JSON data files: every error names the file, the JSON path and the problem,
// e.g. "erad2450.json: /gears/2/b_mm: must be > 0 (got -5)". Malformed JSON is reported with line and column.
// Strict: every key a reader asks about (present or not) is known; after reading, check_known_keys() refuses any
// other key, so a misspelled optional field is an error instead of a silently used default.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/gearbox/word_table.h"

namespace edrive::json {

// Parses a file; throws InputError "<path>:<line>:<column>: malformed JSON: ..." or "<path>: cannot open".
nlohmann::json parse_file(const std::string& path);

// The keys the reader asked about, per object path, shared by all nodes of one document.
struct KeyLedger {
  std::map<std::string, std::set<std::string>> asked;
  std::set<std::string> whole;  // paths of subtrees consumed whole (raw()): not checked key by key
};

// A view of one JSON object at a path, with typed, checked accessors. Nodes derived from one root (child, array)
// share its KeyLedger.
class Node {
 public:
  Node(const nlohmann::json& j, std::string file, std::string path)
      : j_(&j), file_(std::move(file)), path_(std::move(path)), ledger_(std::make_shared<KeyLedger>()) {}

  const std::string& path() const { return path_; }
  // The JSON value itself; the subtree counts as read whole (none of its keys is reported as unknown).
  const nlohmann::json& raw() const;
  // Member names of an object used as a map (id -> value, e.g. lubricants), without "comment"; all are known.
  std::vector<std::string> keys() const;
  bool has(const std::string& key) const;  // also makes `key` known here
  Node child(const std::string& key) const;          // required object member
  std::vector<Node> array(const std::string& key) const;  // required array of objects
  std::vector<Node> optional_array(const std::string& key) const;
  std::vector<std::string> string_array(const std::string& key) const;  // optional, empty if absent
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  // Required number in [lo, hi] (open bounds with the flags).
  double number(const std::string& key, double lo = -1e300, double hi = 1e300, bool lo_open = false) const;
  double number_or(const std::string& key, double fallback, double lo = -1e300, double hi = 1e300, bool lo_open = false) const;
  int integer(const std::string& key, int lo, int hi) const;
  // Required pair [a, b] of numbers in [lo, hi] with a < b, e.g. "oil_temp_C": [-20, 120].
  std::pair<double, double> interval(const std::string& key, double lo, double hi) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  // Required string that is one of `allowed`; otherwise "unknown value 'x' (allowed: a, b, ...)".
  std::string one_of(const std::string& key, const std::vector<std::string>& allowed) const;
  // A required word of `table`, as the enum value it means; any other string is refused as one_of refuses it.
  template <class E, std::size_t N>
  E word(const std::string& key, const WordTable<E, N>& table) const {
    return *value_for(one_of(key, words_of(table)), table);
  }
  // An optional word: `fallback` when the key is absent.
  template <class E, std::size_t N>
  E word_or(const std::string& key, const WordTable<E, N>& table, E fallback) const {
    return has(key) ? word(key, table) : fallback;
  }
  // Throws InputError "<file>: <path>/<key>: <problem>".
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  // Throws if `key` is present: it is known, but means nothing in this context (`why` says so).
  void reject_if_present(const std::string& key, const std::string& why) const;
  // Call on the root after the whole document is read: throws InputError "<file>: <path>/<key>: unknown key; did
  // you mean '<closest known key>'?" for the first key nothing asked about ("comment" is allowed everywhere).
  void check_known_keys() const;

 private:
  Node(const nlohmann::json& j, std::string file, std::string path, std::shared_ptr<KeyLedger> ledger)
      : j_(&j), file_(std::move(file)), path_(std::move(path)), ledger_(std::move(ledger)) {}
  const nlohmann::json& member(const std::string& key) const;
  void note(const std::string& key) const { ledger_->asked[path_].insert(key); }
  void check_object(const nlohmann::json& j, const std::string& path) const;
  const nlohmann::json* j_;
  std::string file_, path_;
  std::shared_ptr<KeyLedger> ledger_;
};

}  // namespace edrive::json

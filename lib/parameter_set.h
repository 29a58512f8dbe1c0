// The model-level parameter vector. Residuals read parameters through it (never through private copies),
// so sensitivities and calibration can address any parameter by its full name.
#pragma once

#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace edrive {

struct EffectDeclaration;  // lib/effect.h

// Valid range of a parameter; open or closed at each end.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  bool contains(double x) const;
  std::string describe() const;
};

struct ParameterInfo {
  std::string name;  // full hierarchical name, e.g. bench.J1.J
  std::string unit;
  Range range;
  std::string description;
  const EffectDeclaration* effect = nullptr;  // set for a diagnosis effect's beta (Component::effect)
};

class ParameterSet {
 public:
  // Adds a parameter and checks its value; throws ModelError naming the parameter when out of range.
  int add(ParameterInfo info, double value);

  std::size_t size() const { return values_.size(); }
  const double* data() const { return values_.data(); }
  double value(int index) const { return values_.at(static_cast<std::size_t>(index)); }
  double value(const std::string& name) const { return value(index_of(name)); }
  // Sets a value with the same range check as at construction.
  void set(int index, double value);
  void set(const std::string& name, double value) { set(index_of(name), value); }
  int index_of(const std::string& name) const;  // throws ModelError listing close names
  bool contains(const std::string& name) const { return by_name_.count(name) != 0; }
  const ParameterInfo& info(int index) const { return infos_.at(static_cast<std::size_t>(index)); }
  const std::vector<double>& values() const { return values_; }
  void mark_effect(int index, const EffectDeclaration& d) { infos_.at(static_cast<std::size_t>(index)).effect = &d; }
  // The parameters that carry effect `id` (every component that has it), in declaration order.
  std::vector<int> effect_sites(const std::string& id) const;
  // The effects carried, each once, in the order of their first parameter.
  std::vector<const EffectDeclaration*> effects() const;

 private:
  std::vector<ParameterInfo> infos_;
  std::vector<double> values_;
  std::unordered_map<std::string, int> by_name_;
};

}  // namespace edrive

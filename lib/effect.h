// A named physical effect that a component can carry for the diagnosis (diagnosis.md "Building blocks" 3-4):
// a dimensionless parameter "effect.<id>" inside the component's equations, beta = 0 the nominal model. The
// component that owns an effect declares it once, in its .cpp, with EDRIVE_DECLARE_EFFECT; its constructor
// then asks for the parameter with Component::effect("<id>"). The builder, the steady-state diagnosis and the
// time-series diagnosis find effects by id (ParameterSet::effect_sites), so a new effect in a new component
// needs no edit outside that component.
//
// The separating-measurement rules (models/diagnose/confounding.h) read keywords in id, component and
// mechanism (case-insensitive). Recommended words: component "mesh"/"gear", "bearing", "seal", "churning",
// "windage", "pump", "sensor", "thermal"; mechanism "level" or "scale" (a constant factor), "viscosity law",
// "speed law", "temperature law", "preload", "immersion" (oil level), "no-load drag" (bearing f0),
// "load friction" (bearing f1), "offset" (measurement).
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "lib/parameter_set.h"

namespace edrive {

// Where an effect shows: in the steady-state loss map (it changes a loss at a given oil temperature), or only
// in a temperature history (it changes how the heat is stored or leaves).
enum class EffectScope { LossMap, ThermalTransient };

struct EffectDeclaration {
  std::string id;         // e.g. "windage_w3"; the parameter is "<component>.effect.<id>"
  std::string component;  // e.g. "windage (SpinLossEffects, input)"
  std::string mechanism;  // e.g. "speed law: windage of the fast input gear / rotor (drag torque ~ w^2)"
  std::string source;     // the literature the plausible range comes from
  double beta_min = -1.0, beta_max = 1.0;  // the plausible range
  int expected_sign = 0;                   // +1, -1, or 0 (either)
  Range admissible = Range::any();         // where the component's equations stay valid (the parameter's range)
  std::string law;                         // how beta enters, e.g. "mesh friction level: P (1 + beta)"
  EffectScope scope = EffectScope::LossMap;
  bool time_series_candidate = false;  // screened by default in the diagnosis of temperature runs
};

// Every effect declared by the linked components.
class EffectCatalogue {
 public:
  static EffectCatalogue& instance();
  // Registers a declaration; throws ModelError for an id declared twice. The reference stays valid.
  const EffectDeclaration& declare(EffectDeclaration d);
  const EffectDeclaration* find(const std::string& id) const;  // nullptr when unknown
  // The declaration of `id`; throws InputError naming the id and listing the known ones.
  const EffectDeclaration& at(const std::string& id) const;
  std::vector<std::string> ids() const;  // sorted
  const std::deque<EffectDeclaration>& entries() const { return entries_; }

 private:
  std::deque<EffectDeclaration> entries_;  // a deque: declare() hands out references that must not move
};

}  // namespace edrive

#define EDRIVE_EFFECT_CONCAT2(a, b) a##b
#define EDRIVE_EFFECT_CONCAT(a, b) EDRIVE_EFFECT_CONCAT2(a, b)
// EDRIVE_DECLARE_EFFECT({.id = "...", ...}): registers one effect at static initialisation (in the component's .cpp).
#define EDRIVE_DECLARE_EFFECT(...)                                                                     \
  namespace {                                                                                          \
  [[maybe_unused]] const ::edrive::EffectDeclaration& EDRIVE_EFFECT_CONCAT(edrive_effect_, __LINE__) = \
      ::edrive::EffectCatalogue::instance().declare(__VA_ARGS__);                                      \
  }

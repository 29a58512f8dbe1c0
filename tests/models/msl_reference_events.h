// The mode switches of the Modelica Standard Library friction examples, from the reference results of
// modelica/MAP-LIB_ReferenceResults (commit 668b76cf9ec655f8d81c956f08bd16c4b58e6976; Dymola 2020x, MSL
// v4.0.0-beta.2, DASSL, Tolerance 1e-6): the event rows at which a mode column changes. Shared by the reference
// validation (test_msl_examples.cpp) and the event property test (test_event_properties.cpp).
#pragma once

#include <string>
#include <vector>

namespace edrive::models {

struct RefEvent {
  double t;               // reference event time (the event row where the mode column changes) [s]
  std::string component;  // "clutch1"
  int from, to;
};

// Modelica.Mechanics.Rotational.Examples.CoupledClutches (CoupledClutches.csv).
inline const std::vector<RefEvent>& coupled_clutches_events() {
  static const std::vector<RefEvent> events{
      {0.4, "clutch2", 2, -1},                 // step1: normal force on, w_rel < 0
      {0.709621463832881, "clutch2", -1, 0},   // lock
      {0.79165828432025, "clutch1", -1, 0},    // lock
      {0.831108506270335, "clutch1", 0, -1},   // break-away (startBackward from 0.831108506137654)
      {0.9, "clutch3", 2, -1},                 // step2
      {0.906849137544382, "clutch1", -1, 0},   // lock
      {1.00029586011387, "clutch1", 0, -1},    // break-away (startBackward from 1.00029585989464)
      {1.14396963043371, "clutch3", -1, 0},    // lock
      {1.25, "clutch1", -1, 2},                // sin2 = cos(2 pi 0.2 t) falls through zero: free
  };
  return events;
}

// Modelica.Mechanics.Rotational.Examples.Friction (Friction.csv).
inline const std::vector<RefEvent>& friction_events() {
  static const std::vector<RefEvent> events{
      {0.0067797089998355, "clutch", -1, 0},   // lock
      {0.0593400563591425, "clutch", 0, -1},   // break-away (startBackward from 0.0593397659130555)
      {0.109289495221945, "clutch", -1, 0},    // lock
      {0.5, "brake", 2, 1},                    // step: brake pressed, inertia1 turning forward
      {0.534248645374903, "clutch", 0, -1},    // break-away (startBackward from 0.534248571614604)
      {0.640613805353086, "brake", 1, 0},      // brake holds inertia1
      {1.66363978372582, "clutch", -1, 0},     // lock: everything at rest but the spring oscillation
  };
  return events;
}

}  // namespace edrive::models

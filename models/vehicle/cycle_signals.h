// A driving cycle as the vehicle's input signals: TimeTables "v_ref" [m/s], "a_ref" [m/s2] (the central
// differences) and "slope" [%].
#pragma once

#include "components/signal/time_table.h"
#include "lib/model.h"
#include "models/vehicle/drive_cycle.h"

namespace edrive::vehicle {

struct CycleSignals {
  const TimeTable* v_ref = nullptr;
  const TimeTable* a_ref = nullptr;
  const TimeTable* slope = nullptr;
};

CycleSignals add_cycle_signals(System& scope, const DriveCycle& cycle);

}  // namespace edrive::vehicle

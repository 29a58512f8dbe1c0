// The bundled synthetic bench temperature programme, modelled on the reference study's run (erad2450.md
// "Thermal model": 15 degC to about 76 degC over 3400 s under a load programme repeated after about 1700 s).
// One cycle is a sequence of stepped operating points (output speed, input torque), each held for a dwell time
// and reached by a short linear ramp as a bench controller would; the run is two identical cycles.
// docs/thermal.md lists the programme.
#pragma once

#include <vector>

#include "models/thermal/bench_run.h"

namespace edrive::thermal {

struct ProgrammeStep {
  double dwell_s;           // time held at this point (the ramp to it included)
  double output_speed_rpm;
  double input_torque_Nm;
};

struct ProgrammeOptions {
  int cycles = 2;
  double ramp_s = 5.0;        // linear ramp from one point to the next
  double sample_s = 1.0;      // sampling of the written run
  double ambient_C = 15.0;    // constant ambient written into the run
  double torque_scale = 1.0;  // scales every input torque (a lighter or heavier variant of the programme)
  double speed_scale = 1.0;   // scales every speed
};

// The steps of one cycle (1700 s).
const std::vector<ProgrammeStep>& reference_programme_cycle();

// The sampled run (time_s, input_torque_Nm, output_speed_rpm, ambient_C; no measured oil temperature).
BenchRun bench_programme(const ProgrammeOptions& options = {});

}  // namespace edrive::thermal

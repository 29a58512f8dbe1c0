// The map-based gearbox's loss table (issue 6, coupling (b)): the physical gearbox on its bench solved over a
// 3-D grid of oil temperature x output speed x output torque, motor (T_out > 0) and generator (T_out < 0)
// mode, stored as the loss torque referred to the output, T_L = P_loss / w_out [N m]. Written and read as a
// long-format CSV (oil_temp_C, output_speed_rpm, output_torque_Nm, loss_W, loss_torque_out_Nm).
#pragma once

#include <string>
#include <vector>

#include "lib/grid_table.h"
#include "models/gearbox/gearbox_bench.h"
#include "models/gearbox/gearbox_builder.h"

namespace edrive::thermal {

struct LossTableGrid {
  std::vector<double> oil_temp_C;
  std::vector<double> output_speed_rpm;  // > 0 (the table holds its lowest speed below it)
  std::vector<double> output_torque_Nm;  // signed: > 0 motor, < 0 generator, 0 the spin loss
};

// A grid covering the eRAD2450 in the bench run and in the vehicle: 0..120 degC, 10..1900 rpm output
// (16 500 rpm / 8.895 = 1855 rpm), +-5600 N m output (626 N m x 8.895 = 5568 N m).
LossTableGrid default_loss_table_grid();

// Solves the bench over the grid (warm-started along the torque axis). The values are loss torques [N m].
Table3D generate_loss_table(gearbox::GearboxBench& bench, const LossTableGrid& grid);
void write_loss_table(const Table3D& table, const std::string& path);
// Reads a table written by write_loss_table (any complete grid); errors name the file and line.
Table3D read_loss_table(const std::string& path);

// The map-based gearbox as gearbox parts (input, output, heat port, one loss source "loss_map_W").
gearbox::GearboxParts build_map_gearbox(System& scope, double ratio, const Table3D& table);

}  // namespace edrive::thermal

// The energy-loss classification of a cycle (the reference study's dwell classification, issue 7 item 3):
// 10 x 10 classes of output torque magnitude x output speed, drive (power flows input -> output,
// T_out w_out >= 0) and coast (T_out w_out < 0) separated; per cell the dwell time [s] and, per loss class, the
// loss energy [Wh]. Class edges are equal-width from 0 to the cycle's maximum |T_out| and n_out, each rounded up
// to 100 N m / 100 rpm. Quadrature: trapezoid on the output samples, each half of an interval's energy booked to
// the cell of its end sample (so the cells sum to the trapezoid total of each class).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace edrive::vehicle {

struct DwellMatrix {
  // [torque class][speed class]
  std::vector<std::vector<double>> time_s;
  std::map<std::string, std::vector<std::vector<double>>> energy_Wh;  // per loss class (and "total")
};

struct DwellClassification {
  int n_torque = 10, n_speed = 10;
  std::vector<double> torque_edges_Nm;  // n_torque + 1 edges of |T_out|
  std::vector<double> speed_edges_rpm;  // n_speed + 1 edges of n_out
  DwellMatrix drive, coast;
  double total_Wh(const std::string& loss_class) const;  // drive + coast, all cells
};

// losses: loss class -> trace [W] at the samples. n_out may be slightly negative at standstill (held in class 0).
DwellClassification classify_dwell(const std::vector<double>& time_s, const std::vector<double>& torque_out_Nm,
                                   const std::vector<double>& speed_out_rpm,
                                   const std::map<std::string, std::vector<double>>& losses_W, int n_torque = 10,
                                   int n_speed = 10);

}  // namespace edrive::vehicle

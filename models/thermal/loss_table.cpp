#include "models/thermal/loss_table.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>

#include "components/losses/loss_map_gearbox.h"
#include "lib/csv_table.h"
#include "lib/error.h"
#include "lib/units.h"

namespace edrive::thermal {

LossTableGrid default_loss_table_grid() {
  LossTableGrid g;
  g.oil_temp_C = {0.0, 20.0, 40.0, 60.0, 80.0, 100.0, 120.0};
  g.output_speed_rpm = {10.0, 50.0, 110.0, 186.0, 315.0, 532.0, 900.0, 1300.0, 1900.0};
  g.output_torque_Nm = {-5600.0, -4000.0, -2700.0, -1800.0, -1100.0, -700.0, -400.0, -200.0, -100.0, -40.0, 0.0,
                        40.0,    100.0,   200.0,   400.0,   700.0,   1100.0, 1800.0, 2700.0, 4000.0, 5600.0};
  return g;
}

Table3D generate_loss_table(gearbox::GearboxBench& bench, const LossTableGrid& grid) {
  const auto& Ts = grid.oil_temp_C;
  const auto& ns = grid.output_speed_rpm;
  const auto& qs = grid.output_torque_Nm;
  for (double n : ns)
    if (!(n > 0.0)) throw InputError(fmt::format("loss table: output speeds must be > 0 rpm (got {})", n));
  std::vector<double> values(Ts.size() * ns.size() * qs.size());
  for (std::size_t i = 0; i < Ts.size(); ++i) {
    for (std::size_t j = 0; j < ns.size(); ++j) {
      // Sweep outwards from zero torque in each direction so every solve starts from a close neighbour.
      std::size_t k0 = 0;
      while (k0 + 1 < qs.size() && qs[k0 + 1] <= 0.0) ++k0;
      auto solve_at = [&](std::size_t k) {
        analysis::OperatingPoint op;
        op.output_torque_Nm = std::abs(qs[k]);
        op.output_speed_rpm = ns[j];
        op.oil_temp_C = Ts[i];
        op.mode = qs[k] < 0.0 ? analysis::PowerFlow::Generator : analysis::PowerFlow::Motor;
        const auto mp = bench.solve(op);
        values[(i * ns.size() + j) * qs.size() + k] = mp.loss_W / units::rpm_to_rad_s(ns[j]);
      };
      bench.reset_state();
      for (std::size_t k = k0 + 1; k-- > 0;) solve_at(k);
      bench.reset_state();
      for (std::size_t k = k0 + 1; k < qs.size(); ++k) solve_at(k);
    }
  }
  std::vector<double> T_K(Ts.size()), w(ns.size());
  for (std::size_t i = 0; i < Ts.size(); ++i) T_K[i] = units::celsius_to_kelvin(Ts[i]);
  for (std::size_t j = 0; j < ns.size(); ++j) w[j] = units::rpm_to_rad_s(ns[j]);
  return Table3D("gearbox loss map", {T_K, w, qs}, std::move(values), Interpolation::Linear, Extrapolation::Hold);
}

void write_loss_table(const Table3D& table, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(fmt::format("{}: cannot open for writing", path));
  out << "oil_temp_C,output_speed_rpm,output_torque_Nm,loss_W,loss_torque_out_Nm\n";
  const auto& ax = table.axes();
  std::size_t idx = 0;
  for (double T : ax[0])
    for (double w : ax[1])
      for (double q : ax[2]) {
        const double TL = table.values()[idx++];
        out << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.9g}\n", units::kelvin_to_celsius(T), units::rad_s_to_rpm(w), q,
                           TL * w, TL);
      }
  if (!out) throw InputError(fmt::format("{}: write failed", path));
}

Table3D read_loss_table(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const int cT = t.column("oil_temp_C"), cn = t.column("output_speed_rpm"), cq = t.column("output_torque_Nm");
  const int cL = t.column("loss_torque_out_Nm");
  std::set<double> Ts, ns, qs;
  std::map<std::tuple<double, double, double>, double> cells;
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    const double T = t.number(r, cT), n = t.number(r, cn), q = t.number(r, cq), L = t.number(r, cL);
    for (double x : {T, n, q, L})
      if (!std::isfinite(x)) throw InputError(fmt::format("{}:{}: value is not finite", path, t.line(r)));
    if (!(n > 0.0)) throw InputError(fmt::format("{}:{}: column 'output_speed_rpm': must be > 0 (got {})", path, t.line(r), n));
    if (!cells.emplace(std::make_tuple(T, n, q), L).second)
      throw InputError(fmt::format("{}:{}: duplicate grid point ({} degC, {} rpm, {} N m)", path, t.line(r), T, n, q));
    Ts.insert(T);
    ns.insert(n);
    qs.insert(q);
  }
  std::vector<double> T_K, w, q(qs.begin(), qs.end()), values;
  for (double T : Ts) T_K.push_back(units::celsius_to_kelvin(T));
  for (double n : ns) w.push_back(units::rpm_to_rad_s(n));
  for (double T : Ts)
    for (double n : ns)
      for (double qq : qs) {
        const auto it = cells.find({T, n, qq});
        if (it == cells.end())
          throw InputError(fmt::format("{}: the grid is incomplete: no row for {} degC, {} rpm, {} N m", path, T, n, qq));
        values.push_back(it->second);
      }
  return Table3D(path, {T_K, w, q}, std::move(values), Interpolation::Linear, Extrapolation::Hold);
}

gearbox::GearboxParts build_map_gearbox(System& scope, double ratio, const Table3D& table) {
  auto& g = scope.add<LossMapGearbox>("loss_map", ratio, table);
  gearbox::GearboxParts parts;
  parts.input = g.flange_a;
  parts.output = g.flange_b;
  parts.oil = g.heat_port;
  parts.ratio = ratio;
  parts.losses.push_back({"loss_map_W", "map", g.heat_port});
  parts.class_factor_params["map"] = {g.name() + ".loss_scale"};
  return parts;
}

}  // namespace edrive::thermal

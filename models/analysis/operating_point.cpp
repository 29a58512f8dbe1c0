#include "models/analysis/operating_point.h"

#include <fmt/format.h>

#include "lib/csv_table.h"
#include "lib/error.h"

namespace edrive::analysis {

std::string to_string(PowerFlow m) { return m == PowerFlow::Motor ? "motor" : "generator"; }

PowerFlow power_flow_from_string(const std::string& s, const std::string& where) {
  if (s == "motor" || s == "drive") return PowerFlow::Motor;
  if (s == "generator" || s == "coast") return PowerFlow::Generator;
  throw InputError(fmt::format("{}: mode '{}' is neither 'motor' (drive) nor 'generator' (coast)", where, s));
}

namespace {

// In coast the power enters at the output flange: a loss not below it would mean an efficiency <= 0. (In drive
// the input power is output power + loss, so any positive loss is consistent.) A zero-torque row is a no-load
// spin loss, fed by either side.
void check_below_input_power(const MeasuredPoint& p, const std::string& where) {
  if (p.op.mode != PowerFlow::Generator || !(p.op.output_torque_Nm > 0.0)) return;
  const double input_W = p.op.output_torque_Nm * p.op.output_speed_rpm * 3.14159265358979323846 / 30.0;
  if (!(p.loss_W < input_W))
    throw InputError(fmt::format("{}: loss_W = {} is not below the input power {:.6g} W of this coast row (output_torque_Nm x "
                                 "output_speed_rpm): the efficiency would be <= 0",
                                 where, p.loss_W, input_W));
}

}  // namespace

MeasuredMap read_measured_map(const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  const int cT = t.column("output_torque_Nm");
  const int cn = t.column("output_speed_rpm");
  const int cTh = t.column("oil_temp_C");
  const int cP = t.column("loss_W");
  const int cm = t.has_column("mode") ? t.column("mode") : -1;
  const int cs = t.has_column("sigma_W") ? t.column("sigma_W") : (t.has_column("sigma") ? t.column("sigma") : -1);
  MeasuredMap map;
  map.source = path;
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    MeasuredPoint p;
    p.line = t.line(r);
    const std::string where = fmt::format("{}:{}", path, p.line);
    p.op.output_torque_Nm = t.number(r, cT);
    p.op.output_speed_rpm = t.number(r, cn);
    p.op.oil_temp_C = t.number(r, cTh);
    p.loss_W = t.number(r, cP);
    if (cm >= 0) p.op.mode = power_flow_from_string(t.text(r, cm), where);
    if (p.op.output_torque_Nm < 0.0) {
      // A signed torque: negative output torque at positive speed is coast (generator) operation.
      if (cm >= 0 && p.op.mode == PowerFlow::Motor)
        throw InputError(fmt::format("{}: output_torque_Nm = {} is negative (coast) but mode is '{}'", where, p.op.output_torque_Nm, t.text(r, cm)));
      p.op.output_torque_Nm = -p.op.output_torque_Nm;
      p.op.mode = PowerFlow::Generator;
    }
    if (!(p.op.output_speed_rpm > 0.0)) throw InputError(fmt::format("{}: output_speed_rpm must be > 0 (got {})", where, p.op.output_speed_rpm));
    if (!(p.loss_W > 0.0)) throw InputError(fmt::format("{}: loss_W must be > 0 (got {})", where, p.loss_W));
    check_below_input_power(p, where);
    if (p.op.oil_temp_C < -40.0 || p.op.oil_temp_C > 200.0)
      throw InputError(fmt::format("{}: oil_temp_C = {} is outside -40..200 degC", where, p.op.oil_temp_C));
    if (cs >= 0) {
      p.sigma_W = t.number(r, cs);
      if (!(*p.sigma_W > 0.0)) throw InputError(fmt::format("{}: sigma must be > 0 (got {})", where, *p.sigma_W));
    }
    map.points.push_back(p);
  }
  return map;
}

}  // namespace edrive::analysis

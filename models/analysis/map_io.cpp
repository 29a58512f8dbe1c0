#include "models/analysis/map_io.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>

#include "lib/error.h"
#include "models/analysis/plots.h"
#include "models/gearbox/json_reader.h"

namespace edrive::analysis {

namespace {
void commit_file(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InputError(fmt::format("{}: cannot write (rename from {})", path, tmp));
}
}  // namespace

void write_map_csv(const std::vector<MapPoint>& points, const std::string& path) {
  const std::string tmp = path + ".part";
  {
    std::ofstream f(tmp);
    if (!f) throw InputError(fmt::format("{}: cannot open for writing", path));
    f << "output_torque_Nm,output_speed_rpm,oil_temp_C,mode,input_torque_Nm,loss_W,efficiency";
    if (!points.empty())
      for (const auto& [col, w] : points.front().breakdown) f << "," << col;
    f << "\n";
    for (const auto& p : points) {
      f << fmt::format("{:g},{:g},{:g},{},{:.6f},{:.4f},{:.6f}", p.op.output_torque_Nm, p.op.output_speed_rpm, p.op.oil_temp_C,
                       to_string(p.op.mode), p.input_torque_Nm, p.loss_W, p.efficiency);
      for (const auto& [col, w] : p.breakdown) f << fmt::format(",{:.4f}", w);
      f << "\n";
    }
    if (!f) throw InputError(fmt::format("{}: write failed", path));
  }
  commit_file(tmp, path);
}

void print_map_tables(const std::vector<MapPoint>& points, std::ostream& os) {
  std::set<std::pair<double, int>> groups;
  for (const auto& p : points) groups.insert({p.op.oil_temp_C, static_cast<int>(p.op.mode)});
  for (const auto& [temp, mode] : groups) {
    std::set<double> Ts, ns;
    std::map<std::pair<double, double>, const MapPoint*> cell;
    for (const auto& p : points) {
      if (p.op.oil_temp_C != temp || static_cast<int>(p.op.mode) != mode) continue;
      Ts.insert(p.op.output_torque_Nm);
      ns.insert(p.op.output_speed_rpm);
      cell[{p.op.output_torque_Nm, p.op.output_speed_rpm}] = &p;
    }
    os << fmt::format("\n{} mode, oil {:g} degC: loss [W] / efficiency [%] (rows: output torque N m, columns: output speed rpm)\n",
                      to_string(static_cast<PowerFlow>(mode)), temp);
    os << fmt::format("{:>8}", "T \\ n");
    for (double n : ns) os << fmt::format("{:>15g}", n);
    os << "\n";
    for (double T : Ts) {
      os << fmt::format("{:>8g}", T);
      for (double n : ns) {
        auto it = cell.find({T, n});
        if (it == cell.end()) os << fmt::format("{:>15}", "-");
        else os << fmt::format("{:>8.0f} /{:5.1f}", it->second->loss_W, 100.0 * it->second->efficiency);
      }
      os << "\n";
    }
  }
}

void print_loss_shares(const std::vector<MapPoint>& points, std::ostream& os) {
  std::map<std::pair<double, int>, std::map<std::string, double>> e;
  for (const auto& p : points)
    for (const auto& [col, w] : p.breakdown) e[{p.op.oil_temp_C, static_cast<int>(p.op.mode)}][loss_class_of(col)] += w;
  os << fmt::format("{:<24}{:>10}{:>10}{:>10}{:>10}\n", "loss shares (sum of map)", "mesh", "churning", "bearings", "seals");
  for (const auto& [g, m] : e) {
    double total = 0.0;
    for (const auto& [k, v] : m) total += v;
    auto share = [&](const char* k) { return m.count(k) ? 100.0 * m.at(k) / total : 0.0; };
    os << fmt::format("{:<24}{:>9.1f}%{:>9.1f}%{:>9.1f}%{:>9.1f}%\n", fmt::format("{:g} degC {}", g.first, to_string(static_cast<PowerFlow>(g.second))),
                      share("mesh"), share("churning"), share("bearings"), share("seals"));
  }
}

void write_comparison_csv(const Comparison& c, const std::string& path) {
  const std::string tmp = path + ".part";
  {
    std::ofstream f(tmp);
    if (!f) throw InputError(fmt::format("{}: cannot open for writing", path));
    f << "output_torque_Nm,output_speed_rpm,oil_temp_C,mode,measured_loss_W,model_loss_W,deviation_pct,dominant_class\n";
    for (const auto& p : c.points)
      f << fmt::format("{:g},{:g},{:g},{},{:.3f},{:.3f},{:.3f},{}\n", p.measured.op.output_torque_Nm, p.measured.op.output_speed_rpm,
                       p.measured.op.oil_temp_C, to_string(p.measured.op.mode), p.measured.loss_W, p.model.loss_W, p.deviation_pct,
                       p.dominant_class);
  }
  commit_file(tmp, path);
}

nlohmann::json comparison_json(const Comparison& c) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : c.points)
    pts.push_back({{"output_torque_Nm", p.measured.op.output_torque_Nm}, {"output_speed_rpm", p.measured.op.output_speed_rpm},
                   {"oil_temp_C", p.measured.op.oil_temp_C}, {"mode", to_string(p.measured.op.mode)},
                   {"measured_loss_W", p.measured.loss_W}, {"model_loss_W", p.model.loss_W}, {"deviation_pct", p.deviation_pct},
                   {"dominant_class", p.dominant_class}});
  nlohmann::json j{{"n_points", c.points.size()}, {"mape_pct", c.mape_pct}, {"signed_mean_pct", c.signed_mean_pct},
                   {"max_abs_dev_pct", c.max_abs_dev_pct}, {"points", pts}};
  if (!c.points.empty()) {
    const auto& m = c.points[c.max_index].measured.op;
    j["max_abs_dev_point"] = {{"output_torque_Nm", m.output_torque_Nm}, {"output_speed_rpm", m.output_speed_rpm}, {"oil_temp_C", m.oil_temp_C}};
  }
  return j;
}

nlohmann::json calibration_json(const CalibrationResult& r) {
  nlohmann::json f = nlohmann::json::object(), se = nlohmann::json::object(), corr = nlohmann::json::object();
  for (std::size_t i = 0; i < r.classes.size(); ++i) {
    f[r.classes[i]] = r.factors[i];
    se[r.classes[i]] = r.standard_errors[i];
    for (std::size_t k = 0; k < r.classes.size(); ++k) corr[r.classes[i]][r.classes[k]] = r.correlation[i][k];
  }
  return {{"factors", f}, {"standard_errors", se}, {"correlation", corr}, {"mape_before_pct", r.mape_before_pct},
          {"mape_after_pct", r.mape_after_pct}, {"calibration_warnings", r.warnings}, {"iterations", r.iterations}};
}

void write_json(const nlohmann::json& j, const std::string& path) {
  const std::string tmp = path + ".part";
  {
    std::ofstream f(tmp);
    if (!f) throw InputError(fmt::format("{}: cannot open for writing", path));
    f << j.dump(2) << "\n";
  }
  commit_file(tmp, path);
}

void write_factors(const std::map<std::string, double>& factors, const std::string& path) {
  nlohmann::json j{{"factors", factors}, {"comment", "calibration factors per loss class written by edrive calibrate"}};
  write_json(j, path);
}

std::map<std::string, double> read_factors(const std::string& path) {
  const nlohmann::json doc = json::parse_file(path);
  const json::Node root(doc, path, "");
  const json::Node f = root.child("factors");
  std::map<std::string, double> out;
  for (const auto& cls : f.keys()) out[cls] = f.number(cls, 0.0, 100.0);
  root.check_known_keys();
  return out;
}

}  // namespace edrive::analysis

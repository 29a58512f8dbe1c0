#include "models/analysis/plots.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>

namespace edrive::analysis {

std::string loss_class_of(const std::string& column) {
  if (column.rfind("loss_mesh_", 0) == 0) return "mesh";
  if (column.rfind("loss_churning", 0) == 0) return "churning";
  if (column.rfind("loss_bearing_", 0) == 0) return "bearings";
  if (column.rfind("loss_seal_", 0) == 0) return "seals";
  return "other";
}

namespace {

bool run_gnuplot(const std::string& script, PlotResult& out) {
  static const bool have = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  if (!have) {
    out.ok = false;
    out.message = "gnuplot is not installed (apt-get install gnuplot-nox): data and scripts written, pictures skipped";
    return false;
  }
  const int rc = std::system(fmt::format("gnuplot '{}' >/dev/null 2>&1", script).c_str());
  if (rc != 0) {
    out.ok = false;
    out.message = "gnuplot failed on " + script;
    return false;
  }
  return true;
}

// Writes a torque x speed matrix file for one group and the gnuplot script drawing it as a heat map with
// labelled cells; returns the picture base name.
void heat_map(const std::map<std::pair<double, double>, double>& cells, const std::string& dir, const std::string& base,
              const std::string& title, const std::string& cb_label, const std::string& palette, const std::string& fmt_label,
              PlotResult& out) {
  std::set<double> Ts, ns;
  for (const auto& [k, v] : cells) {
    Ts.insert(k.first);
    ns.insert(k.second);
  }
  const std::vector<double> T(Ts.begin(), Ts.end()), n(ns.begin(), ns.end());
  const std::string data = dir + "/" + base + ".dat";
  {
    std::ofstream f(data);
    f << "# speed_index torque_index value speed_rpm torque_Nm\n";
    for (std::size_t i = 0; i < T.size(); ++i)
      for (std::size_t j = 0; j < n.size(); ++j) {
        auto it = cells.find({T[i], n[j]});
        if (it == cells.end()) continue;
        f << fmt::format("{} {} {:.6g} {} {}\n", j, i, it->second, n[j], T[i]);
      }
  }
  std::string xt, yt;
  for (std::size_t j = 0; j < n.size(); ++j) xt += fmt::format("{}\"{:g}\" {}", j ? ", " : "", n[j], j);
  for (std::size_t i = 0; i < T.size(); ++i) yt += fmt::format("{}\"{:g}\" {}", i ? ", " : "", T[i], i);
  const std::string script = dir + "/" + base + ".gp";
  {
    std::ofstream g(script);
    g << "set title '" << title << "'\nset xlabel 'output speed [rpm]'\nset ylabel 'output torque [N m]'\n";
    g << "set xtics (" << xt << ")\nset ytics (" << yt << ")\n";
    g << fmt::format("set xrange [-0.5:{}]\nset yrange [-0.5:{}]\n", n.size() - 0.5, T.size() - 0.5);
    g << "set cblabel '" << cb_label << "'\n" << palette << "\nunset key\n";
    for (const char* term : {"pngcairo size 900,650", "svg size 900,650"}) {
      const std::string ext = std::string(term).rfind("png", 0) == 0 ? "png" : "svg";
      g << "set terminal " << term << "\nset output '" << dir << "/" << base << "." << ext << "'\n";
      g << "set termoption noenhanced\n";
      g << "plot '" << data << "' using 1:2:($1-0.5):($1+0.5):($2-0.5):($2+0.5):3 with boxxyerror fs solid 1.0 noborder lc palette, "
        << "'' using 1:2:(sprintf('" << fmt_label << "', $3)) with labels font ',10'\n";
      out.files.push_back(dir + "/" + base + "." + ext);
    }
  }
  run_gnuplot(script, out);
}

std::string group_name(double temp, PowerFlow mode) { return fmt::format("{:g}C_{}", temp, to_string(mode)); }

}  // namespace

PlotResult plot_efficiency_maps(const std::vector<MapPoint>& points, const std::string& dir) {
  std::filesystem::create_directories(dir);
  PlotResult out;
  std::map<std::string, std::map<std::pair<double, double>, double>> groups;
  std::map<std::string, std::pair<double, PowerFlow>> info;
  for (const auto& p : points) {
    const std::string g = group_name(p.op.oil_temp_C, p.op.mode);
    groups[g][{p.op.output_torque_Nm, p.op.output_speed_rpm}] = 100.0 * p.efficiency;
    info[g] = {p.op.oil_temp_C, p.op.mode};
  }
  for (const auto& [g, cells] : groups)
    heat_map(cells, dir, "efficiency_" + g,
             fmt::format("gearbox efficiency [%], {:g} degC oil, {} mode", info[g].first, to_string(info[g].second)),
             "efficiency [%]", "set palette defined (0 '#b2182b', 0.5 '#fddbc7', 1 '#2166ac')", "%.1f", out);
  return out;
}

PlotResult plot_deviation_maps(const Comparison& c, const std::string& dir, const std::string& prefix) {
  std::filesystem::create_directories(dir);
  PlotResult out;
  std::map<std::string, std::map<std::pair<double, double>, double>> groups;
  std::map<std::string, std::pair<double, PowerFlow>> info;
  for (const auto& p : c.points) {
    const std::string g = group_name(p.measured.op.oil_temp_C, p.measured.op.mode);
    groups[g][{p.measured.op.output_torque_Nm, p.measured.op.output_speed_rpm}] = p.deviation_pct;
    info[g] = {p.measured.op.oil_temp_C, p.measured.op.mode};
  }
  for (const auto& [g, cells] : groups)
    heat_map(cells, dir, prefix + "_deviation_" + g,
             fmt::format("dP = (1 - P_sim/P_meas) x 100 [%], {:g} degC, {} (MAPE {:.1f} %)", info[g].first,
                         to_string(info[g].second), c.mape_pct),
             "dP [%] (positive: model too low)", "set palette defined (-1 '#2166ac', 0 'white', 1 '#b2182b')\nset cbrange [-60:60]",
             "%+.0f", out);
  return out;
}

PlotResult plot_loss_shares(const std::vector<MapPoint>& points, const std::string& dir) {
  std::filesystem::create_directories(dir);
  PlotResult out;
  const std::vector<std::string> classes{"mesh", "churning", "bearings", "seals"};
  std::map<std::string, std::map<std::string, double>> energy;  // group -> class -> W summed over the grid
  for (const auto& p : points)
    for (const auto& [col, w] : p.breakdown) energy[group_name(p.op.oil_temp_C, p.op.mode)][loss_class_of(col)] += w;
  const std::string data = dir + "/loss_shares.dat";
  {
    std::ofstream f(data);
    f << "# group mesh churning bearings seals (percent of the total)\n";
    for (const auto& [g, m] : energy) {
      double total = 0.0;
      for (const auto& c : classes) total += m.count(c) ? m.at(c) : 0.0;
      f << g;
      for (const auto& c : classes) f << fmt::format(" {:.4f}", total > 0 ? 100.0 * (m.count(c) ? m.at(c) : 0.0) / total : 0.0);
      f << "\n";
    }
  }
  const std::string script = dir + "/loss_shares.gp";
  {
    std::ofstream g(script);
    g << "set title 'loss shares by class (sum over the map points)'\nset ylabel 'share of the total loss [%]'\n";
    g << "set style data histograms\nset style histogram rowstacked\nset style fill solid 0.8 border -1\nset boxwidth 0.6\n";
    g << "set yrange [0:100]\nset key outside right\nset xtics rotate by -20\n";
    for (const char* term : {"pngcairo size 900,550", "svg size 900,550"}) {
      const std::string ext = std::string(term).rfind("png", 0) == 0 ? "png" : "svg";
      g << "set terminal " << term << "\nset termoption noenhanced\nset output '" << dir << "/loss_shares." << ext << "'\n";
      g << "plot '" << data << "' using 2:xtic(1) title 'mesh', '' using 3 title 'churning', '' using 4 title 'bearings', '' using 5 title 'seals'\n";
      out.files.push_back(dir + "/loss_shares." + ext);
    }
  }
  run_gnuplot(script, out);
  return out;
}

PlotResult plot_traces(const std::string& data_file, const std::vector<std::pair<int, std::string>>& series,
                       const std::string& dir, const std::string& base, const std::string& title,
                       const std::string& y_label) {
  PlotResult out;
  std::filesystem::create_directories(dir);
  const std::string script = dir + "/" + base + ".gp";
  {
    std::ofstream f(script);
    std::string plot;
    for (const auto& [col, legend] : series)
      plot += fmt::format("{}'{}' using 1:{} with lines lw 2 title '{}'", plot.empty() ? "" : ", ", data_file, col, legend);
    for (const char* term : {"pngcairo size 1000,560", "svg size 1000,560"}) {
      const std::string ext = std::string(term).substr(0, 3) == "png" ? "png" : "svg";
      f << fmt::format("set terminal {}\nset output '{}/{}.{}'\n", term, dir, base, ext);
      f << fmt::format("set title '{}'\nset xlabel 'time [s]'\nset ylabel '{}'\nset grid\nset key outside right\n", title, y_label);
      f << "plot " << plot << "\n";
    }
  }
  if (run_gnuplot(script, out)) {
    out.files.push_back(dir + "/" + base + ".png");
    out.files.push_back(dir + "/" + base + ".svg");
  }
  return out;
}

PlotResult plot_residuals_vs_features(const std::string& data_file, const std::vector<std::pair<int, std::string>>& features,
                                      int z_before_column, int z_after_column, const std::string& dir, const std::string& base,
                                      const std::string& title) {
  PlotResult out;
  std::filesystem::create_directories(dir);
  const std::string script = dir + "/" + base + ".gp";
  const int cols = 3, rows = static_cast<int>((features.size() + 2) / 3);
  {
    std::ofstream f(script);
    for (const char* term : {"pngcairo size 1200,", "svg size 1200,"}) {
      const std::string ext = std::string(term).substr(0, 3) == "png" ? "png" : "svg";
      f << fmt::format("set terminal {}{}\nset output '{}/{}.{}'\n", term, 330 * rows, dir, base, ext);
      f << fmt::format("set termoption noenhanced\nset multiplot layout {},{} title '{}'\nset grid\nset ylabel 'z = (P_meas - P_model) / sigma'\n", rows, cols, title);
      for (const auto& [col, label] : features) {
        f << fmt::format("set xlabel '{}'\n", label);
        f << fmt::format("plot '{0}' using {1}:{2} with points pt 6 ps 1.2 lc rgb '#b2182b' title 'before', "
                         "'{0}' using {1}:{3} with points pt 7 ps 0.8 lc rgb '#2166ac' title 'after', 0 with lines lc rgb 'black' notitle\n",
                         data_file, col, z_before_column, z_after_column);
      }
      f << "unset multiplot\n";
    }
  }
  if (run_gnuplot(script, out)) {
    out.files.push_back(dir + "/" + base + ".png");
    out.files.push_back(dir + "/" + base + ".svg");
  }
  return out;
}

}  // namespace edrive::analysis

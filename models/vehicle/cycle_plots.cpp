#include "models/vehicle/cycle_plots.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive::vehicle {

namespace {
bool run_gnuplot(const std::string& script, analysis::PlotResult& out) {
  static const bool have = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  if (!have) {
    out.ok = false;
    out.message = "gnuplot is not installed (apt-get install gnuplot-nox): data and scripts written, pictures skipped";
    return false;
  }
  if (std::system(fmt::format("gnuplot '{}' >/dev/null 2>&1", script).c_str()) != 0) {
    out.ok = false;
    out.message = "gnuplot failed on " + script;
    return false;
  }
  return true;
}

std::ofstream open(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("{}: cannot open for writing", path));
  return f;
}

// Both terminals; `body` is the plot commands (written once per terminal).
void two_terminals(std::ofstream& g, const std::string& dir, const std::string& base, const std::string& size,
                   const std::string& body, analysis::PlotResult& out) {
  for (const char* term : {"pngcairo", "svg"}) {
    const std::string ext = std::string(term) == "pngcairo" ? "png" : "svg";
    g << fmt::format("set terminal {} size {}\nset output '{}/{}.{}'\nset termoption noenhanced\n", term, size, dir, base, ext);
    g << body;
    out.files.push_back(dir + "/" + base + "." + ext);
  }
}

void heat_map(const DwellMatrix& m, const DwellClassification& d, const std::string& cls, const std::string& what,
              const std::string& dir, const std::string& base, const std::string& title, analysis::PlotResult& out) {
  const std::string data = dir + "/" + base + ".dat";
  {
    auto f = open(data);
    f << "# speed_class torque_class energy_Wh dwell_s\n";
    const auto& e = m.energy_Wh.at(cls);
    for (int i = 0; i < d.n_torque; ++i)
      for (int j = 0; j < d.n_speed; ++j)
        f << fmt::format("{} {} {:.6g} {:.6g}\n", j, i, e[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)],
                         m.time_s[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]);
  }
  std::string xt, yt;
  for (int j = 0; j < d.n_speed; ++j)
    xt += fmt::format("{}\"{:g}-{:g}\" {}", j ? ", " : "", d.speed_edges_rpm[static_cast<std::size_t>(j)],
                      d.speed_edges_rpm[static_cast<std::size_t>(j) + 1], j);
  for (int i = 0; i < d.n_torque; ++i)
    yt += fmt::format("{}\"{:g}-{:g}\" {}", i ? ", " : "", d.torque_edges_Nm[static_cast<std::size_t>(i)],
                      d.torque_edges_Nm[static_cast<std::size_t>(i) + 1], i);
  const std::string script = dir + "/" + base + ".gp";
  auto g = open(script);
  g << fmt::format("set title '{}'\nset xlabel 'output speed [rpm]'\nset ylabel '|output torque| [N m] ({})'\n", title, what);
  g << "set xtics rotate by -45 (" << xt << ")\nset ytics (" << yt << ")\n";
  g << fmt::format("set xrange [-0.5:{}]\nset yrange [-0.5:{}]\n", d.n_speed - 0.5, d.n_torque - 0.5);
  g << "set cblabel 'loss energy [Wh]'\nset palette defined (0 'white', 1 '#fee08b', 2 '#f46d43', 3 '#a50026')\nunset key\n";
  const std::string body = fmt::format(
      "plot '{0}' using 1:2:($1-0.5):($1+0.5):($2-0.5):($2+0.5):3 with boxxyerror fs solid 1.0 noborder lc palette, "
      "'' using 1:2:($3 > 0.005 ? sprintf('%.2f', $3) : '') with labels font ',9'\n",
      data);
  two_terminals(g, dir, base, "1000,760", body, out);
  g.close();
  run_gnuplot(script, out);
}
}  // namespace

analysis::PlotResult plot_cycle(const CyclePlotData& d, const std::string& dir) {
  analysis::PlotResult out;
  std::filesystem::create_directories(dir);
  // Traces data file: time, v_ref, v, losses per class (total first), temperatures.
  std::vector<std::string> classes = {"total"};
  for (const auto& [cls, tr] : d.class_loss_W)
    if (cls != "total") classes.push_back(cls);
  const std::string data = dir + "/cycle_traces.dat";
  {
    auto f = open(data);
    f << "# time_s v_ref_kmh v_kmh";
    for (const auto& c : classes) f << " loss_" << c << "_W";
    for (const auto& [node, tr] : d.temperatures_C) f << " T_" << node << "_C";
    f << "\n";
    for (std::size_t s = 0; s < d.time_s.size(); ++s) {
      f << fmt::format("{:.6g} {:.4f} {:.4f}", d.time_s[s], d.v_ref_kmh[s], d.v_kmh[s]);
      for (const auto& c : classes) f << fmt::format(" {:.4f}", d.class_loss_W.at(c)[s]);
      for (const auto& [node, tr] : d.temperatures_C) f << fmt::format(" {:.4f}", tr[s]);
      f << "\n";
    }
  }
  // 1. Speed trace over the loss traces (two panels, shared time axis).
  {
    const std::string script = dir + "/cycle_speed_losses.gp";
    auto g = open(script);
    std::string losses;
    for (std::size_t k = 0; k < classes.size(); ++k)
      losses += fmt::format("{}'{}' using 1:{} with lines lw {} title '{}'", k ? ", " : "", data, 4 + k, k == 0 ? 2 : 1, classes[k]);
    const std::string body = fmt::format(
        "set multiplot layout 2,1 title '{0}'\nset grid\nset key outside right\nunset xlabel\nset ylabel 'speed [km/h]'\n"
        "plot '{1}' using 1:2 with lines lw 2 lc rgb '#888888' title 'target', '' using 1:3 with lines lw 1 lc rgb '#1f77b4' title 'vehicle'\n"
        "set xlabel 'time [s]'\nset ylabel 'gearbox loss [W]'\nplot {2}\nunset multiplot\n",
        d.title, data, losses);
    two_terminals(g, dir, "cycle_speed_losses", "1200,800", body, out);
    g.close();
    run_gnuplot(script, out);
  }
  // 2. Temperatures.
  {
    const std::string script = dir + "/cycle_temperatures.gp";
    auto g = open(script);
    std::string plot;
    for (std::size_t k = 0; k < d.temperatures_C.size(); ++k)
      plot += fmt::format("{}'{}' using 1:{} with lines lw 2 title '{}'", k ? ", " : "", data, 4 + classes.size() + k,
                          d.temperatures_C[k].first);
    const std::string body = fmt::format("set title '{}: gearbox temperatures'\nset xlabel 'time [s]'\nset ylabel 'temperature [degC]'\n"
                                         "set grid\nset key outside right\nplot {}\n",
                                         d.title, plot);
    two_terminals(g, dir, "cycle_temperatures", "1000,560", body, out);
    g.close();
    run_gnuplot(script, out);
  }
  // 3. Loss shares as bars.
  {
    const std::string bars = dir + "/cycle_loss_shares.dat";
    {
      auto f = open(bars);
      f << "# class share_pct\n";
      for (const auto& [cls, share] : d.class_share) f << fmt::format("\"{}\" {:.4f}\n", cls, 100.0 * share);
    }
    const std::string script = dir + "/cycle_loss_shares.gp";
    auto g = open(script);
    const std::string body = fmt::format(
        "set title '{}: shares of the gearbox loss energy'\nset ylabel 'share [%]'\nset yrange [0:*]\nset style fill solid 0.8\n"
        "set boxwidth 0.6\nset grid ytics\nunset key\nplot '{}' using 0:2:xtic(1) with boxes lc rgb '#4477aa', "
        "'' using 0:2:(sprintf('%.1f %%', $2)) with labels offset 0,1\n",
        d.title, bars);
    two_terminals(g, dir, "cycle_loss_shares", "800,500", body, out);
    g.close();
    run_gnuplot(script, out);
  }
  // 4. Classification heat maps, drive and coast: the total loss, then each loss class that lost energy (mesh,
  // churning, bearings, seals for the physical gearbox; the map-based one has only its total).
  if (d.dwell) {
    heat_map(d.dwell->drive, *d.dwell, "total", "drive", dir, "cycle_classification_drive",
             d.title + ": gearbox loss energy per class, drive", out);
    heat_map(d.dwell->coast, *d.dwell, "total", "coast", dir, "cycle_classification_coast",
             d.title + ": gearbox loss energy per class, coast", out);
    for (const auto& [cls, cells] : d.dwell->drive.energy_Wh) {
      if (cls == "total" || !(d.dwell->total_Wh(cls) > 0.0) || d.dwell->drive.energy_Wh.size() <= 2) continue;
      for (const char* mode : {"drive", "coast"}) {
        const DwellMatrix& m = std::string(mode) == "drive" ? d.dwell->drive : d.dwell->coast;
        heat_map(m, *d.dwell, cls, mode, dir, fmt::format("cycle_classification_{}_{}", cls, mode),
                 fmt::format("{}: {} loss energy per class, {}", d.title, cls, mode), out);
      }
    }
  }
  return out;
}

}  // namespace edrive::vehicle

// Pictures of maps and comparisons, drawn by gnuplot (Debian gnuplot-nox) from data and script files written
// next to the pictures, as PNG and SVG. If gnuplot is missing the data and scripts are still written and the
// functions return false with a message.
#pragma once

#include <string>
#include <vector>

#include "models/analysis/compare.h"
#include "models/analysis/operating_point.h"

namespace edrive::analysis {

struct PlotResult {
  bool ok = true;
  std::vector<std::string> files;
  std::string message;
};

// Efficiency contour map per temperature and mode (rows torque, columns speed): <dir>/efficiency_<T>C_<mode>.png/svg
PlotResult plot_efficiency_maps(const std::vector<MapPoint>& points, const std::string& dir);
// Deviation heat map per temperature and mode: <dir>/<prefix>_deviation_<T>C_<mode>.png/svg
PlotResult plot_deviation_maps(const Comparison& c, const std::string& dir, const std::string& prefix);
// Loss shares by class (mesh, churning, bearings, seals) per temperature and mode: <dir>/loss_shares.png/svg
PlotResult plot_loss_shares(const std::vector<MapPoint>& points, const std::string& dir);

// Time traces: columns of a whitespace-separated data file written by the caller (column 1 = time [s]) as lines,
// one per entry of `series` ({column number, legend}); <dir>/<base>.png/svg.
PlotResult plot_traces(const std::string& data_file, const std::vector<std::pair<int, std::string>>& series,
                       const std::string& dir, const std::string& base, const std::string& title,
                       const std::string& y_label);

// Residual-vs-feature panels (diagnosis.md "The report"): a whitespace data file whose first columns are the
// features and whose last two columns are the weighted residuals before and after; one panel per feature
// ({column number, axis label}), z before as open circles, z after as filled dots. <dir>/<base>.png/svg.
PlotResult plot_residuals_vs_features(const std::string& data_file, const std::vector<std::pair<int, std::string>>& features,
                                      int z_before_column, int z_after_column, const std::string& dir, const std::string& base,
                                      const std::string& title);

// Loss class of a breakdown column ("loss_mesh_stage1_W" -> "mesh", "loss_bearing_B12_W" -> "bearings").
std::string loss_class_of(const std::string& column);

}  // namespace edrive::analysis

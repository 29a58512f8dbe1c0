#include "models/diagnose/gearbox_diagnosis.h"

#include <cmath>

#include <fmt/format.h>

#include "lib/error.h"
#include "lib/units.h"
#include "models/analysis/calibrate.h"
#include "models/diagnose/catalogue.h"

namespace edrive::diagnose {

void set_effects(gearbox::GearboxBench& bench, const std::vector<std::string>& ids, const std::vector<double>& betas) {
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto params = bench.model().parameters().effect_sites(ids[k]);
    // An unknown id must not be ignored silently (a hidden effect that is not there would fake a null case).
    if (params.empty()) {
      (void)catalogue_entry(ids[k]);  // throws for an id outside the catalogue, listing the ids
      throw InputError(fmt::format("effect '{}': no component of this gearbox carries it", ids[k]));
    }
    for (int p : params) bench.model().parameters().set(p, betas[k]);
  }
}

Eigen::MatrixXd effect_signatures(gearbox::GearboxBench& bench, const std::vector<analysis::OperatingPoint>& ops,
                                  const std::vector<std::string>& ids, std::vector<double>* model_W) {
  std::vector<std::vector<int>> params;
  for (const auto& id : ids) {
    params.push_back(bench.model().parameters().effect_sites(id));
    if (params.back().empty()) throw InputError(fmt::format("effect '{}': no component of this gearbox carries it", id));
  }
  SteadyStateSolver solver(bench.model());
  Eigen::MatrixXd S(static_cast<long>(ops.size()), static_cast<long>(ids.size()));
  if (model_W) model_W->assign(ops.size(), 0.0);
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const analysis::MapPoint p = bench.solve(ops[i]);
    if (model_W) (*model_W)[i] = p.loss_W;
    for (std::size_t k = 0; k < ids.size(); ++k)
      S(static_cast<long>(i), static_cast<long>(k)) = analysis::loss_sensitivity(bench, solver, params[k]);
  }
  return S;
}

MapDiagnosisInput map_diagnosis_input(gearbox::GearboxBench& bench, const LubricantSpec& oil, const analysis::MeasuredMap& m,
                                      const Options& options, bool nonlinear_refit) {
  MapDiagnosisInput out;
  for (const auto& e : map_effects(bench.model())) {
    out.ids.push_back(e.id);
    out.input.effects.push_back(e);
  }
  std::vector<analysis::OperatingPoint> ops;
  for (const auto& p : m.points) ops.push_back(p.op);
  std::vector<double> model_W;
  out.input.signatures_W = effect_signatures(bench, ops, out.ids, &model_W);
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const auto& p = m.points[i];
    Observation o;
    o.output_torque_Nm = p.op.output_torque_Nm;
    o.output_speed_rpm = p.op.output_speed_rpm;
    o.oil_temp_C = p.op.oil_temp_C;
    o.viscosity_mm2_s = lubricant::kinematic_viscosity_mm2_s(units::celsius_to_kelvin(p.op.oil_temp_C), oil.nu40_mm2_s,
                                                             oil.nu100_mm2_s, oil.walther_c);
    o.output_power_W = p.op.output_torque_Nm * units::rpm_to_rad_s(p.op.output_speed_rpm);
    o.acquisition_order = static_cast<int>(i);
    o.mode = p.op.mode == analysis::PowerFlow::Motor ? 0 : 1;
    o.measured_W = p.loss_W;
    o.model_W = model_W[i];
    if (!p.sigma_W) throw InputError(fmt::format("{}:{}: the diagnosis needs sigma per point (use the noise model)", m.source, p.line));
    o.sigma_W = *p.sigma_W;
    out.input.obs.push_back(o);
  }
  out.input.options = options;
  if (nonlinear_refit) {
    // The refit re-solves the bench at the selected betas; the Jacobian by the implicit-function theorem.
    const std::vector<std::string> ids = out.ids;
    out.input.model.evaluate = [&bench, ids, ops](const std::vector<int>& effects, const std::vector<double>& betas,
                                                  std::vector<double>& W, Eigen::MatrixXd* J) {
      std::vector<std::string> sel;
      for (int e : effects) sel.push_back(ids[static_cast<std::size_t>(e)]);
      try {
        set_effects(bench, sel, betas);
        Eigen::MatrixXd S = effect_signatures(bench, ops, sel, &W);
        if (J) *J = S;
        set_effects(bench, sel, std::vector<double>(sel.size(), 0.0));
        return true;
      } catch (const Error&) {
        set_effects(bench, sel, std::vector<double>(sel.size(), 0.0));
        return false;
      }
    };
  }
  return out;
}

}  // namespace edrive::diagnose

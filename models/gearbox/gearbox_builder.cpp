#include "models/gearbox/gearbox_builder.h"

#include <cmath>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "components/losses/bearing_schaeffler.h"
#include "components/losses/churning_changenet.h"
#include "components/losses/churning_iso_tr14179.h"
#include "components/losses/gear_pair.h"
#include "components/losses/seal_iso_tr14179.h"
#include "components/losses/shaft_statics.h"
#include "components/losses/spin_loss_effects.h"
#include "components/rotary/inertia.h"
#include "components/signal/constant.h"
#include "lib/error.h"
#include "models/gearbox/gear_pair_spec.h"

namespace edrive::gearbox {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The shaft a shaft is rigidly coupled to, followed to the root of its coupling group.
std::string coupling_root(const GearboxSpec& g, std::string s) {
  for (int k = 0; k < 32; ++k) {
    bool changed = false;
    for (const auto& c : g.couplings)
      if (c.b == s) { s = c.a; changed = true; }
    if (!changed) break;
  }
  return s;
}

// Direction of positive rotation of each shaft relative to the input shaft in the housing: +1 or -1
// (every external mesh reverses it). The model's speeds are all positive in motor mode (ratios > 0); the
// shaft statics need the physical orientation to place the mesh points and bearings.
std::map<std::string, int> shaft_orientation(const GearboxSpec& g) {
  std::map<std::string, int> o;
  o[coupling_root(g, g.input_shaft)] = 1;
  for (std::size_t pass = 0; pass < g.stages.size() + 1; ++pass) {
    for (const auto& st : g.stages) {
      const std::string p = coupling_root(g, g.gear(st.pinion).shaft), w = coupling_root(g, g.gear(st.wheel).shaft);
      if (o.count(p) && !o.count(w)) o[w] = -o[p];
      if (o.count(w) && !o.count(p)) o[p] = -o[w];
    }
  }
  std::map<std::string, int> out;
  for (const auto& s : g.shafts) out[s.id] = o.count(coupling_root(g, s.id)) ? o[coupling_root(g, s.id)] : 1;
  return out;
}

// Reference pitch radius r = z m_n / (2 cos beta) [m].
double pitch_radius_m(const GearSpec& gear) { return 0.5 * gear.z * gear.m_n_mm * 1e-3 / std::cos(gear.beta_deg * kDeg); }

GearPairOptions gear_pair_options(const StageSpec& st, const LubricantSpec& oil) {
  GearPairOptions go;
  go.H_V_form = st.hv_form;
  go.lubricant = oil;
  go.niemann.K_A = st.K_A;
  go.niemann.X_L = st.X_L;
  go.niemann.R_a_m = st.R_a_um * 1e-6;
  return go;
}

BearingSchaefflerSpec bearing_schaeffler_spec(const BearingSpec& b) {
  BearingSchaefflerSpec bs;
  bs.d_bore_m = b.d_mm * 1e-3;
  bs.D_outer_m = b.D_mm * 1e-3;
  bs.C0_N = b.C0_kN * 1e3;
  bs.f0 = b.f0;
  bs.f1 = b.f1;
  if (b.Y > 0.0) bs.Y = b.Y;
  return bs;
}

// The two bearings of a supported shaft in the shaft's own frame (+x along its positive rotation): A at x = 0
// and B at x > 0, which may be the data file's bearing_b and bearing_a.
struct SupportFrame {
  double xa_mm = 0.0, xb_mm = 0.0;
  std::string id_a, id_b;
  AxialSupport axial = AxialSupport::LocatingA;
};

// The locating bearing keeps its role when the two bearings trade places; a tapered pair is symmetric.
AxialSupport with_bearings_swapped(AxialSupport axial) {
  switch (axial) {
    case AxialSupport::LocatingA: return AxialSupport::LocatingB;
    case AxialSupport::LocatingB: return AxialSupport::LocatingA;
    case AxialSupport::TaperedX:
    case AxialSupport::TaperedO: return axial;
  }
  return axial;
}

const BearingSpec& bearing_spec(const GearboxSpec& g, const std::string& id) {
  for (const auto& b : g.bearings)
    if (b.id == id) return b;
  throw InputError(fmt::format("{}: no bearing '{}'", g.source, id));
}

SupportFrame support_frame(const GearboxSpec& g, const ShaftSupportSpec& sup, int orientation) {
  const BearingSpec& ba = bearing_spec(g, sup.bearing_a);
  const BearingSpec& bb = bearing_spec(g, sup.bearing_b);
  SupportFrame f{orientation * *ba.x_mm, orientation * *bb.x_mm, ba.id, bb.id, sup.axial};
  if (f.xb_mm < f.xa_mm) {
    std::swap(f.xa_mm, f.xb_mm);
    std::swap(f.id_a, f.id_b);
    f.axial = with_bearings_swapped(f.axial);
  }
  if (!(f.xb_mm > f.xa_mm))
    throw InputError(fmt::format("{}: shaft '{}': bearings '{}' and '{}' are at the same axial position", g.source, sup.shaft, f.id_a, f.id_b));
  return f;
}

ImmersionSpec immersion_spec(const ChurningSpec& c) {
  switch (c.immersion) {
    case ImmersionModel::Given: return ImmersionSpec::given(c.depth_mm * 1e-3, c.oil_volume_l * 1e-3);
    case ImmersionModel::RectangularSump:
      return ImmersionSpec::rectangular_sump(
          c.oil_volume_l * 1e-3, {c.sump_length_mm * 1e-3, c.sump_width_mm * 1e-3, c.sump_floor_below_axis_mm * 1e-3});
  }
  throw ModelError("churning: unknown immersion model");
}

ChurningChangenetSpec changenet_spec(const GearSpec& gear, const ChurningSpec& c, const LubricantSpec& oil) {
  ChurningChangenetSpec cs;
  cs.tip_radius_m = 0.5 * gear.d_a_mm * 1e-3;
  cs.pitch_radius_m = pitch_radius_m(gear);
  // Without a root diameter the tooth is full depth, 2.25 m_n.
  cs.tooth_height_m = gear.d_f_mm > 0.0 ? 0.5 * (gear.d_a_mm - gear.d_f_mm) * 1e-3 : 2.25 * gear.m_n_mm * 1e-3;
  cs.face_width_m = gear.b_mm * 1e-3;
  cs.tooth_height_ref_m = 2.25 * gear.m_n_mm * 1e-3;
  cs.teeth = gear.z;
  cs.pressure_angle_rad = gear.alpha_n_deg * kDeg;
  cs.immersion = immersion_spec(c);
  cs.oil = oil;
  return cs;
}

ChurningIsoTr14179Spec iso_tr14179_spec(const GearSpec& gear, const ChurningSpec& c) {
  ChurningIsoTr14179Spec cs;
  cs.pitch_radius_m = pitch_radius_m(gear);
  cs.tip_radius_m = 0.5 * gear.d_a_mm * 1e-3;
  cs.face_width_m = gear.b_mm * 1e-3;
  cs.immersion = immersion_spec(c);
  cs.contact_height_m = cs.tip_radius_m;
  cs.housing_side_area_m2 = c.housing_side_area_m2;
  cs.housing_circumference_m = c.housing_circumference_m;
  return cs;
}

// The mesh forces on one gear, as the statics of its shaft take them.
struct GearForces {
  SignalOutput Ft, Fr, Fa;
  double r_w_m = 0.0;
  double direction_rad = 0.0;  // mesh point direction in the housing frame
};

// The steps of build_gearbox, each adding one kind of part; later steps use what earlier ones made (the shafts,
// the mesh forces, the bearings). Components are added in a fixed order, so every build of a data file gives the
// same model (the same unknowns in the same order).
class GearboxBuilder {
 public:
  GearboxBuilder(System& scope, const GearboxSpec& spec, const BuildOptions& options)
      : scope_(scope), g_(spec), options_(options), oil_(spec.lubricants.at(spec.oil)) {
    parts_.ratio = spec.overall_ratio();
  }

  void add_shafts();
  void add_stages();
  void add_bearings();
  void add_shaft_statics();
  void add_fixed_bearing_loads();
  void add_seals();
  void add_churning();
  void add_effect_sites();
  void join_heat_ports();
  void switch_on_effects();
  GearboxParts parts() { return std::move(parts_); }

 private:
  void add_stage(const StageSpec& st);
  void add_statics(const ShaftSupportSpec& sup, int orientation);
  ShaftStaticsSpec statics_spec(const SupportFrame& f, const std::vector<const GearSpec*>& on_shaft, int orientation);
  template <class Churning>
  void place_churning(Churning& churning, const GearSpec& gear);
  void add_loss(const Component& c, const ThermalPort& heat_port, const std::string& column, const std::string& loss_class,
                bool calibrated);

  System& scope_;
  const GearboxSpec& g_;
  const BuildOptions& options_;
  const LubricantSpec& oil_;
  GearboxParts parts_;
  std::map<std::string, Inertia*> shaft_;
  std::map<std::string, BearingSchaeffler*> bearing_;
  std::map<std::string, GearForces> forces_;  // by gear id
  std::set<std::string> loaded_;              // bearings whose loads come from shaft statics
};

// Every loss is a column of the breakdown, leaves through its heat port (join_heat_ports) and, if calibrated,
// is scaled by its class's factor.
void GearboxBuilder::add_loss(const Component& c, const ThermalPort& heat_port, const std::string& column,
                              const std::string& loss_class, bool calibrated) {
  parts_.losses.push_back({column, loss_class, heat_port});
  if (calibrated) parts_.class_factor_params[loss_class].push_back(c.name() + ".loss_scale");
}

// One inertia per shaft, carrying its gears as solid discs at the reference pitch radius (J = pi rho b r^4 / 2);
// couplings join shafts rigidly.
void GearboxBuilder::add_shafts() {
  std::map<std::string, double> J;
  for (const auto& s : g_.shafts) J[s.id] = options_.shaft_inertia_floor_kg_m2;
  for (const auto& gear : g_.gears)
    J[gear.shaft] += 0.5 * std::numbers::pi * options_.steel_density_kg_m3 * gear.b_mm * 1e-3 * std::pow(pitch_radius_m(gear), 4);
  for (const auto& s : g_.shafts) shaft_[s.id] = &scope_.add<Inertia>("shaft_" + s.id, J[s.id], 0.0);
  for (const auto& c : g_.couplings) scope_.connect(shaft_[c.a]->flange_b, shaft_[c.b]->flange_a);
  parts_.input = shaft_[g_.input_shaft]->flange_a;
  parts_.output = shaft_[g_.output_shaft]->flange_b;
}

void GearboxBuilder::add_stages() {
  for (const auto& st : g_.stages) add_stage(st);
}

// A GearPair between the pinion's and the wheel's shaft; its mesh forces feed the statics of both shafts (the
// wheel's mesh point is opposite the pinion's).
void GearboxBuilder::add_stage(const StageSpec& st) {
  const GearSpec& p = g_.gear(st.pinion);
  const GearSpec& w = g_.gear(st.wheel);
  auto& pair = scope_.add<GearPair>(st.id, gear_pair_spec(g_, st), st.method, gear_pair_options(st, oil_));
  scope_.connect(shaft_[p.shaft]->flange_b, pair.flange_a);
  scope_.connect(pair.flange_b, shaft_[w.shaft]->flange_b);
  add_loss(pair, pair.heat_port, "loss_mesh_" + st.id + "_W", "mesh", true);
  const auto geo = pair.geometry();
  forces_[p.id] = {pair.F_t1, pair.F_r1, pair.F_a1, 0.5 * geo.d_w1, st.direction_deg * kDeg};
  forces_[w.id] = {pair.F_t2, pair.F_r2, pair.F_a2, 0.5 * geo.d_w2, st.direction_deg * kDeg + std::numbers::pi};
}

void GearboxBuilder::add_bearings() {
  for (const auto& b : g_.bearings) {
    auto& br = scope_.add<BearingSchaeffler>(b.id, b.type, bearing_schaeffler_spec(b), g_.lubricants.at(b.lubricant));
    scope_.connect(shaft_[b.shaft]->flange_b, br.flange);
    parts_.housing_probes.push_back(br.housing_port);
    bearing_[b.id] = &br;
    add_loss(br, br.heat_port, "loss_bearing_" + b.id + "_W", "bearings", true);
  }
}

// The bearing loads of each supported shaft from the mesh forces of its gears.
void GearboxBuilder::add_shaft_statics() {
  const auto orientation = shaft_orientation(g_);
  for (const auto& sup : g_.supports) add_statics(sup, orientation.at(sup.shaft));
}

void GearboxBuilder::add_statics(const ShaftSupportSpec& sup, int orientation) {
  const SupportFrame f = support_frame(g_, sup, orientation);
  std::vector<const GearSpec*> on_shaft;
  for (const auto& gear : g_.gears)
    if (gear.shaft == sup.shaft && forces_.count(gear.id)) on_shaft.push_back(&gear);
  if (on_shaft.empty()) throw InputError(fmt::format("{}: shaft '{}' has a support but no meshing gear", g_.source, sup.shaft));
  auto& statics = scope_.add<ShaftStatics>("statics_" + sup.shaft, statics_spec(f, on_shaft, orientation));
  for (std::size_t i = 0; i < on_shaft.size(); ++i) {
    const GearForces& gf = forces_[on_shaft[i]->id];
    scope_.connect(gf.Ft, statics.gear[i].Ft);
    scope_.connect(gf.Fr, statics.gear[i].Fr);
    scope_.connect(gf.Fa, statics.gear[i].Fa);
  }
  scope_.connect(statics.bearing_a, bearing_[f.id_a]->load);
  scope_.connect(statics.bearing_b, bearing_[f.id_b]->load);
  loaded_.insert(f.id_a);
  loaded_.insert(f.id_b);
}

ShaftStaticsSpec GearboxBuilder::statics_spec(const SupportFrame& f, const std::vector<const GearSpec*>& on_shaft, int orientation) {
  ShaftStaticsSpec ss;
  ss.gears.clear();
  ss.bearing_b_x_m = (f.xb_mm - f.xa_mm) * 1e-3;
  ss.axial = f.axial;
  for (const GearSpec* gear : on_shaft) {
    ShaftGear sg;
    sg.x_m = (orientation * gear->x_mm - f.xa_mm) * 1e-3;
    sg.r_w_m = forces_[gear->id].r_w_m;
    // A shaft turning the other way sees the transverse plane mirrored (z -> -z): the angle changes sign.
    sg.mesh_angle_rad = orientation * forces_[gear->id].direction_rad;
    sg.tangential_sign = -1.0;  // GearPair: F_t on the gear opposing rotation; ShaftStatics: torque +r F_t on the shaft
    ss.gears.push_back(sg);
  }
  return ss;
}

// Bearings on shafts without statics carry the fixed loads of the data file.
void GearboxBuilder::add_fixed_bearing_loads() {
  for (const auto& b : g_.bearings) {
    if (loaded_.count(b.id)) continue;
    auto& Fr = scope_.add<Constant>(b.id + "_radial_load", b.radial_load_N, "N");
    auto& Fa = scope_.add<Constant>(b.id + "_axial_load", b.axial_load_N, "N");
    scope_.connect(Fr.y, bearing_[b.id]->load.radial);
    scope_.connect(Fa.y, bearing_[b.id]->load.axial);
  }
}

// A contactless seal has no loss, so nothing to calibrate; it keeps its breakdown column.
void GearboxBuilder::add_seals() {
  for (const auto& s : g_.seals) {
    auto& seal = scope_.add<SealIsoTr14179>(s.id, s.d_mm * 1e-3, s.contactless ? SealContact::Contactless : SealContact::ContactLip,
                                            s.c_W_per_mm2_rpm);
    scope_.connect(shaft_[s.shaft]->flange_b, seal.flange);
    add_loss(seal, seal.heat_port, "loss_seal_" + s.id + "_W", "seals", !s.contactless);
  }
}

// The churning of the dipping gear, with the law the data file names.
void GearboxBuilder::add_churning() {
  if (!g_.churning) return;
  const ChurningSpec& c = *g_.churning;
  const GearSpec& gear = g_.gear(c.gear);
  switch (c.method) {
    case ChurningLaw::Changenet: place_churning(scope_.add<ChurningChangenet>("churning", changenet_spec(gear, c, oil_)), gear); break;
    case ChurningLaw::IsoTr14179: place_churning(scope_.add<ChurningIsoTr14179>("churning", iso_tr14179_spec(gear, c)), gear); break;
  }
}

template <class Churning>
void GearboxBuilder::place_churning(Churning& churning, const GearSpec& gear) {
  scope_.connect(shaft_[gear.shaft]->flange_b, churning.flange);
  add_loss(churning, churning.heat_port, "loss_churning_W", "churning", true);
}

// Candidate effects of the diagnosis catalogue that no loss component carries (all zero by default).
void GearboxBuilder::add_effect_sites() {
  auto& fx_in = scope_.add<SpinLossEffects>("effects_input", SpinLossEffects::Site::Input, oil_);
  scope_.connect(shaft_[g_.input_shaft]->flange_b, fx_in.flange);
  auto& fx_out = scope_.add<SpinLossEffects>("effects_output", SpinLossEffects::Site::Output, oil_);
  scope_.connect(shaft_[g_.output_shaft]->flange_b, fx_out.flange);
  add_loss(fx_in, fx_in.heat_port, "loss_effects_W", "effects", false);
  add_loss(fx_out, fx_out.heat_port, "loss_effects_output_W", "effects", false);
}

// The oil heat node is the connection set of all loss heat ports (the first one names it); the bench fixes its
// temperature, a thermal model attaches the oil volume's capacity to it.
void GearboxBuilder::join_heat_ports() {
  for (const auto& loss : parts_.losses) {
    if (!parts_.oil.valid()) parts_.oil = loss.heat_port;
    else scope_.connect(loss.heat_port, parts_.oil);
  }
}

// Effect values switched on in the data file ("effects": {"windage_w3": 0.4, ...}) apply to every component
// that carries the effect.
void GearboxBuilder::switch_on_effects() {
  auto& params = scope_.model().parameters();
  for (const auto& [id, beta] : g_.effects) {
    bool found = false;
    for (int p : params.effect_sites(id)) {
      if (params.info(p).name.rfind(scope_.prefix() + ".", 0) != 0) continue;  // another gearbox's
      params.set(p, beta);
      found = true;
    }
    if (!found) throw InputError(fmt::format("{}: /effects/{}: no component of this gearbox carries that effect", g_.source, id));
  }
}

}  // namespace

GearboxParts build_gearbox(System& scope, const GearboxSpec& spec, const BuildOptions& options) {
  GearboxBuilder builder(scope, spec, options);
  builder.add_shafts();
  builder.add_stages();
  builder.add_bearings();
  builder.add_shaft_statics();
  builder.add_fixed_bearing_loads();
  builder.add_seals();
  builder.add_churning();
  builder.add_effect_sites();
  builder.join_heat_ports();
  builder.switch_on_effects();
  return builder.parts();
}

}  // namespace edrive::gearbox

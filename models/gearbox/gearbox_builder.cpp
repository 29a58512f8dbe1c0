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

BearingType bearing_type(const std::string& t) {
  if (t == "deep_groove_ball") return BearingType::DeepGrooveBall;
  if (t == "cylindrical_roller") return BearingType::CylindricalRoller;
  return BearingType::TaperedRoller;
}

gear::GearLossFactorForm hv_form(const std::string& f) {
  if (f == "ohlendorf") return gear::GearLossFactorForm::Ohlendorf;
  if (f == "uniform") return gear::GearLossFactorForm::Uniform;
  return gear::GearLossFactorForm::RigidSharing;
}

}  // namespace

GearboxParts build_gearbox(System& scope, const GearboxSpec& g, const BuildOptions& options) {
  GearboxParts parts;
  parts.ratio = g.overall_ratio();
  const LubricantSpec& oil = g.lubricants.at(g.oil);

  // The oil heat node is the connection set of all loss heat ports (the first one names it); the bench fixes
  // its temperature, a thermal model attaches the oil volume's capacity to it.
  auto join_oil = [&](const ThermalPort& hp) {
    if (!parts.oil.valid()) parts.oil = hp;
    else scope.connect(hp, parts.oil);
  };

  // One inertia per shaft; couplings join shafts rigidly.
  std::map<std::string, double> J;
  for (const auto& s : g.shafts) J[s.id] = options.shaft_inertia_floor_kg_m2;
  for (const auto& gear : g.gears) {
    // Solid disc at the reference pitch diameter: J = pi rho b r^4 / 2.
    const double r = 0.5 * gear.z * gear.m_n_mm * 1e-3 / std::cos(gear.beta_deg * kDeg);
    J[gear.shaft] += 0.5 * std::numbers::pi * options.steel_density_kg_m3 * gear.b_mm * 1e-3 * std::pow(r, 4);
  }
  std::map<std::string, Inertia*> shaft;
  for (const auto& s : g.shafts) shaft[s.id] = &scope.add<Inertia>("shaft_" + s.id, J[s.id], 0.0);
  for (const auto& c : g.couplings) scope.connect(shaft[c.a]->flange_b, shaft[c.b]->flange_a);
  parts.input = shaft[g.input_shaft]->flange_a;
  parts.output = shaft[g.output_shaft]->flange_b;

  // Gear stages.
  struct GearForces {
    SignalOutput Ft, Fr, Fa;
    double r_w_m = 0.0;
    double direction_rad = 0.0;  // mesh point direction in the housing frame
  };
  std::map<std::string, GearForces> forces;
  for (const auto& st : g.stages) {
    const GearSpec& p = g.gear(st.pinion);
    const GearSpec& w = g.gear(st.wheel);
    gear::HelicalGearPairSpec gs;
    gs.z1 = p.z;
    gs.z2 = w.z;
    gs.m_n_mm = p.m_n_mm;
    gs.alpha_n_deg = p.alpha_n_deg;
    gs.beta_deg = p.beta_deg;
    gs.b1_mm = p.b_mm;
    gs.b2_mm = w.b_mm;
    gs.d_a1_mm = p.d_a_mm;
    gs.d_a2_mm = w.d_a_mm;
    gs.a_mm = st.centre_distance_mm;
    gs.pinion_hand = p.hand == "left" ? gear::GearHand::Left : gear::GearHand::Right;
    GearPairOptions go;
    go.H_V_form = hv_form(st.hv_form);
    go.lubricant = oil;
    go.niemann.K_A = st.K_A;
    go.niemann.X_L = st.X_L;
    go.niemann.R_a_m = st.R_a_um * 1e-6;
    const MeshLossMethod method = st.method == "sliding_rolling" ? MeshLossMethod::SlidingRolling : MeshLossMethod::Niemann;
    auto& pair = scope.add<GearPair>(st.id, gs, method, go);
    scope.connect(shaft[p.shaft]->flange_b, pair.flange_a);
    scope.connect(pair.flange_b, shaft[w.shaft]->flange_b);
    join_oil(pair.heat_port);
    parts.losses.push_back({"loss_mesh_" + st.id + "_W", "mesh", pair.heat_port});
    parts.class_factor_params["mesh"].push_back(pair.name() + ".loss_scale");
    const auto geo = pair.geometry();
    forces[p.id] = {pair.F_t1, pair.F_r1, pair.F_a1, 0.5 * geo.d_w1, st.direction_deg * kDeg};
    forces[w.id] = {pair.F_t2, pair.F_r2, pair.F_a2, 0.5 * geo.d_w2, st.direction_deg * kDeg + std::numbers::pi};
  }

  // Bearings.
  std::map<std::string, BearingSchaeffler*> bearing;
  for (const auto& b : g.bearings) {
    BearingSchaefflerSpec bs;
    bs.d_bore_m = b.d_mm * 1e-3;
    bs.D_outer_m = b.D_mm * 1e-3;
    bs.C0_N = b.C0_kN * 1e3;
    bs.f0 = b.f0;
    bs.f1 = b.f1;
    if (b.Y > 0.0) bs.Y = b.Y;
    auto& br = scope.add<BearingSchaeffler>(b.id, bearing_type(b.type), bs, g.lubricants.at(b.lubricant));
    scope.connect(shaft[b.shaft]->flange_b, br.flange);
    join_oil(br.heat_port);
    parts.housing_probes.push_back(br.housing_port);
    bearing[b.id] = &br;
    parts.losses.push_back({"loss_bearing_" + b.id + "_W", "bearings", br.heat_port});
    parts.class_factor_params["bearings"].push_back(br.name() + ".loss_scale");
  }

  // Shaft statics: bearing loads from the mesh forces. Bearings on shafts without statics get fixed loads.
  const auto orientation = shaft_orientation(g);
  std::set<std::string> loaded;
  for (const auto& sup : g.supports) {
    const int o = orientation.at(sup.shaft);
    const BearingSpec* ba = nullptr;
    const BearingSpec* bb = nullptr;
    for (const auto& b : g.bearings) {
      if (b.id == sup.bearing_a) ba = &b;
      if (b.id == sup.bearing_b) bb = &b;
    }
    // In the shaft's own frame (+x along its positive rotation) bearing A sits at x = 0 and B at x > 0.
    double xa = o * *ba->x_mm, xb = o * *bb->x_mm;
    std::string id_a = ba->id, id_b = bb->id;
    std::string axial = sup.axial;
    if (xb < xa) {
      std::swap(xa, xb);
      std::swap(id_a, id_b);
      if (axial == "locating_a") axial = "locating_b";
      else if (axial == "locating_b") axial = "locating_a";
    }
    if (!(xb > xa)) throw InputError(fmt::format("{}: shaft '{}': bearings '{}' and '{}' are at the same axial position", g.source, sup.shaft, id_a, id_b));
    ShaftStaticsSpec ss;
    ss.gears.clear();
    ss.bearing_b_x_m = (xb - xa) * 1e-3;
    ss.axial = axial == "locating_a" ? AxialSupport::LocatingA
             : axial == "locating_b" ? AxialSupport::LocatingB
             : axial == "tapered_x"  ? AxialSupport::TaperedX
                                     : AxialSupport::TaperedO;
    std::vector<const GearSpec*> on_shaft;
    for (const auto& gear : g.gears)
      if (gear.shaft == sup.shaft && forces.count(gear.id)) on_shaft.push_back(&gear);
    if (on_shaft.empty()) throw InputError(fmt::format("{}: shaft '{}' has a support but no meshing gear", g.source, sup.shaft));
    for (const GearSpec* gear : on_shaft) {
      ShaftGear sg;
      sg.x_m = (o * gear->x_mm - xa) * 1e-3;
      sg.r_w_m = forces[gear->id].r_w_m;
      // A shaft turning the other way sees the transverse plane mirrored (z -> -z): the angle changes sign.
      sg.mesh_angle_rad = o * forces[gear->id].direction_rad;
      sg.tangential_sign = -1.0;  // GearPair: F_t on the gear opposing rotation; ShaftStatics: torque +r F_t on the shaft
      ss.gears.push_back(sg);
    }
    auto& statics = scope.add<ShaftStatics>("statics_" + sup.shaft, ss);
    for (std::size_t i = 0; i < on_shaft.size(); ++i) {
      const GearForces& f = forces[on_shaft[i]->id];
      scope.connect(f.Ft, statics.gear[i].Ft);
      scope.connect(f.Fr, statics.gear[i].Fr);
      scope.connect(f.Fa, statics.gear[i].Fa);
    }
    scope.connect(statics.bearing_a, bearing[id_a]->load);
    scope.connect(statics.bearing_b, bearing[id_b]->load);
    loaded.insert(id_a);
    loaded.insert(id_b);
  }
  for (const auto& b : g.bearings) {
    if (loaded.count(b.id)) continue;
    auto& Fr = scope.add<Constant>(b.id + "_radial_load", b.radial_load_N, "N");
    auto& Fa = scope.add<Constant>(b.id + "_axial_load", b.axial_load_N, "N");
    scope.connect(Fr.y, bearing[b.id]->load.radial);
    scope.connect(Fa.y, bearing[b.id]->load.axial);
  }

  // Seals.
  for (const auto& s : g.seals) {
    auto& seal = scope.add<SealIsoTr14179>(s.id, s.d_mm * 1e-3, s.contactless ? SealContact::Contactless : SealContact::ContactLip,
                                           s.c_W_per_mm2_rpm);
    scope.connect(shaft[s.shaft]->flange_b, seal.flange);
    join_oil(seal.heat_port);
    parts.losses.push_back({"loss_seal_" + s.id + "_W", "seals", seal.heat_port});
    if (!s.contactless) parts.class_factor_params["seals"].push_back(seal.name() + ".loss_scale");
  }

  // Churning of the dipping gear.
  if (g.churning) {
    const ChurningSpec& c = *g.churning;
    const GearSpec& gear = g.gear(c.gear);
    const double r_p = 0.5 * gear.z * gear.m_n_mm * 1e-3 / std::cos(gear.beta_deg * kDeg);
    const double r_t = 0.5 * gear.d_a_mm * 1e-3;
    const double h_t = gear.d_f_mm > 0.0 ? 0.5 * (gear.d_a_mm - gear.d_f_mm) * 1e-3 : 2.25 * gear.m_n_mm * 1e-3;
    ImmersionSpec imm;
    if (c.immersion == "given") {
      imm = ImmersionSpec::given(c.depth_mm * 1e-3, c.oil_volume_l * 1e-3);
    } else {
      imm.kind = ImmersionSpec::Kind::RectangularSump;
      imm.oil_volume_m3 = c.oil_volume_l * 1e-3;
      imm.rectangular.length_m = c.sump_length_mm * 1e-3;
      imm.rectangular.width_m = c.sump_width_mm * 1e-3;
      imm.rectangular.floor_below_axis_m = c.sump_floor_below_axis_mm * 1e-3;
    }
    Component* churn = nullptr;
    ThermalPort hp;
    RotaryPort fl;
    if (c.method == "changenet") {
      ChurningChangenetSpec cs;
      cs.tip_radius_m = r_t;
      cs.pitch_radius_m = r_p;
      cs.tooth_height_m = h_t;
      cs.face_width_m = gear.b_mm * 1e-3;
      cs.tooth_height_ref_m = 2.25 * gear.m_n_mm * 1e-3;
      cs.teeth = gear.z;
      cs.pressure_angle_rad = gear.alpha_n_deg * kDeg;
      cs.immersion = imm;
      cs.oil = oil;
      auto& ch = scope.add<ChurningChangenet>("churning", cs);
      churn = &ch;
      hp = ch.heat_port;
      fl = ch.flange;
    } else {
      ChurningIsoTr14179Spec cs;
      cs.pitch_radius_m = r_p;
      cs.tip_radius_m = r_t;
      cs.face_width_m = gear.b_mm * 1e-3;
      cs.immersion = imm;
      cs.contact_height_m = r_t;
      cs.housing_side_area_m2 = c.housing_side_area_m2;
      cs.housing_circumference_m = c.housing_circumference_m;
      auto& ch = scope.add<ChurningIsoTr14179>("churning", cs);
      churn = &ch;
      hp = ch.heat_port;
      fl = ch.flange;
    }
    scope.connect(shaft[gear.shaft]->flange_b, fl);
    join_oil(hp);
    parts.losses.push_back({"loss_churning_W", "churning", hp});
    parts.class_factor_params["churning"].push_back(churn->name() + ".loss_scale");
  }
  // Candidate effects of the diagnosis catalogue that no loss component carries (all zero by default).
  auto& fx_in = scope.add<SpinLossEffects>("effects_input", SpinLossEffects::Site::Input, oil);
  scope.connect(shaft[g.input_shaft]->flange_b, fx_in.flange);
  join_oil(fx_in.heat_port);
  auto& fx_out = scope.add<SpinLossEffects>("effects_output", SpinLossEffects::Site::Output, oil);
  scope.connect(shaft[g.output_shaft]->flange_b, fx_out.flange);
  join_oil(fx_out.heat_port);
  parts.losses.push_back({"loss_effects_W", "effects", fx_in.heat_port});
  parts.losses.push_back({"loss_effects_output_W", "effects", fx_out.heat_port});
  // Effect values switched on in the data file ("effects": {"windage_w3": 0.4, ...}) apply to every component
  // that carries the effect.
  for (const auto& [id, beta] : g.effects) {
    bool found = false;
    for (int p = 0; p < static_cast<int>(scope.model().parameters().size()); ++p) {
      const std::string& n = scope.model().parameters().info(p).name;
      const std::string key = ".effect." + id;
      if (n.rfind(scope.prefix() + ".", 0) == 0 && n.size() >= key.size() && n.compare(n.size() - key.size(), key.size(), key) == 0) {
        scope.model().parameters().set(p, beta);
        found = true;
      }
    }
    if (!found) throw InputError(fmt::format("{}: /effects/{}: no component of this gearbox carries that effect", g.source, id));
  }
  return parts;
}

}  // namespace edrive::gearbox

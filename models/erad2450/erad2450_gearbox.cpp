// The eRAD2450 gearbox as a C++ model file (the data of models/erad2450/erad2450.json, written as C++ values).
// Read top to bottom: the data per part in catalogue units (as published; "ASSUMED" marks the values the data
// file lists under "assumptions"), then the gearbox built from library components, converted to SI where
// each component is made. Two-stage, three-shaft helical gearbox of the eRAD2450 electric rear-axle drive
// (245 kW, max 16500 rpm, 626 N m at the rotor), overall ratio 8.895, on its test bench with the
// differential locked.
#include "models/erad2450/erad2450_gearbox.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "components/losses/bearing_schaeffler.h"
#include "components/losses/churning_changenet.h"
#include "components/losses/gear_pair.h"
#include "components/losses/seal_iso_tr14179.h"
#include "components/losses/shaft_statics.h"
#include "components/losses/spin_loss_effects.h"
#include "components/rotary/inertia.h"
#include "components/signal/constant.h"
#include "lib/error.h"

namespace edrive::models {

namespace {

constexpr double mm = 1e-3;                       // catalogue lengths [mm] -> [m]
constexpr double deg = std::numbers::pi / 180.0;  // catalogue angles [deg] -> [rad]

// ======================================= Data (erad2450.json) =======================================

// --- Lubricants ---------------------------------------------------------------------------------------
// Gearbox oil (gears, churning, the oil-lubricated bearings). Published: nu40, nu100, rho15, eta40 = 26.6 mPa s,
// pressure-viscosity 2.4e-3 1/bar; a_rho chosen to reproduce eta40 (physics.md 2.2).
const LubricantSpec kOil{.name = "BOT350M3", .grease = false, .nu40_mm2_s = 32.0, .nu100_mm2_s = 6.3,
                         .rho15_kg_m3 = 852.0, .a_rho_per_K = 9.742e-4, .walther_c = 0.7, .alpha_p_per_Pa = 2.4e-8};
// Grease of the sealed bearings: base-oil viscosities (the bearing friction law uses the base oil); a_rho
// reproduces 74.4 mPa s at 40 degC.
const LubricantSpec kGrease{.name = "Rhenus Norlith STM3", .grease = true, .nu40_mm2_s = 80.0, .nu100_mm2_s = 10.0,
                            .rho15_kg_m3 = 950.0, .a_rho_per_K = 8.421e-4, .walther_c = 0.7, .alpha_p_per_Pa = 2.4e-8};

// --- Shafts -------------------------------------------------------------------------------------------
// rotor (e-machine rotor, on two sealed grease bearings) = input (involute spline) -> stage 1 -> intermediate
// -> stage 2 -> output (differential cage) = drive (differential locked on the bench).
constexpr double kShaftInertiaFloor_kg_m2 = 1e-4;  // a shaft without gears still carries a small inertia
constexpr double kSteelDensity_kg_m3 = 7850.0;     // gears as solid discs at the pitch radius for their inertia
// Direction of rotation relative to the input shaft (each external mesh reverses it): the shaft statics work in
// each shaft's own frame (+x along its positive rotation), mirrored for a shaft turning the other way.
constexpr int kWithInput = +1;     // rotor, input, output, drive
constexpr int kAgainstInput = -1;  // intermediate

// --- Gears --------------------------------------------------------------------------------------------
struct Gear {
  int z;
  double m_n_mm, alpha_n_deg, beta_deg;
  gear::GearHand hand;
  double b_mm, d_a_mm, d_f_mm;
  double x_mm;  // axial position, same axis as the bearings' x_mm (from the motor-side housing face)
};
// ASSUMED (x_mm of every gear): axial positions are not published; chosen from the bearing widths and a compact
// layout (stage-1 mesh plane at 40 mm, stage-2 at 100 mm from the motor-side housing face) so the shaft statics
// can compute bearing loads.
constexpr Gear kStage1Pinion{.z = 27, .m_n_mm = 1.86, .alpha_n_deg = 18.0, .beta_deg = 18.0, .hand = gear::GearHand::Right,
                             .b_mm = 42.0, .d_a_mm = 58.411, .d_f_mm = 48.516, .x_mm = 40.0};
constexpr Gear kStage1Wheel{.z = 79, .m_n_mm = 1.86, .alpha_n_deg = 18.0, .beta_deg = 18.0, .hand = gear::GearHand::Left,
                            .b_mm = 39.0, .d_a_mm = 158.08, .d_f_mm = 148.73, .x_mm = 40.0};
constexpr Gear kStage2Pinion{.z = 25, .m_n_mm = 2.72, .alpha_n_deg = 18.0, .beta_deg = 21.5, .hand = gear::GearHand::Left,
                             .b_mm = 51.0, .d_a_mm = 81.565, .d_f_mm = 66.75, .x_mm = 100.0};
// Tip diameter 227.226 mm: the published table swaps the tip and pitch cells (physics.md 3.2).
constexpr Gear kStage2Wheel{.z = 76, .m_n_mm = 2.72, .alpha_n_deg = 18.0, .beta_deg = 21.5, .hand = gear::GearHand::Right,
                            .b_mm = 48.0, .d_a_mm = 227.226, .d_f_mm = 213.354, .x_mm = 100.0};

// --- Gear stages (mesh loss after Niemann / ISO/TR 14179-2, physics.md 4) --------------------------------
struct Stage {
  double centre_distance_mm;
  double direction_deg;  // from the pinion's axis to the wheel's axis in the housing's transverse plane (statics)
  double R_a_um, X_L, K_A;
};
// Stage 1. Centre distance: the published 90 mm is impossible (base radii sum to 98.09 mm); 104.0 mm inferred
// from the tip/root clearances (physics.md 3.2).
// ASSUMED (both stages): R_a = 0.5 um (ground gears), X_L = 1 (mineral-oil lubricant factor; the base stock of
// BOT350M3 is not published), K_A = 1 (steady bench).
constexpr Stage kStage1{.centre_distance_mm = 104.0, .direction_deg = 0.0, .R_a_um = 0.5, .X_L = 1.0, .K_A = 1.0};
// Stage 2. ASSUMED direction: its centre line at 120 deg to stage 1 in the transverse plane (a compact triangular
// shaft arrangement); only affects how the two mesh forces on the intermediate shaft add.
constexpr Stage kStage2{.centre_distance_mm = 148.0, .direction_deg = 120.0, .R_a_um = 0.5, .X_L = 1.0, .K_A = 1.0};
// Gear loss factor H_V: rigid equal load sharing generalised to eps_1 > 1 (physics.md 4.2(b)); both pinions have
// eps_1 > 1.
constexpr gear::GearLossFactorForm kHvForm = gear::GearLossFactorForm::RigidSharing;

// --- Bearings (Schaeffler / Palmgren friction, physics.md 7) --------------------------------------------
struct Bearing {
  BearingType type;
  double d_mm, D_mm, C0_kN;
  double f0, f1;
  double Y = 0.0;     // tapered roller bearings only
  double x_mm = 0.0;  // axial position (bearings of the shafts with statics)
  const LubricantSpec* lubricant = &kOil;
};
// ASSUMED (f0, f1): Schaeffler HR1 (2006) per series (physics.md 7.2(a)): grease 1.1 for 60-series DGBB, oil bath
// 2.0 NU206, 2.3 6308, 4.5 tapered 320; f1 0.0007/0.0009 (P0/C0)^0.5 DGBB, 0.0003 NU2, 0.0004 tapered; the seal
// friction of the 2RS bearings is not included.
// Y = 1.48 for 32011-X (three catalogues agree, physics.md 7.1).
// ASSUMED (x_mm): see the gears.
// Rotor: deep groove ball 6009-2RS (B = 16 mm, C = 22.1 kN), grease; no statics, no load in the data file.
constexpr Bearing kB01{.type = BearingType::DeepGrooveBall, .d_mm = 45.0, .D_mm = 75.0, .C0_kN = 14.6, .f0 = 1.1,
                       .f1 = 0.0007, .lubricant = &kGrease};
constexpr Bearing kB02{.type = BearingType::DeepGrooveBall, .d_mm = 45.0, .D_mm = 75.0, .C0_kN = 14.6, .f0 = 1.1,
                       .f1 = 0.0007, .lubricant = &kGrease};
// Input: cylindrical roller NU206 (B = 16 mm, C = 46 kN), floating; deep groove ball 6308 (B = 23 mm, C = 45.5 kN),
// locating.
constexpr Bearing kB11{.type = BearingType::CylindricalRoller, .d_mm = 30.0, .D_mm = 62.0, .C0_kN = 37.5, .f0 = 2.0,
                       .f1 = 0.0003, .x_mm = 10.0};
constexpr Bearing kB12{.type = BearingType::DeepGrooveBall, .d_mm = 40.0, .D_mm = 90.0, .C0_kN = 25.0, .f0 = 2.3,
                       .f1 = 0.0009, .x_mm = 75.0};
// Intermediate: tapered roller 32011-X pair (B = 23 mm, C = 96 kN), face to face.
constexpr Bearing kB21{.type = BearingType::TaperedRoller, .d_mm = 55.0, .D_mm = 90.0, .C0_kN = 118.0, .f0 = 4.5,
                       .f1 = 0.0004, .Y = 1.48, .x_mm = 10.0};
constexpr Bearing kB22{.type = BearingType::TaperedRoller, .d_mm = 55.0, .D_mm = 90.0, .C0_kN = 118.0, .f0 = 4.5,
                       .f1 = 0.0004, .Y = 1.48, .x_mm = 135.0};
// Output (differential cage): tapered roller 32011-X pair, face to face.
constexpr Bearing kB31{.type = BearingType::TaperedRoller, .d_mm = 55.0, .D_mm = 90.0, .C0_kN = 118.0, .f0 = 4.5,
                       .f1 = 0.0004, .Y = 1.48, .x_mm = 55.0};
constexpr Bearing kB32{.type = BearingType::TaperedRoller, .d_mm = 55.0, .D_mm = 90.0, .C0_kN = 118.0, .f0 = 4.5,
                       .f1 = 0.0004, .Y = 1.48, .x_mm = 165.0};
// Drive shaft: deep groove ball 6008-2RS-C4 (B = 15 mm, C = 17.8 kN), grease; no load on the bench,
// speed-dependent loss only.
constexpr Bearing kB33{.type = BearingType::DeepGrooveBall, .d_mm = 40.0, .D_mm = 68.0, .C0_kN = 11.5, .f0 = 1.1,
                       .f1 = 0.0007, .lubricant = &kGrease};
// Fixed loads of the bearings on shafts without statics (rotor, drive shaft) [N].
constexpr double kUnloadedRadial_N = 0.0, kUnloadedAxial_N = 0.0;

// --- Shaft seals (radial lip seals, ISO/TR 14179-2, physics.md 8) ---------------------------------------
constexpr double kSealLossConstant_W_per_mm2_rpm = 7.69e-6;  // c_P of P = c_P d^2 n (physics.md 8)
constexpr double kS01_d_mm = 38.0, kS02_d_mm = 34.0;  // input shaft
constexpr double kS31_d_mm = 40.0, kS32_d_mm = 40.0;  // output shaft

// --- Churning (only the stage-2 wheel dips; Changenet correlations, physics.md 6.2) ----------------------
// ASSUMED: the immersion depth of the stage-2 wheel is not published; 20 mm (about three tooth heights, 9 % of
// the tip radius) is typical of splash-lubricated EV gearboxes.
constexpr double kImmersionDepth_mm = 20.0;
constexpr double kOilVolume_l = 1.2;

// --- Derived gear quantities -------------------------------------------------------------------------------
// Reference pitch radius r = z m_n / (2 cos beta) [m].
double pitch_radius_m(const Gear& g) { return 0.5 * g.z * g.m_n_mm * mm / std::cos(g.beta_deg * deg); }
// Solid disc at the reference pitch radius: J = pi rho b r^4 / 2.
double disc_inertia_kg_m2(const Gear& g) {
  return 0.5 * std::numbers::pi * kSteelDensity_kg_m3 * g.b_mm * mm * std::pow(pitch_radius_m(g), 4);
}
double stage_ratio(const Gear& pinion, const Gear& wheel) { return static_cast<double>(wheel.z) / pinion.z; }

}  // namespace

// ======================================= Model =======================================

gearbox::GearboxParts build_erad2450_gearbox(System& scope) {
  gearbox::GearboxParts parts;
  parts.ratio = stage_ratio(kStage1Pinion, kStage1Wheel) * stage_ratio(kStage2Pinion, kStage2Wheel);  // 8.894815

  // Every loss leaves through its heat port into one oil heat node (the first heat port names it; the bench fixes
  // its temperature, a thermal model attaches the oil's capacity), is one column of the loss breakdown, and its
  // loss_scale is the calibration factor of its loss class.
  auto join_oil = [&](const ThermalPort& heat_port) {
    if (!parts.oil.valid()) parts.oil = heat_port;
    else scope.connect(heat_port, parts.oil);
  };
  auto to_oil = [&](const Component& c, const ThermalPort& heat_port, const std::string& column, const std::string& loss_class) {
    join_oil(heat_port);
    parts.losses.push_back({column, loss_class, heat_port});
    parts.class_factor_params[loss_class].push_back(c.name() + ".loss_scale");
  };

  // --- Shafts: one rigid body each, carrying its gears; the couplings join shafts rigidly.
  auto& rotor = scope.add<Inertia>("shaft_rotor", kShaftInertiaFloor_kg_m2, 0.0);
  auto& input = scope.add<Inertia>("shaft_input", kShaftInertiaFloor_kg_m2 + disc_inertia_kg_m2(kStage1Pinion), 0.0);
  auto& intermediate = scope.add<Inertia>(
      "shaft_intermediate", kShaftInertiaFloor_kg_m2 + disc_inertia_kg_m2(kStage1Wheel) + disc_inertia_kg_m2(kStage2Pinion), 0.0);
  auto& output = scope.add<Inertia>("shaft_output", kShaftInertiaFloor_kg_m2 + disc_inertia_kg_m2(kStage2Wheel), 0.0);
  auto& drive = scope.add<Inertia>("shaft_drive", kShaftInertiaFloor_kg_m2, 0.0);
  scope.connect(input.flange_b, rotor.flange_a);    // involute spline: same speed
  scope.connect(output.flange_b, drive.flange_a);   // locked differential on the bench
  parts.input = input.flange_a;
  parts.output = output.flange_b;

  // --- Gear stages: pinion on flange_a, wheel on flange_b.
  auto gear_stage = [&](const std::string& name, const Gear& pinion, const Gear& wheel, const Stage& st,
                        Inertia& pinion_shaft, Inertia& wheel_shaft) -> GearPair& {
    const gear::HelicalGearPairSpec geometry{.z1 = pinion.z, .z2 = wheel.z, .m_n_mm = pinion.m_n_mm,
                                             .alpha_n_deg = pinion.alpha_n_deg, .beta_deg = pinion.beta_deg,
                                             .b1_mm = pinion.b_mm, .b2_mm = wheel.b_mm, .d_a1_mm = pinion.d_a_mm,
                                             .d_a2_mm = wheel.d_a_mm, .a_mm = st.centre_distance_mm,
                                             .pinion_hand = pinion.hand};
    GearPairOptions options;
    options.H_V_form = kHvForm;
    options.lubricant = kOil;
    options.niemann.K_A = st.K_A;
    options.niemann.X_L = st.X_L;
    options.niemann.R_a_m = st.R_a_um * 1e-6;
    auto& pair = scope.add<GearPair>(name, geometry, MeshLossMethod::Niemann, options);
    scope.connect(pinion_shaft.flange_b, pair.flange_a);
    scope.connect(pair.flange_b, wheel_shaft.flange_b);
    to_oil(pair, pair.heat_port, "loss_mesh_" + name + "_W", "mesh");
    return pair;
  };
  GearPair& stage1 = gear_stage("stage1", kStage1Pinion, kStage1Wheel, kStage1, input, intermediate);
  GearPair& stage2 = gear_stage("stage2", kStage2Pinion, kStage2Wheel, kStage2, intermediate, output);

  // --- Bearings: a loss on their shaft; the outer ring sits on the housing.
  auto bearing = [&](const std::string& name, const Bearing& b, Inertia& shaft) -> BearingSchaeffler& {
    BearingSchaefflerSpec spec;
    spec.d_bore_m = b.d_mm * mm;
    spec.D_outer_m = b.D_mm * mm;
    spec.C0_N = b.C0_kN * 1e3;
    spec.f0 = b.f0;
    spec.f1 = b.f1;
    if (b.type == BearingType::TaperedRoller) spec.Y = b.Y;
    auto& br = scope.add<BearingSchaeffler>(name, b.type, spec, *b.lubricant);
    scope.connect(shaft.flange_b, br.flange);
    to_oil(br, br.heat_port, "loss_bearing_" + name + "_W", "bearings");
    parts.housing_probes.push_back(br.housing_port);
    return br;
  };
  auto& b01 = bearing("B01", kB01, rotor);
  auto& b02 = bearing("B02", kB02, rotor);
  auto& b11 = bearing("B11", kB11, input);
  auto& b12 = bearing("B12", kB12, input);
  auto& b21 = bearing("B21", kB21, intermediate);
  auto& b22 = bearing("B22", kB22, intermediate);
  auto& b31 = bearing("B31", kB31, output);
  auto& b32 = bearing("B32", kB32, output);
  auto& b33 = bearing("B33", kB33, drive);

  // --- Shaft statics: the bearing loads from the mesh forces. Each shaft in its own frame: +x along its positive
  // rotation (`turn` = kWithInput: the housing's axial axis; kAgainstInput: mirrored, which also mirrors the
  // transverse plane, so the mesh angles change sign), bearing A at x = 0 and bearing B at x > 0.
  struct Mesh {  // one meshing gear as its shaft sees it
    double x_mm;           // axial position in the housing
    double r_w_m;          // working pitch radius (moment arm of the axial force)
    double direction_rad;  // direction of the mesh point from the gear's axis in the housing
    SignalOutput Ft, Fr, Fa;
  };
  auto on_pinion = [](const Gear& g, const GearPair& pair, const Stage& st) {
    return Mesh{g.x_mm, 0.5 * pair.geometry().d_w1, st.direction_deg * deg, pair.F_t1, pair.F_r1, pair.F_a1};
  };
  auto on_wheel = [](const Gear& g, const GearPair& pair, const Stage& st) {  // mesh point opposite the pinion's
    return Mesh{g.x_mm, 0.5 * pair.geometry().d_w2, st.direction_deg * deg + std::numbers::pi, pair.F_t2, pair.F_r2, pair.F_a2};
  };
  auto shaft_statics = [&](const std::string& shaft, int turn, BearingSchaeffler& a, double x_a_mm, BearingSchaeffler& b,
                           double x_b_mm, AxialSupport axial, const std::vector<Mesh>& meshes) {
    const double xa = turn * x_a_mm, xb = turn * x_b_mm;
    if (!(xb > xa)) throw ModelError(fmt::format("statics of shaft '{}': bearing A must come before bearing B in the shaft's frame", shaft));
    ShaftStaticsSpec spec;
    spec.gears.clear();
    spec.bearing_b_x_m = (xb - xa) * mm;
    spec.axial = axial;
    for (const Mesh& m : meshes)
      // tangential_sign -1: GearPair's F_t opposes the gear's rotation; ShaftStatics takes +r F_t as the torque.
      spec.gears.push_back({.x_m = (turn * m.x_mm - xa) * mm, .r_w_m = m.r_w_m, .mesh_angle_rad = turn * m.direction_rad,
                            .tangential_sign = -1.0});
    auto& statics = scope.add<ShaftStatics>("statics_" + shaft, spec);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      scope.connect(meshes[i].Ft, statics.gear[i].Ft);
      scope.connect(meshes[i].Fr, statics.gear[i].Fr);
      scope.connect(meshes[i].Fa, statics.gear[i].Fa);
    }
    scope.connect(statics.bearing_a, a.load);
    scope.connect(statics.bearing_b, b.load);
  };
  // Input shaft: A = B11 (floating NU206), B = B12 (the deep groove ball bearing locates).
  shaft_statics("input", kWithInput, b11, kB11.x_mm, b12, kB12.x_mm, AxialSupport::LocatingB,
                {on_pinion(kStage1Pinion, stage1, kStage1)});
  // Intermediate shaft: it turns against the input, so in its frame B22 (x = 135 mm) comes first: A = B22,
  // B = B21. Face-to-face tapered pair: each takes the axial force that pushes the shaft into it.
  shaft_statics("intermediate", kAgainstInput, b22, kB22.x_mm, b21, kB21.x_mm, AxialSupport::TaperedX,
                {on_wheel(kStage1Wheel, stage1, kStage1), on_pinion(kStage2Pinion, stage2, kStage2)});
  // Output shaft (differential cage): A = B31, B = B32, face-to-face tapered pair.
  shaft_statics("output", kWithInput, b31, kB31.x_mm, b32, kB32.x_mm, AxialSupport::TaperedX,
                {on_wheel(kStage2Wheel, stage2, kStage2)});

  // Bearings on shafts without statics (rotor, drive shaft): fixed loads.
  auto fixed_load = [&](const std::string& name, BearingSchaeffler& b, double radial_N, double axial_N) {
    auto& Fr = scope.add<Constant>(name + "_radial_load", radial_N, "N");
    auto& Fa = scope.add<Constant>(name + "_axial_load", axial_N, "N");
    scope.connect(Fr.y, b.load.radial);
    scope.connect(Fa.y, b.load.axial);
  };
  fixed_load("B01", b01, kUnloadedRadial_N, kUnloadedAxial_N);
  fixed_load("B02", b02, kUnloadedRadial_N, kUnloadedAxial_N);
  fixed_load("B33", b33, kUnloadedRadial_N, kUnloadedAxial_N);

  // --- Shaft seals (lip seals: contact, calibrated with the class "seals").
  auto seal = [&](const std::string& name, double d_mm, Inertia& shaft) {
    auto& s = scope.add<SealIsoTr14179>(name, d_mm * mm, SealContact::ContactLip, kSealLossConstant_W_per_mm2_rpm);
    scope.connect(shaft.flange_b, s.flange);
    to_oil(s, s.heat_port, "loss_seal_" + name + "_W", "seals");
  };
  seal("S01", kS01_d_mm, input);
  seal("S02", kS02_d_mm, input);
  seal("S31", kS31_d_mm, output);
  seal("S32", kS32_d_mm, output);

  // --- Churning of the stage-2 wheel, immersed to a given depth.
  ChurningChangenetSpec churning_spec;
  churning_spec.tip_radius_m = 0.5 * kStage2Wheel.d_a_mm * mm;
  churning_spec.pitch_radius_m = pitch_radius_m(kStage2Wheel);
  churning_spec.tooth_height_m = 0.5 * (kStage2Wheel.d_a_mm - kStage2Wheel.d_f_mm) * mm;
  churning_spec.face_width_m = kStage2Wheel.b_mm * mm;
  churning_spec.tooth_height_ref_m = 2.25 * kStage2Wheel.m_n_mm * mm;  // h_t0: full-depth tooth 2.25 m_n
  churning_spec.teeth = kStage2Wheel.z;
  churning_spec.pressure_angle_rad = kStage2Wheel.alpha_n_deg * deg;
  churning_spec.immersion = ImmersionSpec::given(kImmersionDepth_mm * mm, kOilVolume_l * 1e-3);
  churning_spec.oil = kOil;
  auto& churning = scope.add<ChurningChangenet>("churning", churning_spec);
  scope.connect(output.flange_b, churning.flange);
  to_oil(churning, churning.heat_port, "loss_churning_W", "churning");

  // --- Candidate effects of the diagnosis catalogue that no loss component carries: windage, pumping and a
  // constant drag at the input, a torque-flange offset at the output. All off (beta = 0, the nominal model: they
  // add nothing); they keep their breakdown columns (class "effects", no loss_scale) like the data-file model.
  // To switch one on, set "<gearbox>.effects_input.effect.windage_w3" etc. in the model's parameters.
  auto& effects_input = scope.add<SpinLossEffects>("effects_input", SpinLossEffects::Site::Input, kOil);
  scope.connect(input.flange_b, effects_input.flange);
  join_oil(effects_input.heat_port);
  auto& effects_output = scope.add<SpinLossEffects>("effects_output", SpinLossEffects::Site::Output, kOil);
  scope.connect(output.flange_b, effects_output.flange);
  join_oil(effects_output.heat_port);
  parts.losses.push_back({"loss_effects_W", "effects", effects_input.heat_port});
  parts.losses.push_back({"loss_effects_output_W", "effects", effects_output.heat_port});

  return parts;
}

}  // namespace edrive::models

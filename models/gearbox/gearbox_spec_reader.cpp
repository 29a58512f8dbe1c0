// read_gearbox_spec: a gearbox data file, section by section, into a GearboxSpec (docs/gearbox-template.md).
// Each field is checked on its own as it is read, each word of the vocabulary becomes its enum here, and the
// physical consistency of the whole is checked last (gearbox_consistency.h).
#include <set>

#include <fmt/format.h>

#include "lib/error.h"
#include "models/gearbox/gearbox_consistency.h"
#include "models/gearbox/gearbox_spec.h"
#include "models/gearbox/json_reader.h"

namespace edrive::gearbox {

namespace {

LubricantSpec read_lubricant(const json::Node& n, const std::string& id) {
  LubricantSpec s;
  s.name = n.string_or("name", id);
  s.grease = n.boolean_or("grease", false);
  s.nu40_mm2_s = n.number("nu40_mm2_s", 2.0, 1e5);
  s.nu100_mm2_s = n.number("nu100_mm2_s", 1.5, 1e4);
  if (!(s.nu40_mm2_s > s.nu100_mm2_s)) n.fail("nu100_mm2_s", fmt::format("must be below nu40_mm2_s = {} (got {})", s.nu40_mm2_s, s.nu100_mm2_s));
  s.rho15_kg_m3 = n.number("rho15_kg_m3", 500.0, 2000.0);
  s.a_rho_per_K = n.number_or("a_rho_per_K", 6.5e-4, 0.0, 2e-3);
  s.walther_c = n.number_or("walther_c", 0.7, 0.5, 1.0);
  s.alpha_p_per_Pa = n.number_or("alpha_p_per_Pa", 2.4e-8, 0.0, 1e-6);
  return s;
}

// The fields of the other immersion model would be silently ignored: they are refused.
void read_immersion(const json::Node& n, ChurningSpec& c) {
  if (c.immersion == ImmersionModel::Given) {
    c.depth_mm = n.number("depth_mm", 0.0, 1000.0, true);
    for (const auto* key : {"sump_length_mm", "sump_width_mm", "sump_floor_below_axis_mm"})
      n.reject_if_present(key, "only used with \"immersion\": \"rectangular_sump\"");
  } else {
    n.reject_if_present("depth_mm", "only used with \"immersion\": \"given\"");
    c.sump_length_mm = n.number("sump_length_mm", 0.0, 1e4, true);
    c.sump_width_mm = n.number("sump_width_mm", 0.0, 1e4, true);
    c.sump_floor_below_axis_mm = n.number("sump_floor_below_axis_mm", 0.0, 1e4, true);
  }
}

ThermalSpec read_thermal(const json::Node& n) {
  ThermalSpec t;
  const json::Node steel = n.child("steel"), housing = n.child("housing"), oil = n.child("oil");
  t.steel_mass_kg = steel.number("mass_kg", 0.0, 1e5, true);
  t.steel_cp_J_per_kgK = steel.number_or("c_p_J_per_kgK", 460.0, 0.0, 1e5, true);
  t.steel_area_m2 = steel.number("area_m2", 0.0, 1e3, true);
  t.steel_to_oil_W_per_m2K = steel.number("alpha_to_oil_W_per_m2K", 0.0, 1e5, true);
  t.housing_mass_kg = housing.number("mass_kg", 0.0, 1e5, true);
  t.housing_cp_J_per_kgK = housing.number_or("c_p_J_per_kgK", 896.0, 0.0, 1e5, true);
  t.housing_area_m2 = housing.number("area_m2", 0.0, 1e3, true);
  t.housing_to_ambient_W_per_m2K = housing.number("alpha_to_ambient_W_per_m2K", 0.0, 1e5, true);
  t.housing_emissivity = housing.number_or("emissivity", 0.0, 0.0, 1.0);
  t.oil_volume_l = oil.number("volume_l", 0.0, 1e3, true);
  t.oil_fill_temp_C = oil.number_or("fill_temp_C", 15.0, -40.0, 150.0);
  t.oil_cp_J_per_kgK = oil.number_or("c_p_J_per_kgK", 1991.0, 0.0, 1e5, true);
  t.oil_area_m2 = oil.number("area_to_housing_m2", 0.0, 1e3, true);
  t.oil_to_housing_W_per_m2K = oil.number("alpha_to_housing_W_per_m2K", 0.0, 1e5, true);
  t.losses_into = n.word_or("losses_into", kLossHeatNodeWords, LossHeatNode::Steel);
  t.comment = n.string_or("comment", "");
  return t;
}

RatingSpec read_rating(const json::Node& n) {
  RatingSpec r;
  auto limit = [&](const char* key, double hi) -> std::optional<double> {
    if (!n.has(key)) return std::nullopt;
    return n.number(key, 0.0, hi, true);
  };
  r.max_input_torque_Nm = limit("max_input_torque_Nm", 1e6);
  r.max_output_torque_Nm = limit("max_output_torque_Nm", 1e7);
  r.max_input_speed_rpm = limit("max_input_speed_rpm", 1e6);
  r.max_output_speed_rpm = limit("max_output_speed_rpm", 1e6);
  if (n.has("oil_temp_C")) r.oil_temp_C = n.interval("oil_temp_C", -60.0, 250.0);
  r.comment = n.string_or("comment", "");
  if (!r.max_input_torque_Nm && !r.max_output_torque_Nm && !r.max_input_speed_rpm && !r.max_output_speed_rpm && !r.oil_temp_C)
    n.fail("", "a rating needs at least one limit (max_input_torque_Nm, max_output_torque_Nm, max_input_speed_rpm, max_output_speed_rpm, oil_temp_C)");
  return r;
}

// Reads the sections in a fixed order (a file with several problems always reports the same first one) and
// keeps the ids read so far, so that a later section's references to shafts, gears and bearings are checked.
class GearboxSpecReader {
 public:
  GearboxSpecReader(const nlohmann::json& doc, const std::string& path) : root_(doc, path, "") { g_.source = path; }

  GearboxSpec read() {
    g_.name = root_.string("name");
    g_.description = root_.string_or("description", "");
    read_lubricants();
    read_shafts();
    for (const auto& n : root_.array("gears")) g_.gears.push_back(read_gear(n));
    for (const auto& n : root_.array("stages")) g_.stages.push_back(read_stage(n));
    for (const auto& n : root_.array("bearings")) g_.bearings.push_back(read_bearing(n));
    for (const auto& n : root_.optional_array("seals")) g_.seals.push_back(read_seal(n));
    for (const auto& n : root_.optional_array("supports")) g_.supports.push_back(read_support(n));
    if (root_.has("churning")) g_.churning = read_churning(root_.child("churning"));
    if (root_.has("thermal")) g_.thermal = read_thermal(root_.child("thermal"));
    read_effects();
    if (root_.has("rating")) g_.rating = read_rating(root_.child("rating"));
    for (const auto& n : root_.optional_array("assumptions")) g_.assumptions.push_back({n.string("field"), n.string("comment")});
    root_.check_known_keys();  // after every reader above has asked for its keys
    (void)g_.overall_ratio();  // validates the kinematic chain
    check_consistency(g_);
    return g_;
  }

 private:
  void read_lubricants() {
    const json::Node lubs = root_.child("lubricants");
    for (const auto& id : lubs.keys()) g_.lubricants.emplace(id, read_lubricant(lubs.child(id), id));
    if (g_.lubricants.empty()) lubs.fail("", "at least one lubricant is needed");
    g_.oil = lubricant_ref(root_, "oil");
  }

  void read_shafts() {
    for (const auto& n : root_.array("shafts")) {
      ShaftSpec s{n.string("id"), n.string_or("comment", "")};
      claim_id(n, s.id);
      shaft_ids_.insert(s.id);
      g_.shafts.push_back(s);
    }
    for (const auto& n : root_.optional_array("couplings"))
      g_.couplings.push_back({shaft_ref(n, "a"), shaft_ref(n, "b"), n.string_or("comment", "")});
    g_.input_shaft = shaft_ref(root_, "input_shaft");
    g_.output_shaft = shaft_ref(root_, "output_shaft");
  }

  GearSpec read_gear(const json::Node& n) {
    GearSpec s;
    s.id = n.string("id");
    claim_id(n, s.id);
    gear_ids_.insert(s.id);
    s.shaft = shaft_ref(n, "shaft");
    s.z = n.integer("z", 5, 1000);
    s.m_n_mm = n.number("m_n_mm", 0.0, 100.0, true);
    s.alpha_n_deg = n.number("alpha_n_deg", 10.0, 35.0);
    s.beta_deg = n.number("beta_deg", 0.0, 45.0);
    // A spur gear has no hand; a helical gear must say which.
    s.hand = s.beta_deg > 0.0 ? n.word("hand", kGearHandWords) : n.word_or("hand", kGearHandWords, gear::GearHand::Right);
    s.b_mm = n.number("b_mm", 0.0, 1000.0, true);
    s.d_a_mm = n.number("d_a_mm", 0.0, 5000.0, true);
    s.d_f_mm = n.number_or("d_f_mm", 0.0, 0.0, 5000.0);
    s.x_mm = n.number_or("x_mm", 0.0);
    s.comment = n.string_or("comment", "");
    return s;
  }

  StageSpec read_stage(const json::Node& n) {
    StageSpec s;
    s.id = n.string("id");
    claim_id(n, s.id);
    s.pinion = gear_ref(n, "pinion");
    s.wheel = gear_ref(n, "wheel");
    s.centre_distance_mm = n.number("centre_distance_mm", 0.0, 10000.0, true);
    s.method = n.word_or("method", kMeshLossMethodWords, MeshLossMethod::Niemann);
    s.hv_form = n.word_or("hv_form", kGearLossFactorFormWords, gear::GearLossFactorForm::RigidSharing);
    s.R_a_um = n.number_or("R_a_um", 0.5, 0.0, 10.0, true);
    s.X_L = n.number_or("X_L", 1.0, 0.0, 3.0, true);
    s.K_A = n.number_or("K_A", 1.0, 1.0, 3.0);
    s.direction_deg = n.number_or("direction_deg", 0.0, -360.0, 360.0);
    s.comment = n.string_or("comment", "");
    check_mating_gears(n, g_.gear(s.pinion), g_.gear(s.wheel));
    return s;
  }

  // The two gears of a stage must be able to mesh at all (the geometry is checked in check_consistency).
  static void check_mating_gears(const json::Node& n, const GearSpec& p, const GearSpec& w) {
    if (p.z > w.z) n.fail("pinion", fmt::format("the pinion '{}' has more teeth ({}) than the wheel '{}' ({})", p.id, p.z, w.id, w.z));
    if (p.m_n_mm != w.m_n_mm) n.fail("wheel", fmt::format("module {} mm differs from the pinion's {} mm", w.m_n_mm, p.m_n_mm));
    if (p.beta_deg != w.beta_deg) n.fail("wheel", fmt::format("helix angle {} deg differs from the pinion's {} deg", w.beta_deg, p.beta_deg));
    if (p.beta_deg > 0.0 && p.hand == w.hand) n.fail("wheel", "an external helical pair needs opposite hands");
    if (p.shaft == w.shaft) n.fail("wheel", "pinion and wheel are on the same shaft");
  }

  BearingSpec read_bearing(const json::Node& n) {
    BearingSpec s;
    s.id = n.string("id");
    claim_id(n, s.id);
    bearing_ids_.insert(s.id);
    s.shaft = shaft_ref(n, "shaft");
    s.type = n.word("type", kBearingTypeWords);
    s.d_mm = n.number("d_mm", 0.0, 2000.0, true);
    s.D_mm = n.number("D_mm", s.d_mm, 3000.0, true);
    s.B_mm = n.number_or("B_mm", 0.0, 0.0, 1000.0);
    s.C0_kN = n.number("C0_kN", 0.0, 1e5, true);
    s.C_kN = n.number_or("C_kN", 0.0, 0.0, 1e5);
    s.lubricant = lubricant_ref(n, "lubricant");
    s.f0 = n.number("f0", 0.0, 50.0, true);
    s.f1 = n.number("f1", 0.0, 0.1);
    // Y enters only the tapered roller bearing's load rule, which needs it.
    s.Y = s.type == BearingType::TaperedRoller ? n.number("Y", 0.0, 10.0, true) : n.number_or("Y", 0.0, 0.0, 10.0);
    if (n.has("x_mm")) s.x_mm = n.number("x_mm");
    s.radial_load_N = n.number_or("radial_load_N", 0.0, 0.0, 1e7);
    s.axial_load_N = n.number_or("axial_load_N", 0.0, 0.0, 1e7);
    s.comment = n.string_or("comment", "");
    return s;
  }

  SealSpec read_seal(const json::Node& n) {
    SealSpec s;
    s.id = n.string("id");
    claim_id(n, s.id);
    s.shaft = shaft_ref(n, "shaft");
    s.d_mm = n.number("d_mm", 0.0, 2000.0, true);
    s.contactless = n.boolean_or("contactless", false);
    s.c_W_per_mm2_rpm = n.number_or("c_W_per_mm2_rpm", 7.69e-6, 0.0, 1e-3);
    s.comment = n.string_or("comment", "");
    return s;
  }

  ShaftSupportSpec read_support(const json::Node& n) const {
    ShaftSupportSpec s;
    s.shaft = shaft_ref(n, "shaft");
    s.bearing_a = n.string("bearing_a");
    s.bearing_b = n.string("bearing_b");
    for (const auto& key : {"bearing_a", "bearing_b"}) check_support_bearing(n, key, s.shaft);
    s.axial = n.word_or("axial", kAxialSupportWords, AxialSupport::LocatingA);
    s.comment = n.string_or("comment", "");
    return s;
  }

  // A support names two bearings of its own shaft whose axial positions the statics can use.
  void check_support_bearing(const json::Node& n, const std::string& key, const std::string& shaft) const {
    const std::string b = n.string(key);
    if (bearing_ids_.count(b) == 0) n.fail(key, fmt::format("unknown bearing '{}'", b));
    for (const auto& bs : g_.bearings) {
      if (bs.id != b) continue;
      if (bs.shaft != shaft) n.fail(key, fmt::format("bearing '{}' is on shaft '{}', not '{}'", b, bs.shaft, shaft));
      if (!bs.x_mm) n.fail(key, fmt::format("bearing '{}' needs an axial position x_mm for the shaft statics", b));
    }
  }

  ChurningSpec read_churning(const json::Node& n) const {
    ChurningSpec c;
    c.gear = gear_ref(n, "gear");
    c.method = n.word_or("method", kChurningLawWords, ChurningLaw::Changenet);
    c.immersion = n.word_or("immersion", kImmersionModelWords, ImmersionModel::Given);
    c.oil_volume_l = n.number("oil_volume_l", 0.0, 1000.0, true);
    read_immersion(n, c);
    c.housing_side_area_m2 = n.number_or("housing_side_area_m2", 0.06, 0.0, 100.0, true);
    c.housing_circumference_m = n.number_or("housing_circumference_m", 1.0, 0.0, 100.0, true);
    c.comment = n.string_or("comment", "");
    return c;
  }

  void read_effects() {
    if (!root_.has("effects")) return;
    const json::Node fx = root_.child("effects");
    for (const auto& id : fx.keys()) g_.effects[id] = fx.number(id, -100.0, 100.0);
  }

  // Shafts, gears, stages, bearings and seals share one name space (their ids name the model's components).
  void claim_id(const json::Node& n, const std::string& id) {
    if (id.empty()) n.fail("id", "must not be empty");
    if (!ids_.insert(id).second) n.fail("id", fmt::format("'{}' is used twice", id));
  }
  std::string shaft_ref(const json::Node& n, const std::string& key) const {
    const std::string s = n.string(key);
    if (shaft_ids_.count(s) == 0) n.fail(key, fmt::format("unknown shaft '{}'", s));
    return s;
  }
  std::string gear_ref(const json::Node& n, const std::string& key) const {
    const std::string s = n.string(key);
    if (gear_ids_.count(s) == 0) n.fail(key, fmt::format("unknown gear '{}'", s));
    return s;
  }
  std::string lubricant_ref(const json::Node& n, const std::string& key) const {
    const std::string s = n.string(key);
    if (g_.lubricants.count(s) == 0) n.fail(key, fmt::format("unknown lubricant '{}'", s));
    return s;
  }

  json::Node root_;
  GearboxSpec g_;
  std::set<std::string> ids_, shaft_ids_, gear_ids_, bearing_ids_;
};

}  // namespace

GearboxSpec read_gearbox_spec(const std::string& path) {
  const nlohmann::json doc = json::parse_file(path);
  if (!doc.is_object()) throw InputError(fmt::format("{}: the top level must be a JSON object", path));
  return GearboxSpecReader(doc, path).read();
}

}  // namespace edrive::gearbox

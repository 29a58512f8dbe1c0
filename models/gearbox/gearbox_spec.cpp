#include "models/gearbox/gearbox_spec.h"

#include <set>

#include <fmt/format.h>

#include "lib/error.h"
#include "models/gearbox/gearbox_consistency.h"
#include "models/gearbox/json_reader.h"

namespace edrive::gearbox {

const GearSpec& GearboxSpec::gear(const std::string& id) const {
  for (const auto& g : gears)
    if (g.id == id) return g;
  throw InputError(fmt::format("{}: no gear '{}'", source, id));
}

double GearboxSpec::overall_ratio() const {
  // Follow the stages from the input shaft to the output shaft (couplings have ratio 1).
  std::map<std::string, std::string> coupled;
  auto canonical = [&](std::string s) {
    for (int k = 0; k < 16; ++k) {
      bool changed = false;
      for (const auto& c : couplings) {
        if (c.b == s) { s = c.a; changed = true; }
      }
      if (!changed) break;
    }
    return s;
  };
  std::string at = canonical(input_shaft);
  double ratio = 1.0;
  for (std::size_t guard = 0; guard <= stages.size(); ++guard) {
    if (at == canonical(output_shaft)) return ratio;
    bool moved = false;
    for (const auto& st : stages) {
      const auto& p = gear(st.pinion);
      const auto& w = gear(st.wheel);
      if (canonical(p.shaft) == at) {
        ratio *= static_cast<double>(w.z) / p.z;
        at = canonical(w.shaft);
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  throw InputError(fmt::format("{}: no chain of stages leads from the input shaft '{}' to the output shaft '{}'", source,
                               input_shaft, output_shaft));
}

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

}  // namespace

GearboxSpec read_gearbox_spec(const std::string& path) {
  const nlohmann::json doc = json::parse_file(path);
  if (!doc.is_object()) throw InputError(fmt::format("{}: the top level must be a JSON object", path));
  const json::Node root(doc, path, "");
  GearboxSpec g;
  g.source = path;
  g.name = root.string("name");
  g.description = root.string_or("description", "");

  const json::Node lubs = root.child("lubricants");
  for (const auto& id : lubs.keys()) g.lubricants.emplace(id, read_lubricant(lubs.child(id), id));
  if (g.lubricants.empty()) lubs.fail("", "at least one lubricant is needed");
  g.oil = root.string("oil");
  if (g.lubricants.count(g.oil) == 0) root.fail("oil", fmt::format("unknown lubricant '{}'", g.oil));

  std::set<std::string> shaft_ids, ids;
  auto unique = [&](const json::Node& n, const std::string& id) {
    if (id.empty()) n.fail("id", "must not be empty");
    if (!ids.insert(id).second) n.fail("id", fmt::format("'{}' is used twice", id));
  };
  for (const auto& n : root.array("shafts")) {
    ShaftSpec s{n.string("id"), n.string_or("comment", "")};
    unique(n, s.id);
    shaft_ids.insert(s.id);
    g.shafts.push_back(s);
  }
  auto shaft_ref = [&](const json::Node& n, const std::string& key) {
    const std::string s = n.string(key);
    if (shaft_ids.count(s) == 0) n.fail(key, fmt::format("unknown shaft '{}'", s));
    return s;
  };
  for (const auto& n : root.optional_array("couplings"))
    g.couplings.push_back({shaft_ref(n, "a"), shaft_ref(n, "b"), n.string_or("comment", "")});
  g.input_shaft = shaft_ref(root, "input_shaft");
  g.output_shaft = shaft_ref(root, "output_shaft");

  std::set<std::string> gear_ids;
  for (const auto& n : root.array("gears")) {
    GearSpec s;
    s.id = n.string("id");
    unique(n, s.id);
    gear_ids.insert(s.id);
    s.shaft = shaft_ref(n, "shaft");
    s.z = n.integer("z", 5, 1000);
    s.m_n_mm = n.number("m_n_mm", 0.0, 100.0, true);
    s.alpha_n_deg = n.number("alpha_n_deg", 10.0, 35.0);
    s.beta_deg = n.number("beta_deg", 0.0, 45.0);
    s.hand = s.beta_deg > 0.0 ? n.one_of("hand", {"right", "left"}) : n.one_of_or("hand", {"right", "left"}, "right");
    s.b_mm = n.number("b_mm", 0.0, 1000.0, true);
    s.d_a_mm = n.number("d_a_mm", 0.0, 5000.0, true);
    s.d_f_mm = n.number_or("d_f_mm", 0.0, 0.0, 5000.0);
    s.x_mm = n.number_or("x_mm", 0.0);
    s.comment = n.string_or("comment", "");
    g.gears.push_back(s);
  }
  auto gear_ref = [&](const json::Node& n, const std::string& key) {
    const std::string s = n.string(key);
    if (gear_ids.count(s) == 0) n.fail(key, fmt::format("unknown gear '{}'", s));
    return s;
  };
  for (const auto& n : root.array("stages")) {
    StageSpec s;
    s.id = n.string("id");
    unique(n, s.id);
    s.pinion = gear_ref(n, "pinion");
    s.wheel = gear_ref(n, "wheel");
    s.centre_distance_mm = n.number("centre_distance_mm", 0.0, 10000.0, true);
    s.method = n.one_of_or("method", {"niemann", "sliding_rolling"}, "niemann");
    s.hv_form = n.one_of_or("hv_form", {"ohlendorf", "rigid_sharing", "uniform"}, "rigid_sharing");
    s.R_a_um = n.number_or("R_a_um", 0.5, 0.0, 10.0, true);
    s.X_L = n.number_or("X_L", 1.0, 0.0, 3.0, true);
    s.K_A = n.number_or("K_A", 1.0, 1.0, 3.0);
    s.direction_deg = n.number_or("direction_deg", 0.0, -360.0, 360.0);
    s.comment = n.string_or("comment", "");
    const auto& p = g.gear(s.pinion);
    const auto& w = g.gear(s.wheel);
    if (p.z > w.z) n.fail("pinion", fmt::format("the pinion '{}' has more teeth ({}) than the wheel '{}' ({})", p.id, p.z, w.id, w.z));
    if (p.m_n_mm != w.m_n_mm) n.fail("wheel", fmt::format("module {} mm differs from the pinion's {} mm", w.m_n_mm, p.m_n_mm));
    if (p.beta_deg != w.beta_deg) n.fail("wheel", fmt::format("helix angle {} deg differs from the pinion's {} deg", w.beta_deg, p.beta_deg));
    if (p.beta_deg > 0.0 && p.hand == w.hand) n.fail("wheel", "an external helical pair needs opposite hands");
    if (p.shaft == w.shaft) n.fail("wheel", "pinion and wheel are on the same shaft");
    g.stages.push_back(s);
  }
  std::set<std::string> bearing_ids;
  for (const auto& n : root.array("bearings")) {
    BearingSpec s;
    s.id = n.string("id");
    unique(n, s.id);
    bearing_ids.insert(s.id);
    s.shaft = shaft_ref(n, "shaft");
    s.type = n.one_of("type", {"deep_groove_ball", "cylindrical_roller", "tapered_roller"});
    s.d_mm = n.number("d_mm", 0.0, 2000.0, true);
    s.D_mm = n.number("D_mm", s.d_mm, 3000.0, true);
    s.B_mm = n.number_or("B_mm", 0.0, 0.0, 1000.0);
    s.C0_kN = n.number("C0_kN", 0.0, 1e5, true);
    s.C_kN = n.number_or("C_kN", 0.0, 0.0, 1e5);
    s.lubricant = n.string("lubricant");
    if (g.lubricants.count(s.lubricant) == 0) n.fail("lubricant", fmt::format("unknown lubricant '{}'", s.lubricant));
    s.f0 = n.number("f0", 0.0, 50.0, true);
    s.f1 = n.number("f1", 0.0, 0.1);
    s.Y = s.type == "tapered_roller" ? n.number("Y", 0.0, 10.0, true) : n.number_or("Y", 0.0, 0.0, 10.0);
    if (n.has("x_mm")) s.x_mm = n.number("x_mm");
    s.radial_load_N = n.number_or("radial_load_N", 0.0, 0.0, 1e7);
    s.axial_load_N = n.number_or("axial_load_N", 0.0, 0.0, 1e7);
    s.comment = n.string_or("comment", "");
    g.bearings.push_back(s);
  }
  for (const auto& n : root.optional_array("seals")) {
    SealSpec s;
    s.id = n.string("id");
    unique(n, s.id);
    s.shaft = shaft_ref(n, "shaft");
    s.d_mm = n.number("d_mm", 0.0, 2000.0, true);
    s.contactless = n.boolean_or("contactless", false);
    s.c_W_per_mm2_rpm = n.number_or("c_W_per_mm2_rpm", 7.69e-6, 0.0, 1e-3);
    s.comment = n.string_or("comment", "");
    g.seals.push_back(s);
  }
  for (const auto& n : root.optional_array("supports")) {
    ShaftSupportSpec s;
    s.shaft = shaft_ref(n, "shaft");
    s.bearing_a = n.string("bearing_a");
    s.bearing_b = n.string("bearing_b");
    for (const auto& key : {"bearing_a", "bearing_b"}) {
      const std::string b = n.string(key);
      if (bearing_ids.count(b) == 0) n.fail(key, fmt::format("unknown bearing '{}'", b));
      for (const auto& bs : g.bearings) {
        if (bs.id != b) continue;
        if (bs.shaft != s.shaft) n.fail(key, fmt::format("bearing '{}' is on shaft '{}', not '{}'", b, bs.shaft, s.shaft));
        if (!bs.x_mm) n.fail(key, fmt::format("bearing '{}' needs an axial position x_mm for the shaft statics", b));
      }
    }
    s.axial = n.one_of_or("axial", {"locating_a", "locating_b", "tapered_x", "tapered_o"}, "locating_a");
    s.comment = n.string_or("comment", "");
    g.supports.push_back(s);
  }
  if (root.has("churning")) {
    const json::Node n = root.child("churning");
    ChurningSpec c;
    c.gear = gear_ref(n, "gear");
    c.method = n.one_of_or("method", {"changenet", "iso_tr14179"}, "changenet");
    c.immersion = n.one_of_or("immersion", {"given", "rectangular_sump"}, "given");
    c.oil_volume_l = n.number("oil_volume_l", 0.0, 1000.0, true);
    // The fields of the other immersion model would be silently ignored: refuse them.
    if (c.immersion == "given") {
      c.depth_mm = n.number("depth_mm", 0.0, 1000.0, true);
      for (const auto* key : {"sump_length_mm", "sump_width_mm", "sump_floor_below_axis_mm"})
        n.reject_if_present(key, "only used with \"immersion\": \"rectangular_sump\"");
    } else {
      n.reject_if_present("depth_mm", "only used with \"immersion\": \"given\"");
      c.sump_length_mm = n.number("sump_length_mm", 0.0, 1e4, true);
      c.sump_width_mm = n.number("sump_width_mm", 0.0, 1e4, true);
      c.sump_floor_below_axis_mm = n.number("sump_floor_below_axis_mm", 0.0, 1e4, true);
    }
    c.housing_side_area_m2 = n.number_or("housing_side_area_m2", 0.06, 0.0, 100.0, true);
    c.housing_circumference_m = n.number_or("housing_circumference_m", 1.0, 0.0, 100.0, true);
    c.comment = n.string_or("comment", "");
    g.churning = c;
  }
  if (root.has("thermal")) {
    const json::Node n = root.child("thermal");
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
    t.losses_into = n.one_of_or("losses_into", {"steel", "oil"}, "steel");
    t.comment = n.string_or("comment", "");
    g.thermal = t;
  }
  if (root.has("effects")) {
    const json::Node fx = root.child("effects");
    for (const auto& id : fx.keys()) g.effects[id] = fx.number(id, -100.0, 100.0);
  }
  if (root.has("rating")) g.rating = read_rating(root.child("rating"));
  for (const auto& n : root.optional_array("assumptions")) g.assumptions.push_back({n.string("field"), n.string("comment")});
  root.check_known_keys();  // after every reader above has asked for its keys
  (void)g.overall_ratio();  // validates the kinematic chain
  check_consistency(g);
  return g;
}

}  // namespace edrive::gearbox

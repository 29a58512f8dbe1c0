#include "models/analysis/measurement_envelope.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive::analysis {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxPitchLineVelocity_m_s = 100.0;

// Speed of every shaft per unit output speed, following the stages and couplings from the output shaft.
std::map<std::string, double> speeds_per_output(const gearbox::GearboxSpec& g) {
  std::map<std::string, double> n{{g.output_shaft, 1.0}};
  for (std::size_t pass = 0; pass <= g.stages.size() + g.couplings.size(); ++pass) {
    for (const auto& c : g.couplings) {
      if (n.count(c.a) && !n.count(c.b)) n[c.b] = n[c.a];
      if (n.count(c.b) && !n.count(c.a)) n[c.a] = n[c.b];
    }
    for (const auto& st : g.stages) {
      const auto &p = g.gear(st.pinion), &w = g.gear(st.wheel);
      if (n.count(w.shaft) && !n.count(p.shaft)) n[p.shaft] = n[w.shaft] * w.z / p.z;
      if (n.count(p.shaft) && !n.count(w.shaft)) n[w.shaft] = n[p.shaft] * p.z / w.z;
    }
  }
  return n;
}

double pitch_radius_m(const gearbox::GearSpec& s) { return 0.5e-3 * s.z * s.m_n_mm / std::cos(s.beta_deg * kPi / 180.0); }

// Transverse mesh force (tangential and radial) per N m of output torque at gear `s`, whose shaft turns at
// `n` times the output speed: the torque there is T_out / n (no losses), F = T / (r cos(alpha_t)).
double force_per_output_torque(const gearbox::GearSpec& s, double n) {
  const double beta = s.beta_deg * kPi / 180.0;
  const double alpha_t = std::atan(std::tan(s.alpha_n_deg * kPi / 180.0) / std::cos(beta));
  return 1.0 / (n * pitch_radius_m(s) * std::cos(alpha_t));
}

const gearbox::BearingSpec* find_bearing(const gearbox::GearboxSpec& g, const std::string& id) {
  for (const auto& b : g.bearings)
    if (b.id == id) return &b;
  return nullptr;
}

// The output torque at which the mesh force on a shaft with one meshing gear reaches the sum of the static
// load ratings of its two support bearings (the smallest over such shafts).
void bearing_capacity_limit(const gearbox::GearboxSpec& g, const std::map<std::string, double>& n, Envelope& e) {
  for (const auto& sup : g.supports) {
    const gearbox::GearSpec* only = nullptr;
    int meshing = 0;
    for (const auto& st : g.stages)
      for (const auto* id : {&st.pinion, &st.wheel})
        if (g.gear(*id).shaft == sup.shaft) { only = &g.gear(*id); ++meshing; }
    const auto *a = find_bearing(g, sup.bearing_a), *b = find_bearing(g, sup.bearing_b);
    if (meshing != 1 || a == nullptr || b == nullptr || n.count(sup.shaft) == 0) continue;
    const double C0_N = 1e3 * (a->C0_kN + b->C0_kN);
    const double limit = C0_N / force_per_output_torque(*only, n.at(sup.shaft));
    if (!e.max_output_torque_Nm || limit < *e.max_output_torque_Nm) {
      e.max_output_torque_Nm = limit;
      e.torque_basis = fmt::format("mesh force of gear '{}' = C0 of bearings '{}' + '{}' = {:g} kN", only->id, a->id, b->id, 1e-3 * C0_N);
    }
  }
}

void pitch_line_limit(const gearbox::GearboxSpec& g, const std::map<std::string, double>& n, Envelope& e) {
  for (const auto& s : g.gears) {
    if (n.count(s.shaft) == 0) continue;
    const double v_per_rpm = n.at(s.shaft) * 2.0 * kPi / 60.0 * pitch_radius_m(s);  // m/s per output rpm
    const double limit = kMaxPitchLineVelocity_m_s / v_per_rpm;
    if (!e.max_output_speed_rpm || limit < *e.max_output_speed_rpm) {
      e.max_output_speed_rpm = limit;
      e.speed_basis = fmt::format("pitch-line velocity {:g} m/s at gear '{}'", kMaxPitchLineVelocity_m_s, s.id);
    }
  }
}

Envelope implied_envelope(const gearbox::GearboxSpec& g) {
  Envelope e;
  const auto n = speeds_per_output(g);
  bearing_capacity_limit(g, n, e);
  pitch_line_limit(g, n, e);
  return e;
}

// The smaller of an output-side and an input-side limit; the input one is referred to the output by `to_output`
// (the overall ratio for torque, its inverse for speed).
void rated_limit(std::optional<double>& limit, std::string& basis, const std::optional<double>& out, const char* out_key,
                 const std::optional<double>& in, const char* in_key, double to_output, double ratio, const char* unit) {
  if (out) {
    limit = *out;
    basis = fmt::format("rating/{} = {:g} {}", out_key, *out, unit);
  }
  if (in && (!limit || *in * to_output < *limit)) {
    limit = *in * to_output;
    basis = fmt::format("rating/{} = {:g} {} referred to the output with the overall ratio {:.4g}", in_key, *in, unit, ratio);
  }
}

Envelope rated_envelope(const gearbox::GearboxSpec& g) {
  const gearbox::RatingSpec& r = *g.rating;
  const double ratio = g.overall_ratio();
  Envelope e;
  e.rated = true;
  rated_limit(e.max_output_torque_Nm, e.torque_basis, r.max_output_torque_Nm, "max_output_torque_Nm", r.max_input_torque_Nm,
              "max_input_torque_Nm", ratio, ratio, "N m");
  rated_limit(e.max_output_speed_rpm, e.speed_basis, r.max_output_speed_rpm, "max_output_speed_rpm", r.max_input_speed_rpm,
              "max_input_speed_rpm", 1.0 / ratio, ratio, "rpm");
  if (r.oil_temp_C) {
    e.oil_temp_C = r.oil_temp_C;
    e.temp_basis = fmt::format("rating/oil_temp_C = [{:g}, {:g}] degC", r.oil_temp_C->first, r.oil_temp_C->second);
  }
  return e;
}

// One kind of row outside the envelope, e.g. "output_torque_Nm above 5568 N m (...)", and the rows that have it.
struct Finding {
  std::string field, limit_text;
  std::vector<int> lines;
};

std::string line_list(const std::vector<int>& lines) {
  std::string s;
  const std::size_t shown = std::min<std::size_t>(lines.size(), 10);
  for (std::size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + std::to_string(lines[i]);
  return lines.size() > shown ? s + ", ..." : s;
}

}  // namespace

Envelope envelope_of(const gearbox::GearboxSpec& g) { return g.rating ? rated_envelope(g) : implied_envelope(g); }

std::vector<EnvelopeFinding> envelope_findings(const MeasuredMap& m, const gearbox::GearboxSpec& g, bool allow_outside_rating) {
  const Envelope e = envelope_of(g);
  std::map<std::string, Finding> found;  // key: field and direction
  auto flag = [&](const MeasuredPoint& p, const std::string& field, double value, const std::string& relation, double limit,
                  const std::string& unit, const std::string& basis) {
    const std::string limit_text = fmt::format("{} {:.6g} {} ({})", relation, limit, unit, basis);
    if (e.rated && !allow_outside_rating)
      throw InputError(fmt::format("{}:{}: {} = {:g} {} is {} the rated {:.6g} {} ({} in {}); pass --allow-outside-rating to use such rows",
                                   m.source, p.line, field, value, unit, relation, limit, unit, basis, g.source));
    Finding& f = found[field + relation];
    f.field = field;
    f.limit_text = limit_text;
    f.lines.push_back(p.line);
  };
  for (const auto& p : m.points) {
    if (e.max_output_torque_Nm && p.op.output_torque_Nm > *e.max_output_torque_Nm)
      flag(p, "output_torque_Nm", p.op.output_torque_Nm, "above", *e.max_output_torque_Nm, "N m", e.torque_basis);
    if (e.max_output_speed_rpm && p.op.output_speed_rpm > *e.max_output_speed_rpm)
      flag(p, "output_speed_rpm", p.op.output_speed_rpm, "above", *e.max_output_speed_rpm, "rpm", e.speed_basis);
    if (e.oil_temp_C && p.op.oil_temp_C < e.oil_temp_C->first)
      flag(p, "oil_temp_C", p.op.oil_temp_C, "below", e.oil_temp_C->first, "degC", e.temp_basis);
    if (e.oil_temp_C && p.op.oil_temp_C > e.oil_temp_C->second)
      flag(p, "oil_temp_C", p.op.oil_temp_C, "above", e.oil_temp_C->second, "degC", e.temp_basis);
  }
  std::vector<EnvelopeFinding> findings;
  for (const auto& [key, f] : found)
    findings.push_back({fmt::format("{}: {} {}", e.rated ? "outside the rating, used because of --allow-outside-rating"
                                                        : fmt::format("beyond the envelope the gearbox data implies (no rating in {})", g.source),
                                    f.field, f.limit_text),
                        f.lines});
  return findings;
}

std::vector<std::string> check_envelope(const MeasuredMap& m, const gearbox::GearboxSpec& g, bool allow_outside_rating) {
  std::vector<std::string> warnings;
  for (const auto& f : envelope_findings(m, g, allow_outside_rating)) {
    // "<file>: 2 row(s) outside the rating, ...: output_torque_Nm above ...; line(s) 3, 5"
    const auto colon = f.message.find(": ");
    warnings.push_back(fmt::format("{}: {} row(s) {}: {}; line(s) {}", m.source, f.lines.size(), f.message.substr(0, colon),
                                   f.message.substr(colon + 2), line_list(f.lines)));
  }
  return warnings;
}

}  // namespace edrive::analysis

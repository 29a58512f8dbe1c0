// Whether the rows of a measured map lie where the gearbox can operate (docs/gearbox-template.md "Rating"):
// inside the rating of the data file, or, without one, inside the envelope its own data implies.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "models/analysis/operating_point.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive::analysis {

// Limits on a measured row, referred to the output flange; `basis` says where each number comes from.
struct Envelope {
  bool rated = false;  // from the rating block (else implied by the data)
  std::optional<double> max_output_torque_Nm, max_output_speed_rpm;
  std::optional<std::pair<double, double>> oil_temp_C;
  std::string torque_basis, speed_basis, temp_basis;
};

// The rating of the data file referred to the output, or, without a rating, the envelope the data implies:
// torque up to the static load rating C0 of the two bearings supporting a shaft with one mesh (sum of both;
// beyond, the rolling contacts deform permanently), speed up to a pitch-line velocity of 100 m/s at the
// fastest mesh (more than twice what splash-lubricated EV gearboxes reach; far outside the loss laws' tests).
Envelope envelope_of(const gearbox::GearboxSpec& g);

// Checks every row. Outside a rating: InputError "<file>:<line>: <field> = <value> ... above the rating <limit>
// (...); pass --allow-outside-rating to use such rows", or, with allow_outside_rating, one warning per distinct
// problem with the number of rows and their lines. Outside an implied envelope: such warnings only.
std::vector<std::string> check_envelope(const MeasuredMap& m, const gearbox::GearboxSpec& g, bool allow_outside_rating);

// The same check, structured: one finding per distinct problem ("outside the rating, used because of
// --allow-outside-rating: output_torque_Nm above 5568.15 N m (...)") with the file lines of its rows.
struct EnvelopeFinding {
  std::string message;
  std::vector<int> lines;
};
std::vector<EnvelopeFinding> envelope_findings(const MeasuredMap& m, const gearbox::GearboxSpec& g, bool allow_outside_rating);

}  // namespace edrive::analysis

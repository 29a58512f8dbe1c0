// How the commands read a measured map: parsed (hard errors: file, line, field), then held against the gearbox's
// rating or the envelope its data implies (docs/gearbox-template.md "Rating").
#pragma once

#include <ostream>
#include <string>

#include "models/analysis/operating_point.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive::cli {

// Throws InputError for a row outside the rating unless allow_outside_rating; prints every remaining problem
// once as "warning: ..." with its number of rows.
analysis::MeasuredMap read_measured_for(const std::string& path, const gearbox::GearboxSpec& spec, bool allow_outside_rating,
                                        std::ostream& os);

// The option text shared by compare, calibrate and diagnose.
inline constexpr const char* kAllowOutsideRatingHelp =
    "use measured rows outside the data file's rating (warned once per problem instead of refused)";

}  // namespace edrive::cli

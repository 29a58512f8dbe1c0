// How the commands read a measured map: parsed (hard errors: file, line, field), then held against the gearbox's
// rating or the envelope its data implies (docs/gearbox-template.md "Rating").
#pragma once

#include <ostream>
#include <string>

#include "lib/warning_log.h"
#include "models/analysis/operating_point.h"
#include "models/gearbox/gearbox_spec.h"

namespace edrive::cli {

// Throws InputError for a row outside the rating unless allow_outside_rating; every remaining problem goes into
// `log`, counted per measured row (shown once at the end of the command with the model's warnings).
analysis::MeasuredMap read_measured_for(const std::string& path, const gearbox::GearboxSpec& spec, bool allow_outside_rating,
                                        WarningLog& log);

// The option text shared by compare, calibrate and diagnose.
inline constexpr const char* kAllowOutsideRatingHelp =
    "use measured rows outside the data file's rating (warned once per problem instead of refused)";

}  // namespace edrive::cli

// Writes a plan in an export format (docs/formats.md section 10), for
// `itplan export`, `itplan plan --export` and Plan.export in Python: CSV
// through export/, GeoJSON and GeoPackage through maps/ (GDAL). Its own
// target (itplan::run_export), so that the pipeline needs no GDAL.
#pragma once

#include <itplan/export/Formats.hpp>
#include <itplan/io/PlanRecord.hpp>
#include <itplan/scenario/Scenario.hpp>

#include <optional>
#include <string>

namespace itplan::run {

// The format asked for, else the one the file's name says; or why not, as a
// sentence about `file`.
struct ExportFormat {
  std::optional<exports::Format> format;
  std::string problem;
};
ExportFormat export_format(const std::string& file, const std::optional<std::string>& format);

// An MCAP export's size unless asked for more (--max-size, max_bytes).
inline constexpr double kDefaultMaxExportBytes = 2e9;

// Writes plan.json's `plan_text` (of `file`, for messages) for `scenario`
// to `out`. Throws io::InputError for a plan that does not fit the
// scenario, OutputError and maps::GeorefError for what cannot be written,
// an MCAP bag estimated larger than `max_bytes` included.
void write_export(const scenario::Scenario& scenario, const std::string& plan_text, const std::string& file,
                  const std::string& out, exports::Format format, double rate,
                  double max_bytes = kDefaultMaxExportBytes);

// The MCAP bag's size at `rate`, in bytes, within about a tenth (poses
// and /tf dominate; the plan's paths and markers are small beside them).
double mcap_size_estimate(const io::PlanRecord& plan, double rate);

}  // namespace itplan::run

#include <itplan/run/Export.hpp>
#include <itplan/schedule/PlanFacts.hpp>

#include <itplan/core/Numbers.hpp>
#include <itplan/export/Csv.hpp>
#include <itplan/export/Mcap.hpp>
#include <itplan/io/OutputFile.hpp>
#include <itplan/io/PlanRecord.hpp>
#include <itplan/io/PlanWriter.hpp>
#include <itplan/maps/PlanGeodata.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace itplan::run {

ExportFormat export_format(const std::string& file, const std::optional<std::string>& format) {
  const auto chosen = format ? exports::format_from_string(*format) : exports::format_of_path(file);
  if (!chosen)
    return {std::nullopt, "'" + file +
                              "': expected a file ending .mcap, .csv, .geojson or .gpkg (or a format: mcap, csv, "
                              "geojson, gpkg)"};
  return {chosen, ""};
}

namespace {

// Poses of every robot at every sample: past this many messages, a lower rate.
constexpr double kMaxMcapMessages = 5e7;
// Bytes of one robot's sample (its PoseStamped and /tf, with their records
// and index entries), as measured: 7.8 MB a robot-hour at 10 Hz.
constexpr double kMcapBytesPerSample = 216.0;

void write_mcap(const scenario::Scenario& scenario, const io::PlanRecord& plan, const std::string& out, double rate,
                double max_bytes) {
  // The poses and /tf at each sample time, and the plans' paths once.
  const double samples = static_cast<double>(schedule::sample_count(plan.horizon, 1.0 / rate)) + 1;
  const double messages = samples * (static_cast<double>(plan.robots.size()) + 1);
  if (!(messages <= kMaxMcapMessages))
    throw OutputError("cannot write '" + out + "': " + core::number_text(rate) + " samples a second over the " +
                      core::number_text(plan.horizon) + " s of the schedule make about " +
                      core::number_text(messages, 3) + " messages, more than 5e+07; give a lower --rate");
  const double bytes = mcap_size_estimate(plan, rate);
  if (!(bytes <= max_bytes))
    throw OutputError("cannot write '" + out + "': at " + core::number_text(rate) + " samples a second the " +
                      std::to_string(plan.robots.size()) + " robots' " + core::number_text(plan.horizon) +
                      " s make about " + core::number_text(bytes / 1e6, 3) + " MB, more than --max-size " +
                      core::number_text(max_bytes / 1e6, 3) + " MB; give a lower --rate or a larger --max-size");
  try {
    io::write_output(out, [&](std::ostream& file) {
      exports::write_plan_mcap(file, scenario, plan, rate, std::string("itplan ") + ITPLAN_VERSION);
    });
  } catch (const OutputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw OutputError("cannot write '" + out + "': " + e.what());
  }
}

}  // namespace

double mcap_size_estimate(const io::PlanRecord& plan, double rate) {
  const double samples = std::floor(plan.horizon * rate) + 2;
  return samples * static_cast<double>(plan.robots.size()) * kMcapBytesPerSample;
}

void write_export(const scenario::Scenario& scenario, const std::string& plan_text, const std::string& file,
                  const std::string& out, exports::Format format, double rate, double max_bytes) {
  const io::PlanRecord plan = io::read_plan_record(scenario, plan_text, file);
  switch (format) {
    case exports::Format::csv:
      io::write_file_atomically(out, exports::trajectories_csv(plan));
      return;
    case exports::Format::geojson:
    case exports::Format::gpkg:
      maps::write_plan_geodata(
          plan, scenario.world.georef, out,
          format == exports::Format::geojson ? maps::GeodataFormat::geojson : maps::GeodataFormat::gpkg);
      return;
    case exports::Format::mcap:
      write_mcap(scenario, plan, out, rate, max_bytes);
      return;
  }
}

}  // namespace itplan::run

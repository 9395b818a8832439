#include <itplan/run/Export.hpp>

#include <itplan/core/Numbers.hpp>
#include <itplan/export/Csv.hpp>
#include <itplan/export/Mcap.hpp>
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

void write_mcap(const scenario::Scenario& scenario, const io::PlanRecord& plan, const std::string& out, double rate) {
  const double messages = (std::floor(plan.horizon * rate) + 2) * (static_cast<double>(plan.robots.size()) + 1);
  if (!(messages <= kMaxMcapMessages))
    throw OutputError("cannot write '" + out + "': " + core::number_text(rate) + " samples a second over the " +
                      core::number_text(plan.horizon) + " s of the schedule make about " +
                      core::number_text(messages, 3) + " messages, more than 5e+07; give a lower --rate");
  const std::string partial = out + ".partial";
  try {
    {
      std::ofstream file(partial, std::ios::binary | std::ios::trunc);
      if (!file) throw OutputError("cannot write '" + out + "': " + std::strerror(errno));
      exports::write_plan_mcap(file, scenario, plan, rate, std::string("itplan ") + ITPLAN_VERSION);
      file.close();
      if (!file) throw OutputError("cannot write '" + out + "': " + std::strerror(errno));
    }
    std::filesystem::rename(partial, out);
  } catch (const std::runtime_error& e) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    if (dynamic_cast<const OutputError*>(&e)) throw;
    throw OutputError("cannot write '" + out + "': " + e.what());
  }
}

}  // namespace

void write_export(const scenario::Scenario& scenario, const std::string& plan_text, const std::string& file,
                  const std::string& out, exports::Format format, double rate) {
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
      write_mcap(scenario, plan, out, rate);
      return;
  }
}

}  // namespace itplan::run

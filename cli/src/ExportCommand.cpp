#include "ExportCommand.hpp"

#include "BadInput.hpp"
#include "ExitStatus.hpp"
#include "OptionChecks.hpp"
#include "Outputs.hpp"
#include "PlanFile.hpp"

#include <itplan/core/Numbers.hpp>
#include <itplan/maps/Georef.hpp>
#include <itplan/run/Export.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace itplan::cli {

void add_export_command(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a plan for other tools: an MCAP bag (ROS 2, Foxglove), CSV trajectories (pandas), GeoJSON or "
      "GeoPackage on the map (QGIS)");
  cmd->add_option("PLAN", options->plan, "plan.json written by 'itplan plan'")->required();
  cmd->add_option("--scenario", options->scenario, "The scenario it is a plan of")->required();
  cmd->add_option("--out", options->out, "File to write: .mcap, .csv, .geojson or .gpkg")->required();
  cmd->add_option("--format", options->format, "mcap, csv, geojson or gpkg (default: from --out's extension)")
      ->check(CLI::IsMember({"csv", "geojson", "gpkg", "mcap"}));
  cmd->add_option("--rate", options->rate, "Poses a second in the MCAP bag (default 10)")
      ->check(number_check(0.001, 1000.0, "samples a second"));
  cmd->add_option("--max-size", options->max_size_mb,
                  "Megabytes an MCAP bag may take, as estimated before writing (default 2000); beyond, a lower "
                  "--rate or a larger --max-size")
      ->check(number_check(1.0, 1e9, "megabytes"));
  cmd->callback([options, &run] { run = [options] { return run_export(*options); }; });
}

int run_export(const ExportOptions& options) {
  const run::ExportFormat chosen = run::export_format(options.out, options.format);
  if (!chosen.format) return refuse_output("--out", chosen.problem);
  const exports::Format format = *chosen.format;
  if (const auto problem = file_problem(options.out, {})) return refuse_output("--out", *problem);
  remove_partials_on_signal({options.out});
  std::optional<io::LoadedScenario> loaded = load_or_report(options.scenario);
  if (!loaded) return kBadInput;
  const std::optional<std::string> plan = read_plan_file(options.plan);
  if (!plan) return kBadInput;
  try {
    run::write_export(loaded->scenario, *plan, options.plan, options.out, format, options.rate,
                      options.max_size_mb * 1e6);
  } catch (const io::InputError& e) {
    return report_bad_input(e, options.plan);
  } catch (const maps::GeorefError& e) {
    std::cerr << options.scenario << ": " << e.what() << '\n';
    return kBadInput;
  }
  std::error_code ec;
  const auto bytes =
      std::filesystem::is_regular_file(options.out, ec) ? std::filesystem::file_size(options.out, ec) : 0;
  std::cout << "wrote " << options.out << " (" << exports::to_string(format);
  if (bytes > 0 && !ec) std::cout << ", " << core::number_text(static_cast<double>(bytes) / 1e6, 3) << " MB";
  std::cout << ")\n";
  return kSolved;
}

}  // namespace itplan::cli

// The itplan command: parses the command line and hands over to a command.
// No planning logic lives here.
#include "BenchCommand.hpp"
#include "ExecuteCommand.hpp"
#include "ExitStatus.hpp"
#include "ExportCommand.hpp"
#include "GeorefCommand.hpp"
#include "ImportMapCommand.hpp"
#include "Logging.hpp"
#include "MethodOptions.hpp"
#include "PlaceCommand.hpp"
#include "PlanCommand.hpp"
#include "RenderCommand.hpp"
#include "ServeCommand.hpp"
#include "SimulateCommand.hpp"
#include "ValidateCommand.hpp"

#include <itplan/Error.hpp>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <functional>
#include <iostream>

int main(int argc, char** argv) {
  using namespace itplan::cli;
  CLI::App app{"itplan: multi-robot planning with hand-offs by Interaction Templates", "itplan"};
  app.set_version_flag("--version", std::string("itplan ") + ITPLAN_VERSION);  // the project's, from CMake
  app.require_subcommand(1);
  // -v and -q also after the command's name (`itplan plan x.yaml --out o -v`);
  // subcommands made after this inherit it.
  app.fallthrough();
  int verbose = 0;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "More log output on standard error (repeat for more)");
  app.add_flag("-q,--quiet", quiet, "Only errors on standard error");

  std::function<int()> run;
  add_validate_command(app, run);
  add_plan_command(app, run);
  add_render_command(app, run);
  add_bench_command(app, run);
  add_place_command(app, run);
  add_import_map_command(app, run);
  add_simulate_command(app, run);
  add_serve_command(app, run);
  add_georef_command(app, run);
  add_export_command(app, run);
  add_execute_command(app, run);
  add_methods_command(app, run);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : kBadInput;
  }
  setup_logging(quiet ? -1 : verbose);
  try {
    return run();
  } catch (const itplan::OutputError& e) {  // an output that cannot be written is the user's to fix
    std::cerr << "itplan: " << e.what() << '\n';
    return kBadInput;
  } catch (const std::exception& e) {
    spdlog::critical("internal error: {}", e.what());
    return kInternalError;
  }
}

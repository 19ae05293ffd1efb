// `export`: the scenario's law as freestanding C99 for a flight computer (mission/c_export.h).
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "app/commands.h"
#include "app/errors.h"
#include "app/output.h"
#include "unthrottled/mission/c_export.h"
#include "unthrottled/scenario/reference_file.h"
#include "unthrottled/scenario/scenario.h"

namespace unthrottled {
namespace {

struct ExportCommandOptions {
  std::string scenario, out, reference;
  bool single = false;
};

void run_export(const ExportCommandOptions& o) {
  const Scenario s = load_planar_scenario(o.scenario, "export");
  std::optional<ReferenceTrajectory> reference;
  if (!o.reference.empty()) reference = load_reference(o.reference, s);
  const FlightSetup setup = export_flight_setup(s, std::move(reference));
  CExport files;
  try {
    files = export_c_law(setup, setup.sampling.rate_hz, s.name,
                         o.single ? CPrecision::kFloat : CPrecision::kDouble);
  } catch (const std::invalid_argument& e) {
    throw CliError(s.file + ": " + e.what());
  }
  make_directories(o.out);
  write_file_atomic(o.out + "/" + kCExportHeader, files.header);
  write_file_atomic(o.out + "/" + kCExportSource, files.source);
  write_file_atomic(o.out + "/main.c", files.example);
  write_file_atomic(o.out + "/README.md", files.readme);
  std::printf("%s law of %s at %g Hz (%s%s) -> %s/{%s,%s,main.c,README.md}\n",
              o.single ? "float" : "double", s.name.c_str(), setup.sampling.rate_hz,
              setup.tracking ? "tracking " : "regulation",
              setup.tracking ? o.reference.c_str() : "", o.out.c_str(), kCExportHeader,
              kCExportSource);
}

const CommandRegistration kExportCommand(75, [](CLI::App& app) {
  auto o = std::make_shared<ExportCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "Write the scenario's law as freestanding C99 (header, source, main.c, README.md)");
  cmd->add_option("scenario", o->scenario, "Scenario YAML file")->required();
  cmd->add_option("--out", o->out, "Output directory")->required();
  cmd->add_flag("--float", o->single, "Single precision (default double)");
  cmd->add_option("--reference", o->reference,
                  "Planned reference.csv to track (default: regulation to the setpoint)");
  cmd->callback([o] { run_export(*o); });
});

}  // namespace
}  // namespace unthrottled

#include "app/commands.h"

#include <algorithm>
#include <iostream>
#include <utility>
#include <vector>

#include "app/errors.h"
#include "unthrottled/scenario/input_error.h"

namespace unthrottled {
namespace {
std::vector<std::pair<int, CommandRegistrar>>& registry() {
  static std::vector<std::pair<int, CommandRegistrar>> commands;
  return commands;
}
}  // namespace

CommandRegistration::CommandRegistration(int order, CommandRegistrar registrar) {
  registry().emplace_back(order, std::move(registrar));
}

void register_commands(CLI::App& app) {
  auto& commands = registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, registrar] : commands) registrar(app);
}

int run_cli(int argc, char** argv) {
  CLI::App app{"unthrottled: plan and fly propulsive landings with constant thrust and "
               "oscillatory thrust-vector control"};
  app.require_subcommand(1);
  register_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const CliError& e) {
    std::cerr << "unthrottled: " << e.what() << "\n";
    return e.exit_code();
  } catch (const InputError& e) {
    std::cerr << "unthrottled: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "unthrottled: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace unthrottled

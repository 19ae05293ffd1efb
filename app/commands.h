// Registry of the program's subcommands: each command file registers itself with an
// order key, so modules can add commands without touching main().
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace unthrottled {

using CommandRegistrar = std::function<void(CLI::App&)>;

struct CommandRegistration {
  CommandRegistration(int order, CommandRegistrar registrar);
};

/// Adds every registered subcommand to `app`, in order.
void register_commands(CLI::App& app);

/// Runs the program: parses argv, dispatches, turns CliError into one line and its code.
int run_cli(int argc, char** argv);

}  // namespace unthrottled

// The `limner` subcommands. Only app/ prints usage or exits.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace limner::app {

// Each command registers its options on `app` and returns the function that runs it (its exit code).
std::function<int()> add_render_command(CLI::App& app);
std::function<int()> add_info_command(CLI::App& app);
std::function<int()> add_submit_command(CLI::App& app);
std::function<int()> add_paints_command(CLI::App& app);
std::function<int()> add_serve_command(CLI::App& app);

// Prints a limner::Error or other exception the way every command does and returns the exit code.
int report_failure(const std::exception& error);

}  // namespace limner::app

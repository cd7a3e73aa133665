// The subcommands: each has setup_<name>(CLI::App&) that declares its options
// and registers the function that runs it. cmd/ wires options to library
// calls; it holds no geometry and no parsing beyond options.
#pragma once

#include <CLI/CLI.hpp>

namespace splice::cmd {

// The exit status of the subcommand that ran (set by its callback).
extern int g_status;

void setup_convert(CLI::App& app);
void setup_render(CLI::App& app);
void setup_compare(CLI::App& app);
void setup_golden(CLI::App& app);
void setup_sample(CLI::App& app);
void setup_info(CLI::App& app);
void setup_flatten(CLI::App& app);
void setup_distance(CLI::App& app);
void setup_fit(CLI::App& app);
void setup_offset(CLI::App& app);

}  // namespace splice::cmd

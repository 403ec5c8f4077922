#pragma once

#include <CLI/CLI.hpp>

namespace exsim::cli {

// Each command group lives in its own file and registers its subcommands here. A callback
// throws InputError for bad input; main() turns that into one message and exit code 2.
void addMapCommands(CLI::App& app);        // maps, map generate, map show
void addScanCommands(CLI::App& app);       // scan
void addPlanCommands(CLI::App& app);       // plan
void addFollowCommands(CLI::App& app);     // follow
void addRunCommands(CLI::App& app);        // run, config
void addBenchCommands(CLI::App& app);      // bench, merge
void addReportCommands(CLI::App& app);     // report, render video
void addViewCommands(CLI::App& app);       // view
void addReferenceCommands(CLI::App& app);  // reference

}  // namespace exsim::cli

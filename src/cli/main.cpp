#include <cstdio>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "grid/error.h"
#include "grid/large_vector.h"

int main(int argc, char** argv) {
  // A world's preparation makes and drops many per-cell arrays of a few MB (office-cluttered:
  // preparation 0.29 -> 0.23 s, peak RSS 66 -> 62 MB with this).
  exsim::keepLargeArraysOnHeap();
  CLI::App app{
      "exsim: exploration strategies for a robot with a continuously rotating laser scanner"};
  app.set_version_flag("--version", std::string("exsim ") + EXSIM_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  exsim::cli::addMapCommands(app);
  exsim::cli::addScanCommands(app);
  exsim::cli::addPlanCommands(app);
  exsim::cli::addFollowCommands(app);
  exsim::cli::addRunCommands(app);
  exsim::cli::addBenchCommands(app);
  exsim::cli::addReportCommands(app);
  exsim::cli::addViewCommands(app);
  exsim::cli::addReferenceCommands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Bad arguments are bad input like any other: one message, exit code 2.
    app.exit(e);
    return 2;
  } catch (const exsim::InputError& e) {
    std::cerr << "exsim: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "exsim: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

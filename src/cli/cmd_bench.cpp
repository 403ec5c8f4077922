#include "cli/commands.h"

namespace exsim::cli {

// Placeholder until this command group lands.
void addBenchCommands(CLI::App& /*app*/) {}

}  // namespace exsim::cli

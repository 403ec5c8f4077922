#include "cli/commands.h"

namespace exsim::cli {

// Placeholder until this command group lands.
void addScanCommands(CLI::App& /*app*/) {}

}  // namespace exsim::cli

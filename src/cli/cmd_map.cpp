#include "cli/commands.h"

namespace exsim::cli {

// Placeholder until this command group lands.
void addMapCommands(CLI::App& /*app*/) {}

}  // namespace exsim::cli

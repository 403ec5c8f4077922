#include "cli/commands.h"

namespace exsim::cli {

// Placeholder until this command group lands.
void addFollowCommands(CLI::App& /*app*/) {}

}  // namespace exsim::cli

#include "commands.h"

namespace hanctl {

void register_validate_commands(CLI::App& /*app*/) {}

}  // namespace hanctl

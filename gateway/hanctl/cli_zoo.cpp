#include "commands.h"

namespace hanctl {

void register_zoo_commands(CLI::App& /*app*/) {}

}  // namespace hanctl

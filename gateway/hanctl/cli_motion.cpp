#include "commands.h"

namespace hanctl {

void register_motion_commands(CLI::App& /*app*/) {}

}  // namespace hanctl

#include "commands.h"

namespace hanctl {

void register_log_commands(CLI::App& /*app*/) {}

}  // namespace hanctl

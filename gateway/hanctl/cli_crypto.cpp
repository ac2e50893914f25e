#include "commands.h"

namespace hanctl {

void register_crypto_commands(CLI::App& /*app*/) {}

}  // namespace hanctl

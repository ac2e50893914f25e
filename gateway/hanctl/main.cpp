// hanctl: the operator's and auditor's command line.
#include <iostream>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"hanctl — Humanoid Network oracle gateway tools"};
  app.require_subcommand(1);
  hanctl::register_crypto_commands(app);
  hanctl::register_eval_commands(app);
  hanctl::register_log_commands(app);
  hanctl::register_motion_commands(app);
  hanctl::register_validate_commands(app);
  hanctl::register_zoo_commands(app);
  hanctl::register_chain_commands(app);
  hanctl::register_audit_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const hanctl::ExitError& e) {
    if (!e.message.empty()) std::cerr << "hanctl: " << e.message << "\n";
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "hanctl: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

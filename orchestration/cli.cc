#include "orchestration/cli.h"

#include <CLI/CLI.hpp>

namespace tcap {

int RunCli(int argc, char** argv) {
  CLI::App app{"tcap: multi-person total motion capture from sparse calibrated cameras"};
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);
  return 0;
}

}  // namespace tcap

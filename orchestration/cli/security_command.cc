#include "orchestration/cli/security_command.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "orchestration/security/security_init.h"

namespace tcap {
namespace {

struct SecurityInitArgs {
  std::string config;
  std::string out;
  int valid_days = security::PkiOptions{}.valid_days;
  bool force = false;
};

int RunSecurityInit(const SecurityInitArgs& args) {
  try {
    security::PkiOptions options;
    options.valid_days = args.valid_days;
    const std::vector<std::string> nodes = security::InitRigSecurity(args.config, args.out, options, args.force);
    std::cout << "tcap security init: CA in " << args.out << "/" << security::kCaDir << " (keep " << security::kCaKey
              << " off the nodes); " << nodes.size() << " node folders:";
    for (const auto& n : nodes) std::cout << " " << n;
    std::cout << "\nturn it on with `security: " << args.out << "` in the cluster config, or give a node --security "
              << args.out << "/<node>\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tcap security init: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void AddSecurityCommand(CLI::App& app, CommandAction* action) {
  CLI::App* cmd = app.add_subcommand("security", "DDS Security for a rig: certificates, governance, permissions");
  cmd->require_subcommand(1);
  auto args = std::make_shared<SecurityInitArgs>();
  CLI::App* init = cmd->add_subcommand("init", "Make a CA, node identities and signed governance and permissions");
  init->add_option("--config", args->config, "Cluster YAML whose nodes get identities")->required()->check(CLI::ExistingFile);
  init->add_option("--out", args->out, "Output folder: ca/ and one folder per node")->required();
  init->add_option("--valid-days", args->valid_days, "Validity of the certificates and permissions (days)")
      ->check(CLI::Range(1, 36500))
      ->capture_default_str();
  init->add_flag("--force", args->force, "Replace a CA already in --out (its nodes are locked out)");
  init->callback([action, args] { *action = [args] { return RunSecurityInit(*args); }; });
}

}  // namespace tcap

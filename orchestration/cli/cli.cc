#include "orchestration/cli/cli.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "orchestration/bench/bench_association.h"
#include "orchestration/bench/bench_detectors.h"
#include "orchestration/bench/bench_feedback.h"
#include "orchestration/bench/bench_hands.h"
#include "orchestration/bench/bench_interaction.h"
#include "orchestration/bench/bench_process.h"
#include "orchestration/bench/bench_total.h"
#include "orchestration/bench/bench_transport.h"
#include "orchestration/cli/calibrate_command.h"
#include "orchestration/cli/calibration_command.h"
#include "orchestration/cli/detect_command.h"
#include "orchestration/cli/eval_shelf.h"
#include "orchestration/cli/export_command.h"
#include "orchestration/cluster/cluster_run.h"
#include "orchestration/cli/command.h"
#include "orchestration/cli/models_command.h"
#include "orchestration/cli/render_command.h"
#include "orchestration/cluster/monitor.h"
#include "orchestration/process/process_command.h"
#include "orchestration/process/replay.h"
#include "orchestration/cli/report_command.h"
#include "orchestration/cli/security_command.h"
#include "orchestration/cli/view_command.h"
#include "orchestration/nodes/option_checks.h"

namespace tcap {
namespace {

/// `tcap bench ...`: the benchmarks that print figures.
void AddBenchCommands(CLI::App& app, CommandAction* action) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print timings");
  bench->require_subcommand(1);
  AddBenchHandsCommand(*bench, action);
  AddBenchInteractionCommand(*bench, action);
  AddBenchTotalCommand(*bench, action);
  AddBenchFeedbackCommand(*bench, action);
  AddBenchAssociationCommand(*bench, action);
  AddBenchTransportCommand(*bench, action);
  AddBenchDetectorsCommand(*bench, action);
  AddBenchProcessCommand(*bench, action);
}

/// "tcap replay", "tcap bench association": the parsed subcommand chain, for messages.
std::string ParsedCommandName(const CLI::App& app) {
  std::string name = "tcap";
  for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) {
    sub = sub->get_subcommands().front();
    name += " " + sub->get_name();
  }
  return name;
}

}  // namespace

int RunCli(int argc, char** argv) {
  CLI::App app{"tcap: multi-person total motion capture from sparse calibrated cameras"};
  app.require_subcommand(1);
  // Every subcommand registers itself (command.h) and sets this when parsed.
  CommandAction action;
  AddSecurityCommand(app, &action);
  AddProcessCommand(app, &action);
  AddReplayCommand(app, &action);
  AddRenderCommand(app, &action);
  AddReportCommand(app, &action);
  AddEvalCommand(app, &action);
  AddExportCommand(app, &action);
  AddCalibrateCommand(app, &action);
  AddCalibrationCommand(app, &action);
  AddDetectCommand(app, &action);
  AddModelsCommand(app, &action);
  AddClusterCommand(app, &action);
  AddMonitorCommand(app, &action);
  AddBenchCommands(app, &action);
  AddViewCommand(app, &action);
  RefuseNonFiniteNumbers(app);
  CLI11_PARSE(app, argc, argv);
  if (!action) return 0;
  return RunGuarded(ParsedCommandName(app), action, std::cerr);
}

}  // namespace tcap

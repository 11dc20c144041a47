// The tcap command-line tool: a thin entry point over orchestration/cli.h.
#include "orchestration/cli/cli.h"

int main(int argc, char** argv) { return tcap::RunCli(argc, argv); }

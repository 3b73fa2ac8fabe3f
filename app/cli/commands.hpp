#pragma once
// One entry per `mcid` subcommand. Each declares its options and positionals on the CLI11
// subcommand main() gives it (see options.hpp) and returns the job main() runs once the command
// line has parsed. A new subcommand: a cmd_<name>.cpp with its usage text and declare function,
// one line in kCommands (main.cpp), one source in app/CMakeLists.txt.

#include "options.hpp"

namespace mcid::cli {

struct Command {
  const char* name;
  const char* summary;  ///< one line for `mcid --help`
  const char* usage;    ///< `mcid <name> --help`, and after a usage error
  Job (*declare)(CLI::App& app);
};

Job declareInspect(CLI::App& app);
Job declareDynamics(CLI::App& app);
Job declareQp(CLI::App& app);
Job declareBench(CLI::App& app);
Job declareCfr(CLI::App& app);
Job declareRun(CLI::App& app);
Job declareReproduce(CLI::App& app);
Job declareCampaign(CLI::App& app);
Job declareReplay(CLI::App& app);
Job declareClearance(CLI::App& app);

extern const char* const kInspectUsage;
extern const char* const kDynamicsUsage;
extern const char* const kQpUsage;
extern const char* const kBenchUsage;
extern const char* const kCfrUsage;
extern const char* const kRunUsage;
extern const char* const kReproduceUsage;
extern const char* const kCampaignUsage;
extern const char* const kReplayUsage;
extern const char* const kClearanceUsage;

}  // namespace mcid::cli

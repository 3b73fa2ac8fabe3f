// mcid: one executable whose subcommands do the users' jobs. The command line is parsed by CLI11
// (one CLI::App subcommand per entry of kCommands); the messages and exit statuses are mcid's.
#include <algorithm>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include <CLI/CLI.hpp>

#include "mcid/core/errors.hpp"
#include "mcid/model/version.hpp"

namespace {

using mcid::cli::Command;
using mcid::cli::UsageError;

const Command kCommands[] = {
    {"inspect", "the robot model: DoF, joints and limits, links, frames, mass",
     mcid::cli::kInspectUsage, mcid::cli::declareInspect},
    {"dynamics", "M, h, g, C, CoM, Jacobians and centroidal momentum at a state",
     mcid::cli::kDynamicsUsage, mcid::cli::declareDynamics},
    {"qp", "solve a QP from a JSON file, or benchmark the QP solvers", mcid::cli::kQpUsage,
     mcid::cli::declareQp},
    {"bench", "time the control tick", mcid::cli::kBenchUsage, mcid::cli::declareBench},
    {"cfr", "CoM feasible regions of multi-contact stances", mcid::cli::kCfrUsage,
     mcid::cli::declareCfr},
    {"run", "closed-loop scenarios in Bullet, with logs and plots", mcid::cli::kRunUsage,
     mcid::cli::declareRun},
    {"reproduce", "the paper's outcome table and figures, measured", mcid::cli::kReproduceUsage,
     mcid::cli::declareReproduce},
    {"campaign", "Monte-Carlo robustness campaigns (GNU parallel, ssh, Slurm)",
     mcid::cli::kCampaignUsage, mcid::cli::declareCampaign},
    {"replay", "the browser replay (one offline HTML page) of a run", mcid::cli::kReplayUsage,
     mcid::cli::declareReplay},
    {"clearance", "the robot's width at a scenario's passages, and the clearance per side",
     mcid::cli::kClearanceUsage, mcid::cli::declareClearance},
};

void printHelp(std::ostream& os) {
  os << "mcid " << mcid::version()
     << " — inverse-dynamics whole-body control without joint torque feedback\n\n"
     << "usage: mcid <command> [arguments]   (mcid <command> --help for details)\n\ncommands:\n";
  std::size_t width = 0;
  for (const auto& c : kCommands) width = std::max(width, std::strlen(c.name));
  for (const auto& c : kCommands)
    os << "  " << c.name << std::string(width + 2 - std::strlen(c.name), ' ') << c.summary << "\n";
}

/// CLI11's parse errors in mcid's words. CLI11 names the option first ("--out: …").
std::string usageMessage(const CLI::ParseError& e) {
  const std::string what = e.what();
  std::string option = what.substr(0, what.find_first_of(": "));
  if (option.rfind("-", 0) != 0) option = "--" + option;  // "plot was given a … flag override"
  if (e.get_name() == "ArgumentMismatch") {
    if (what.find("At Most") != std::string::npos) return "option " + option + " given twice";
    if (what.find("flag override") != std::string::npos)
      return "option " + option + " takes no value";
    if (what.find("missing") != std::string::npos) return "option " + option + " needs a value";
  }
  return what;  // ValidationError: "--x: expected a number, got 'y'" already
}

/// Arguments CLI11 left over: an unknown option, or a positional nobody takes.
void rejectExtras(const CLI::App& sub) {
  const std::vector<std::string> extras = sub.remaining();
  if (extras.empty()) return;
  const std::string& first = extras.front();
  if (first.size() > 1 && first[0] == '-')
    throw UsageError("unknown option " + first.substr(0, first.find('=')));
  throw UsageError("unexpected argument '" + first + "'");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("mcid", "mcid");
  app.set_help_flag();  // mcid's own help texts, below
  app.allow_extras();   // an unknown command is reported in mcid's words
  app.require_subcommand(0, 1);
  bool help = false, version = false;
  app.add_flag("-h,--help", help);
  app.add_flag("--version", version);
  std::vector<CLI::App*> subcommands;
  std::vector<mcid::cli::Job> jobs;
  for (std::size_t i = 0; i < std::size(kCommands); ++i) {
    CLI::App* sub = app.add_subcommand(kCommands[i].name, kCommands[i].summary);
    sub->set_help_flag();
    sub->allow_extras();
    subcommands.push_back(sub);
    jobs.push_back(kCommands[i].declare(*sub));
  }

  // `mcid <command> … --help` prints that command's usage, whatever else the line holds.
  if (argc >= 3) {
    for (std::size_t i = 0; i < std::size(kCommands); ++i) {
      if (std::strcmp(argv[1], kCommands[i].name) != 0) continue;
      for (int k = 2; k < argc; ++k) {
        if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
          std::cout << kCommands[i].usage;
          return 0;
        }
      }
    }
  }

  // The subcommand CLI11 selected (also when an option's value failed to parse).
  const auto selected = [&]() -> std::size_t {
    for (std::size_t i = 0; i < std::size(kCommands); ++i)
      if (subcommands[i]->parsed()) return i;
    return std::size(kCommands);
  };
  const auto prefix = [](std::size_t k) {
    return k < std::size(kCommands) ? std::string("mcid ") + kCommands[k].name
                                    : std::string("mcid");
  };
  std::size_t k = std::size(kCommands);
  try {
    app.parse(argc, argv);
    k = selected();
    if (k == std::size(kCommands)) {
      const std::vector<std::string> extras = app.remaining();
      if (extras.empty() && version) {
        std::cout << "mcid " << mcid::version() << "\n";
        return 0;
      }
      if (extras.empty() && help) {
        printHelp(std::cout);
        return 0;
      }
      if (!extras.empty() && extras.front() == "help" && extras.size() == 1) {
        printHelp(std::cout);
        return 0;
      }
      if (!extras.empty()) std::cerr << "mcid: unknown command '" << extras.front() << "'\n\n";
      printHelp(std::cerr);
      return 2;
    }
    rejectExtras(*subcommands[k]);
    return jobs[k]();
  } catch (const CLI::ParseError& e) {
    k = selected();
    if (k == std::size(kCommands)) {
      std::cerr << "mcid: error: " << e.what() << "\n\n";
      printHelp(std::cerr);
      return 2;
    }
    std::cerr << "mcid " << kCommands[k].name << ": error: " << usageMessage(e) << "\n\n"
              << kCommands[k].usage;
    return 2;
  } catch (const UsageError& e) {
    k = selected();
    std::cerr << prefix(k) << ": error: " << e.what() << "\n\n"
              << (k < std::size(kCommands) ? kCommands[k].usage : "");
    return 2;
  } catch (const mcid::Error& e) {
    std::cerr << prefix(k) << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << prefix(k) << ": internal error: " << e.what() << "\n";
    return 3;
  }
}

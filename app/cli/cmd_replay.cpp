// mcid replay RUN_DIR — the browser replay of an `mcid run` output directory.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include <CLI/CLI.hpp>

#include "mcid/core/errors.hpp"
#include "mcid/replay/replay_page.hpp"

namespace mcid::cli {

const char* const kReplayUsage =
    "usage: mcid replay RUN_DIR [--out FILE] [--frame-rate HZ]\n"
    "\n"
    "Writes RUN_DIR/replay.html: one self-contained page (three.js inlined, no network request)\n"
    "that replays the run in any browser: the robot's links as their URDF collision shapes in\n"
    "the run's world, contact forces, the CoM and its ground projection, the ZMPs (desired,\n"
    "reference, measured), the support polygon and unexpected contacts; a timeline, play/pause,\n"
    "speed, a camera that follows the robot, and a ZMP/CoM plot pane. `mcid run --replay` writes\n"
    "it at the end of the run. The robot and the world come from the scenario file and the\n"
    "overrides that RUN_DIR/run.json names.\n"
    "  --out FILE        the page (default: RUN_DIR/replay.html)\n"
    "  --frame-rate HZ   frames per simulated second in the page (default 50; the viewer\n"
    "                    interpolates between them)\n";

Job declareReplay(CLI::App& app) {
  struct Line {
    std::vector<std::string> positionals;
    std::optional<std::string> out;
    std::optional<double> frame_rate;
  };
  auto line = std::make_shared<Line>();
  addPositionals(app, line->positionals);
  addText(app, "out", line->out);
  addNumber(app, "frame-rate", line->frame_rate);
  return [line] {
    const std::string& dir = onlyPositional(line->positionals, "RUN_DIR");
    ReplayOptions options;
    if (line->frame_rate) {
      if (*line->frame_rate <= 0.0) throw UsageError("--frame-rate: expected a positive number");
      options.frame_hz = *line->frame_rate;
    }
    const std::string out =
        line->out.value_or((std::filesystem::path(dir) / "replay.html").string());
    writeReplay(dir, out, options);
    std::cout << out << "\n";
    return 0;
  };
}

}  // namespace mcid::cli

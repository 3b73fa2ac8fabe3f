#include "run_output.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

#include "mcid/config/paths.hpp"
#include "mcid/core/errors.hpp"
#include "mcid/runner/scenario_run.hpp"

namespace mcid::cli {

void writeRunSummary(const std::string& path, const std::string& scenario, const RunSummary& s) {
  std::ofstream out(path);
  MCID_THROW_UNLESS(out.good(), InputError, path, ": cannot create the summary file");
  out << runSummaryJson(scenario, s) << "\n";
}

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1) {}

void ProgressBar::update(double fraction) {
  if (!enabled_) return;
  const int percent = static_cast<int>(std::floor(100.0 * std::clamp(fraction, 0.0, 1.0)));
  if (percent == last_percent_) return;
  last_percent_ = percent;
  const int width = 40, filled = percent * width / 100;
  std::fprintf(stderr, "\r%s [%s%s] %3d%%", label_.c_str(), std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), percent);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && last_percent_ >= 0) std::fprintf(stderr, "\n");
}

bool plotRun(const std::string& out_dir) {
  namespace fs = std::filesystem;
  const fs::path root(config::dataRoot());
  fs::path script;
  for (const fs::path& candidate :
       {root / "app" / "plots" / "plot_run.py", root / "plots" / "plot_run.py"})
    if (fs::exists(candidate)) script = candidate;
  if (script.empty()) {
    std::cerr << "mcid run: --plot: plot_run.py not found under " << root << "\n";
    return false;
  }
  // matplotlib lives in the system Python, not in a pyenv that may come first on PATH.
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + out_dir + "'";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "mcid run: --plot: " << cmd << " failed\n";
    return false;
  }
  return true;
}

}  // namespace mcid::cli

#pragma once
// A campaign expanded into runs: one `mcid run` command line each, deterministic for its seed.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mcid/config/campaign_loader.hpp"

namespace mcid::cli {

/// A push as drawn for one run.
struct DrawnPush {
  std::string link;
  double start = 0.0, duration = 0.0;                      ///< s
  double direction_deg = 0.0;                              ///< 0 = +x, 90 = +y
  double magnitude = 0.0;                                  ///< N
  double impulse() const { return magnitude * duration; }  ///< N·s
  /// "LINK,T0,DT,FX,FY,FZ" for `mcid run --push`.
  std::string argument() const;
};

struct RunSpec {
  std::string id;  ///< "<study>/c<condition>/s<seed>", also its directory under runs/
  std::string study;
  int condition = 0;            ///< index into the study's crossed grid
  std::string condition_label;  ///< "latency=1 noise=2", or "baseline" without a grid
  std::string scenario;         ///< absolute
  std::uint64_t seed = 0;
  std::optional<double> duration;
  std::vector<std::string> sets;  ///< --set assignments
  std::vector<DrawnPush> pushes;
  std::string out_dir;  ///< absolute
  bool keep_log = false;
  bool plot = false;
};

/// Every run of `campaign` (studies in order, then conditions, then seeds), writing under
/// `out_dir`/runs/. Pushes are drawn from the study name, the seed and the push's index only, so
/// every condition of a study meets the same pushes for the same seed.
std::vector<RunSpec> expandCampaign(const config::Campaign& campaign, const std::string& out_dir);

/// The shell command that performs `run` with the `mcid` executable `mcid`: it creates the run's
/// directory and sends the run's output to run.log there.
std::string commandLine(const RunSpec& run, const std::string& mcid);

/// The run has finished: its summary.json exists and parses.
bool runFinished(const RunSpec& run);

/// `text` quoted for a POSIX shell.
std::string shellQuote(const std::string& text);

}  // namespace mcid::cli

#pragma once
// A Monte-Carlo campaign (`mcid campaign`, config/campaigns/*.yaml; format in docs/campaigns.md):
// studies of one scenario each, over seeds, a grid of `--set` overrides and drawn pushes.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mcid::config {

/// A closed interval to draw from uniformly; lo == hi is a fixed value.
struct DrawRange {
  double lo = 0.0;
  double hi = 0.0;
  bool fixed() const { return lo == hi; }
};

/// One push per run (a horizontal force on a link for a while), fixed or drawn per run.
struct PushSpec {
  std::vector<std::string> links;  ///< one is drawn uniformly
  DrawRange time;                  ///< s, when it starts
  DrawRange duration;              ///< s
  DrawRange direction_deg;         ///< 0 = +x (forward), 90 = +y (left), world frame
  DrawRange magnitude;             ///< N
};

/// One value of a grid axis: the overrides it stands for and its label in the report.
struct GridValue {
  std::string label;              ///< e.g. "latency=1"
  std::vector<std::string> sets;  ///< "key.path=value" for `mcid run --set`
};

/// An axis of the grid: its values are crossed with every other axis.
struct GridAxis {
  std::string name;  ///< the dotted key, or noise / latency / model_error
  std::vector<GridValue> values;
};

struct CampaignStudy {
  std::string name;
  std::string scenario;  ///< absolute path of the scenario file
  std::vector<std::uint64_t> seeds;
  std::optional<double> duration;  ///< s, overrides the scenario's
  std::vector<std::string> sets;  ///< "key.path=value" for every run of the study (not a grid axis)
  std::vector<GridAxis> grid;
  std::vector<PushSpec> pushes;  ///< all of them act in every run
  /// Draw the push-recovery curve (largest survived impulse against push direction).
  bool recovery_curve = false;
  /// `goal: {max_fall_rate: 0.01}`: `mcid campaign` exits 1 when the study's falls (all its
  /// conditions together) exceed this fraction; < 0: no goal.
  double max_fall_rate = -1.0;
};

struct Campaign {
  std::string name;
  std::string file;  ///< absolute path of the campaign file
  std::vector<CampaignStudy> studies;
};

/// Reads a campaign file. A file with `studies:` holds several studies; one without is a study
/// itself. Throws ConfigError naming the file and key path (unknown keys, a missing scenario file,
/// bad ranges, an empty grid axis).
Campaign loadCampaign(const std::string& path);

}  // namespace mcid::config

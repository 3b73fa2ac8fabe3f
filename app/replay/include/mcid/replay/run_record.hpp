#pragma once
// RUN_DIR/run.json: how an `mcid run` output directory was made (the scenario file, its
// overrides, the seed), so that `mcid replay RUN_DIR` rebuilds the same world and robot, and a
// reader knows which log to open.

#include <cstdint>
#include <string>
#include <vector>

namespace mcid {

struct RunRecord {
  std::string scenario_file;        ///< as given on the command line, made absolute
  std::vector<std::string> sets;    ///< --set key.path=value, in order
  std::vector<std::string> pushes;  ///< --push LINK,T0,DT,FX,FY,FZ, in order
  std::uint64_t seed = 0;           ///< the seed the run used (after --seed)
  double duration = 0.0;            ///< s, the run's requested duration
  std::string log = "log.h5";       ///< the log's file name in the directory
  double log_hz = 0.0;              ///< rows per simulated second in the log
  /// After the run: simulated seconds, and the CPU seconds all of mcid's threads spent on the
  /// loop and the log (0 before the run ends).
  double sim_time = 0.0;
  double cpu_time = 0.0;
};

/// Throws InputError naming the file if it cannot be written.
void writeRunRecord(const std::string& path, const RunRecord& record);
/// RUN_DIR/run.json; throws InputError naming the file (or the directory if it has none).
RunRecord readRunRecord(const std::string& run_dir);

}  // namespace mcid

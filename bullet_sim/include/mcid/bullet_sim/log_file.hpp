#pragma once
// The log of a run on disk, and back. The default file is HDF5 (`log.h5`): one float dataset
// per signal, named like the CSV's columns, chunked and compressed (byte shuffle + deflate), so
// h5py, pandas (through h5py), MATLAB, Julia or h5dump read it without mcid, one column at a
// time. CSV (`log.csv`) stays available: every double in the shortest form that reads back
// exactly. The file is written on a background thread: the tick thread only copies rows.
//
//   LogFileWriter log(dir + "/log.h5", registry.names(), options);
//   loop.run(progress, [&](const LogBuffer& rows) { log.append(rows); });
//   log.close();                                    // waits; throws if a write failed
//   const LogTable table = readLog(dir + "/log.h5");  // or a log.csv

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "mcid/bullet_sim/log_buffer.hpp"
#include "mcid/core/enum_names.hpp"

namespace mcid {

enum class LogFormat { kHdf5, kCsv };
MCID_ENUM_NAMES(LogFormat, {LogFormat::kHdf5, "h5"}, {LogFormat::kCsv, "csv"});

/// "h5" / "csv" (the file name is log.<extension>).
const char* logFileExtension(LogFormat format);
/// Parses "h5" (also "hdf5") or "csv"; throws InputError naming `what` otherwise.
LogFormat parseLogFormat(const std::string& text, const std::string& what);

struct LogFileOptions {
  LogFormat format = LogFormat::kHdf5;
  /// Keep every n-th row pushed (n = control rate / logged rate); 1 keeps every control tick.
  int row_stride = 1;
  /// HDF5: signals as float64 instead of float32 (`time` is always float64). float32 keeps 7
  /// significant digits, below any sensor noise and solver tolerance of a run, at half the size.
  bool double_precision = false;
  /// HDF5: deflate level 1–9 (1: fastest; higher levels gain < 1 % on run logs); 0: none.
  int compression_level = 1;
  /// HDF5: a column is stored compressed when its first chunk deflates below this fraction of
  /// its size, raw otherwise (noisy signals barely shrink and would cost most of the time).
  double compress_below = 0.8;
  /// Rows per HDF5 chunk of a compressed column (a multiple of 512, the raw columns' chunk).
  int chunk_rows = 4096;
  /// Written as string attributes of the HDF5 file (the CSV has no place for them).
  std::vector<std::pair<std::string, std::string>> attributes;
  /// Written as numeric attributes of the HDF5 file (e.g. control_hz, log_hz).
  std::vector<std::pair<std::string, double>> numeric_attributes;
};

class LogFileWriter {
 public:
  /// Creates the file (throws InputError naming it if it cannot) and starts the writer thread.
  LogFileWriter(const std::string& path,
                const std::vector<std::string>& names,
                const LogFileOptions& options = {});
  /// Finishes the file like close(), but never throws (a failed write is lost: call close()).
  ~LogFileWriter();
  LogFileWriter(const LogFileWriter&) = delete;
  LogFileWriter& operator=(const LogFileWriter&) = delete;

  /// Copies the rows (every row_stride-th) and returns; the thread writes them. Blocks only
  /// when the writer is several chunks behind. Throws the error of an earlier failed write.
  void append(const LogBuffer& rows);
  /// Writes what is queued, completes and closes the file; throws InputError on a failed write.
  void close();
  /// Rows handed to the file so far (after the stride).
  long rowsWritten() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A log read back: one column per signal, in the order they were registered.
struct LogTable {
  std::vector<std::string> names;
  Eigen::MatrixXd values;  ///< rows × names.size(), column-major (each signal contiguous)
  std::vector<std::pair<std::string, std::string>> attributes;  ///< HDF5 string attributes
  std::vector<std::pair<std::string, double>> numeric_attributes;

  Eigen::Index rows() const { return values.rows(); }
  /// Index of the column called `name`, or -1.
  int find(const std::string& name) const;
  /// The column called `name`; throws InputError if there is none.
  Eigen::Ref<const Eigen::VectorXd> column(const std::string& name) const;
  /// An attribute's value, or "" / NaN when absent.
  std::string attribute(const std::string& name) const;
  double numericAttribute(const std::string& name) const;
};

/// Reads a log.h5 (recognised by its signature) or a log.csv. Throws InputError naming the file
/// on a missing or malformed file.
LogTable readLog(const std::string& path);

/// RUN_DIR/log.h5 if it exists, else RUN_DIR/log.csv; throws InputError if neither does.
std::string findRunLog(const std::string& run_dir);

}  // namespace mcid

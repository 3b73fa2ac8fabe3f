// LogFileWriter and readLog: HDF5 and CSV round trips, the row stride, chunk boundaries,
// attributes, and bad files named in the error.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "seeded_rng.hpp"
#include <gtest/gtest.h>

#include "mcid/bullet_sim/log_file.hpp"
#include "mcid/core/errors.hpp"

namespace mcid::test {
namespace {

/// A registry of `columns` signals whose values the test sets before each push.
struct Signals {
  explicit Signals(int columns) : values(static_cast<std::size_t>(columns), 0.0) {
    registry.addScalar("time", &values[0]);
    for (int c = 1; c < columns; ++c)
      registry.addScalar("signal_" + std::to_string(c), &values[static_cast<std::size_t>(c)]);
  }
  std::vector<double> values;
  LogRegistry registry;
};

/// Row r, column c of the test data: smooth, noisy, constant, integer-valued and tiny columns.
double value(SeededRng& rng, int r, int c) {
  switch (c % 5) {
    case 0:
      return c == 0 ? 0.001 * r : std::sin(0.01 * r + c);
    case 1:
      return rng.normal(0.0, 50.0);
    case 2:
      return 1.0;
    case 3:
      return static_cast<double>(r % 7);
    default:
      return 1e-9 * rng.uniform();
  }
}

/// Writes `rows` rows of `columns` signals through LogBuffers of `chunk` rows; returns the data.
Eigen::MatrixXd writeLog(
    const std::string& path, int rows, int columns, int chunk, const LogFileOptions& options) {
  Signals s(columns);
  SeededRng rng(7);
  Eigen::MatrixXd data(rows, columns);
  LogBuffer buffer(columns, chunk);
  LogFileWriter writer(path, s.registry.names(), options);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c)
      data(r, c) = s.values[static_cast<std::size_t>(c)] = value(rng, r, c);
    if (buffer.full()) {
      writer.append(buffer);
      buffer.clear();
    }
    buffer.push(s.registry);
  }
  writer.append(buffer);
  writer.close();
  return data;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("mcid_log_" + name)).string();
}

TEST(LogFile, CsvRoundTripIsExact) {
  const std::string path = tempPath("exact.csv");
  LogFileOptions options;
  options.format = LogFormat::kCsv;
  const Eigen::MatrixXd data = writeLog(path, 2500, 11, 1000, options);
  const LogTable table = readLog(path);
  ASSERT_EQ(table.names.size(), 11u);
  EXPECT_EQ(table.names[0], "time");
  EXPECT_EQ(table.names[10], "signal_10");
  ASSERT_EQ(table.rows(), 2500);
  EXPECT_EQ((table.values - data).cwiseAbs().maxCoeff(), 0.0);
}

TEST(LogFile, Hdf5SinglePrecisionKeepsSevenDigitsAndTimeExact) {
  const std::string path = tempPath("single.h5");
  LogFileOptions options;
  options.chunk_rows = 1024;  // 2500 rows: two whole chunks and a partial one
  options.attributes = {{"scenario", "test"}};
  options.numeric_attributes = {{"control_hz", 1000.0}};
  const Eigen::MatrixXd data = writeLog(path, 2500, 11, 700, options);
  const LogTable table = readLog(path);
  ASSERT_EQ(table.rows(), 2500);
  ASSERT_EQ(table.names.size(), 11u);
  EXPECT_EQ((table.column("time") - data.col(0)).cwiseAbs().maxCoeff(), 0.0);  // float64
  for (int c = 1; c < 11; ++c) {
    const double scale = std::max(data.col(c).cwiseAbs().maxCoeff(), 1e-300);
    const double error = (table.values.col(c) - data.col(c)).cwiseAbs().maxCoeff();
    EXPECT_LE(error, scale * std::numeric_limits<float>::epsilon()) << table.names[c];
  }
  EXPECT_EQ(table.attribute("scenario"), "test");
  EXPECT_EQ(table.attribute("format"), "mcid-log-1");
  EXPECT_EQ(table.numericAttribute("control_hz"), 1000.0);
  EXPECT_EQ(table.numericAttribute("rows"), 2500.0);
}

TEST(LogFile, Hdf5DoublePrecisionIsExact) {
  const std::string path = tempPath("double.h5");
  LogFileOptions options;
  options.double_precision = true;
  options.chunk_rows = 512;
  const Eigen::MatrixXd data = writeLog(path, 1500, 7, 2000, options);
  const LogTable table = readLog(path);
  ASSERT_EQ(table.rows(), 1500);
  EXPECT_EQ((table.values - data).cwiseAbs().maxCoeff(), 0.0);
}

TEST(LogFile, RowStrideKeepsEveryNthRowAcrossBuffers) {
  const std::string path = tempPath("stride.h5");
  LogFileOptions options;
  options.row_stride = 10;
  options.double_precision = true;
  const Eigen::MatrixXd data = writeLog(path, 1003, 3, 333, options);  // buffers not multiples
  const LogTable table = readLog(path);
  ASSERT_EQ(table.rows(), 101);  // rows 0, 10, ..., 1000
  for (Eigen::Index r = 0; r < table.rows(); ++r)
    EXPECT_EQ(table.values(r, 0), data(10 * r, 0)) << r;
}

TEST(LogFile, CompressesWhereItPays) {
  LogFileOptions h5, csv;
  csv.format = LogFormat::kCsv;
  writeLog(tempPath("size.h5"), 6000, 40, 2000, h5);
  writeLog(tempPath("size.csv"), 6000, 40, 2000, csv);
  const double h5_bytes = static_cast<double>(std::filesystem::file_size(tempPath("size.h5")));
  const double raw_float = 6000.0 * 40.0 * 4.0;
  // Of the five kinds of columns, the constant and integer-valued ones shrink to almost nothing;
  // the noisy ones are stored raw; 6000 rows do not fill whole chunks.
  EXPECT_LT(h5_bytes, 0.75 * raw_float);
  EXPECT_LT(3.0 * h5_bytes, static_cast<double>(std::filesystem::file_size(tempPath("size.csv"))));
}

TEST(LogFile, AnEmptyRunStillWritesAReadableFile) {
  const std::string path = tempPath("empty.h5");
  Signals s(3);
  {
    LogFileWriter writer(path, s.registry.names());
    writer.close();
  }
  const LogTable table = readLog(path);
  EXPECT_EQ(table.names.size(), 3u);
  EXPECT_EQ(table.rows(), 0);
}

TEST(LogFile, BadFilesAreNamed) {
  Signals s(2);
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] {
              LogFileWriter("/nonexistent/dir/log.h5", s.registry.names());
            }).find("/nonexistent/dir/log.h5: cannot create the log file"),
            std::string::npos);
  LogFileOptions csv;
  csv.format = LogFormat::kCsv;
  EXPECT_NE(message([&] {
              LogFileWriter("/nonexistent/dir/log.csv", s.registry.names(), csv);
            }).find("/nonexistent/dir/log.csv: cannot create the log file"),
            std::string::npos);
  EXPECT_NE(
      message([] { readLog("/nonexistent/log.h5"); }).find("/nonexistent/log.h5: cannot open"),
      std::string::npos);
  const std::string ragged = tempPath("ragged.csv");
  std::ofstream(ragged) << "time,a\n0,1\n0.001\n";
  EXPECT_NE(message([&] { readLog(ragged); }).find(ragged + ":3: expected 2 values"),
            std::string::npos);
  const std::string text = tempPath("text.csv");
  std::ofstream(text) << "time,a\n0,fast\n";
  EXPECT_NE(message([&] { readLog(text); }).find(text + ":2: expected a number, got 'fast'"),
            std::string::npos);
  const std::string fake = tempPath("fake.h5");
  std::ofstream(fake) << "\x89HDF\r\n\x1a\n not really";
  EXPECT_NE(message([&] { readLog(fake); }).find(fake + ": cannot open the file as HDF5"),
            std::string::npos);
  EXPECT_NE(message([] {
              parseLogFormat("parquet", "--log-format");
            }).find("--log-format: expected h5 or csv, got 'parquet'"),
            std::string::npos);
  EXPECT_NE(message([] { findRunLog("/nonexistent"); }).find("/nonexistent: no log.h5 or log.csv"),
            std::string::npos);
}

}  // namespace
}  // namespace mcid::test

// log.csv: a header of signal names, one line per row, every double in the shortest form that
// reads back exactly (std::to_chars).
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "log_sinks.hpp"

#include "mcid/core/errors.hpp"

namespace mcid::detail {

namespace {

class CsvSink final : public LogSink {
 public:
  CsvSink(const std::string& path, const std::vector<std::string>& names)
      : out_(path), path_(path), columns_(static_cast<int>(names.size())) {
    MCID_THROW_UNLESS(out_.good(), InputError, path, ": cannot create the log file");
    for (std::size_t i = 0; i < names.size(); ++i) out_ << (i ? "," : "") << names[i];
    out_ << '\n';
  }

  void write(const double* rows, int count) override {
    char text[32];
    for (int r = 0; r < count; ++r) {
      const double* row = rows + static_cast<std::size_t>(r) * static_cast<std::size_t>(columns_);
      for (int c = 0; c < columns_; ++c) {
        if (c) out_.put(',');
        const auto result = std::to_chars(text, text + sizeof(text), row[c]);
        out_.write(text, result.ptr - text);
      }
      out_.put('\n');
    }
    MCID_THROW_UNLESS(out_.good(), InputError, path_, ": write failed");
  }

  void finish() override {
    out_.close();
    MCID_THROW_UNLESS(!out_.fail(), InputError, path_, ": write failed");
  }

 private:
  std::ofstream out_;
  std::string path_;
  int columns_;
};

double parseCell(const std::string& cell, const std::string& path, std::size_t line) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (ec == std::errc() && end == cell.data() + cell.size()) return value;
  // from_chars does not read "inf"/"nan" spellings of every writer; strtod does.
  char* stop = nullptr;
  value = std::strtod(cell.c_str(), &stop);
  MCID_THROW_UNLESS(!cell.empty() && *stop == '\0', InputError, path, ":", line,
                    ": expected a number, got '", cell, "'");
  return value;
}

}  // namespace

std::unique_ptr<LogSink> makeCsvSink(const std::string& path,
                                     const std::vector<std::string>& names) {
  return std::make_unique<CsvSink>(path, names);
}

LogTable readCsvLog(const std::string& path) {
  std::ifstream in(path);
  MCID_THROW_UNLESS(in.good(), InputError, path, ": cannot open file");
  LogTable table;
  std::string line;
  MCID_THROW_UNLESS(static_cast<bool>(std::getline(in, line)), InputError, path,
                    ": empty file (expected a header of signal names)");
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) table.names.push_back(name);
  const std::size_t columns = table.names.size();
  std::vector<double> values;  // row-major while reading
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::size_t count = 0, pos = 0;
    while (pos <= line.size()) {
      std::size_t end = line.find(',', pos);
      if (end == std::string::npos) end = line.size();
      values.push_back(parseCell(line.substr(pos, end - pos), path, line_number));
      ++count;
      pos = end + 1;
    }
    MCID_THROW_UNLESS(count == columns, InputError, path, ":", line_number, ": expected ", columns,
                      " values (one per column of the header), got ", count);
  }
  const auto rows = static_cast<Eigen::Index>(values.size() / std::max<std::size_t>(columns, 1));
  table.values =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          values.data(), rows, static_cast<Eigen::Index>(columns));
  return table;
}

}  // namespace mcid::detail

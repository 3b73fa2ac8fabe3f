// LogFileWriter: the tick thread copies full log chunks into a few reusable blocks; one writer
// thread hands them to the file format's sink (HDF5 compression and CSV formatting are the
// costly parts, and they run off the tick thread). At most kMaxQueued blocks wait: beyond that,
// append() waits for the writer, so memory stays bounded on a slow disk.
#include "mcid/bullet_sim/log_file.hpp"

#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include "log_sinks.hpp"

#include "mcid/core/errors.hpp"

namespace mcid {

namespace {
constexpr std::size_t kMaxQueued = 4;
}

const char* logFileExtension(LogFormat format) { return format == LogFormat::kCsv ? "csv" : "h5"; }

LogFormat parseLogFormat(const std::string& text, const std::string& what) {
  if (text == "h5" || text == "hdf5") return LogFormat::kHdf5;
  if (text == "csv") return LogFormat::kCsv;
  throw InputError(what + ": expected h5 or csv, got '" + text + "'");
}

struct LogFileWriter::Impl {
  std::string path;
  int columns = 0;
  int stride = 1;
  long pushed = 0;  ///< rows seen by append(), before the stride
  long written = 0;
  std::unique_ptr<detail::LogSink> sink;

  struct Block {
    std::vector<double> rows;
    int count = 0;
  };
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Block> queue, spare;
  bool closing = false, closed = false;
  std::exception_ptr error;
  std::thread thread;

  void run() {
    for (;;) {
      Block block;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return !queue.empty() || closing; });
        if (queue.empty()) break;
        block = std::move(queue.front());
        queue.pop_front();
      }
      try {
        if (!error) sink->write(block.rows.data(), block.count);
      } catch (...) {
        std::lock_guard lock(mutex);
        error = std::current_exception();
      }
      {
        std::lock_guard lock(mutex);
        spare.push_back(std::move(block));
      }
      changed.notify_all();
    }
    try {
      if (!error) sink->finish();
    } catch (...) {
      std::lock_guard lock(mutex);
      error = std::current_exception();
    }
  }

  void stop() {
    if (closed) return;
    {
      std::lock_guard lock(mutex);
      closing = true;
    }
    changed.notify_all();
    if (thread.joinable()) thread.join();
    closed = true;
  }
};

LogFileWriter::LogFileWriter(const std::string& path,
                             const std::vector<std::string>& names,
                             const LogFileOptions& options)
    : impl_(std::make_unique<Impl>()) {
  MCID_THROW_UNLESS(options.row_stride >= 1, InputError, path,
                    ": the log's row stride must be >= 1, got ", options.row_stride);
  impl_->path = path;
  impl_->columns = static_cast<int>(names.size());
  impl_->stride = options.row_stride;
  impl_->sink = options.format == LogFormat::kCsv ? detail::makeCsvSink(path, names)
                                                  : detail::makeHdf5Sink(path, names, options);
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

LogFileWriter::~LogFileWriter() {
  if (impl_) impl_->stop();
}

void LogFileWriter::append(const LogBuffer& rows) {
  Impl& s = *impl_;
  MCID_THROW_UNLESS(!s.closed, InputError, s.path, ": append() after close()");
  MCID_THROW_UNLESS(rows.columns() == s.columns, InputError, s.path, ": rows of ", rows.columns(),
                    " columns appended to a log of ", s.columns);
  Impl::Block block;
  {
    std::unique_lock lock(s.mutex);
    s.changed.wait(lock, [&] { return s.queue.size() < kMaxQueued || s.error; });
    if (s.error) std::rethrow_exception(s.error);
    if (!s.spare.empty()) {
      block = std::move(s.spare.front());
      s.spare.pop_front();
    }
  }
  const std::size_t width = static_cast<std::size_t>(s.columns);
  block.rows.resize(static_cast<std::size_t>(rows.rows()) * width);
  block.count = 0;
  for (int r = 0; r < rows.rows(); ++r, ++s.pushed) {
    if (s.pushed % s.stride != 0) continue;
    std::memcpy(block.rows.data() + static_cast<std::size_t>(block.count) * width, rows.row(r),
                width * sizeof(double));
    ++block.count;
  }
  s.written += block.count;
  {
    std::lock_guard lock(s.mutex);
    s.queue.push_back(std::move(block));
  }
  s.changed.notify_all();
}

void LogFileWriter::close() {
  impl_->stop();
  std::lock_guard lock(impl_->mutex);
  if (impl_->error) {
    const std::exception_ptr e = impl_->error;
    impl_->error = nullptr;  // reported once
    std::rethrow_exception(e);
  }
}

long LogFileWriter::rowsWritten() const { return impl_->written; }

int LogTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

Eigen::Ref<const Eigen::VectorXd> LogTable::column(const std::string& name) const {
  const int i = find(name);
  MCID_THROW_UNLESS(i >= 0, InputError, "log: no column '", name, "'");
  return values.col(i);
}

std::string LogTable::attribute(const std::string& name) const {
  for (const auto& [key, value] : attributes)
    if (key == name) return value;
  return "";
}

double LogTable::numericAttribute(const std::string& name) const {
  for (const auto& [key, value] : numeric_attributes)
    if (key == name) return value;
  return std::numeric_limits<double>::quiet_NaN();
}

LogTable readLog(const std::string& path) {
  MCID_THROW_UNLESS(std::filesystem::is_regular_file(path), InputError, path, ": cannot open file");
  return detail::isHdf5File(path) ? detail::readHdf5Log(path) : detail::readCsvLog(path);
}

std::string findRunLog(const std::string& run_dir) {
  for (const char* name : {"log.h5", "log.csv"}) {
    const std::string path = (std::filesystem::path(run_dir) / name).string();
    if (std::filesystem::exists(path)) return path;
  }
  throw InputError(run_dir + ": no log.h5 or log.csv (is it an `mcid run` output directory?)");
}

}  // namespace mcid

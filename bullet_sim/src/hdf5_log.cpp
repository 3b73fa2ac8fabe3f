// log.h5: one 1-D dataset per signal at the file's root, named like the CSV's columns; `time`
// float64, the others float32 (float64 with double_precision); chunked along the rows. Root
// attributes: `format` = "mcid-log-1", `columns` (the names in registration order), and the
// writer's string and numeric attributes.
//
// Compression (byte shuffle + deflate, HDF5's standard filters, which every reader has) is paid
// where it pays: a column's dataset is created when its first chunk is complete, compressed only
// if that chunk deflates below `compress_below` of its size. Flags, modes, references and smooth
// signals shrink 2-100x; noisy measurements barely shrink (their low mantissa bytes are random)
// and would cost most of the deflate time, so they are stored raw. Chunks are written whole with
// H5Dwrite_chunk, shuffled and deflated here with one reused zlib stream, exactly as HDF5's
// filter pipeline would store them (HDF5's own deflate filter allocates and clears a fresh zlib
// state for every chunk, which cost more than the compression itself).
#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>

#include "log_sinks.hpp"
#include <hdf5.h>
#include <zlib.h>

#include "mcid/core/errors.hpp"

namespace mcid::detail {

namespace {

constexpr const char* kFormat = "mcid-log-1";
constexpr int kRawChunkRows = 512;

/// Closes an HDF5 identifier with the function of its kind.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
    return *this;
  }
  ~Handle() { reset(); }
  void reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = -1;
  }
  hid_t get() const { return id_; }
  /// Gives up ownership without closing.
  hid_t release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

/// HDF5 prints its error stack to stderr by default; mcid reports errors itself. The setting is
/// per thread in a thread-safe HDF5 build, so every thread that calls HDF5 makes it.
void silenceHdf5() {
  thread_local const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

Handle check(hid_t id, herr_t (*close)(hid_t), const std::string& path, const std::string& what) {
  MCID_THROW_UNLESS(id >= 0, InputError, path, ": HDF5: ", what, " failed");
  return Handle(id, close);
}

void check(herr_t status, const std::string& path, const std::string& what) {
  MCID_THROW_UNLESS(status >= 0, InputError, path, ": HDF5: ", what, " failed");
}

Handle utf8StringType(const std::string& path) {
  Handle type = check(H5Tcopy(H5T_C_S1), H5Tclose, path, "string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), path, "string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), path, "string type");
  return type;
}

void writeStringAttribute(hid_t file,
                          const std::string& path,
                          const std::string& name,
                          const std::string& value) {
  const Handle type = utf8StringType(path);
  const Handle space = check(H5Screate(H5S_SCALAR), H5Sclose, path, "attribute space");
  const Handle attribute =
      check(H5Acreate2(file, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose, path, "attribute '" + name + "'");
  const char* text = value.c_str();
  check(H5Awrite(attribute.get(), type.get(), &text), path, "attribute '" + name + "'");
}

void writeNumberAttribute(hid_t file,
                          const std::string& path,
                          const std::string& name,
                          double value) {
  const Handle space = check(H5Screate(H5S_SCALAR), H5Sclose, path, "attribute space");
  const Handle attribute =
      check(H5Acreate2(file, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose, path, "attribute '" + name + "'");
  check(H5Awrite(attribute.get(), H5T_NATIVE_DOUBLE, &value), path, "attribute '" + name + "'");
}

void writeNamesAttribute(hid_t file,
                         const std::string& path,
                         const std::vector<std::string>& names) {
  const Handle type = utf8StringType(path);
  const hsize_t count = names.size();
  const Handle space = check(H5Screate_simple(1, &count, nullptr), H5Sclose, path, "columns");
  const Handle attribute =
      check(H5Acreate2(file, "columns", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose, path, "attribute 'columns'");
  std::vector<const char*> text;
  for (const auto& n : names) text.push_back(n.c_str());
  check(H5Awrite(attribute.get(), type.get(), text.data()), path, "attribute 'columns'");
}

/// Deflate in the zlib format of HDF5's deflate filter, with one stream kept across chunks
/// (compress2() would allocate and clear its state for every chunk).
class Deflater {
 public:
  explicit Deflater(int level) {
    stream_.zalloc = Z_NULL;
    stream_.zfree = Z_NULL;
    stream_.opaque = Z_NULL;
    // Run-length matches only: on shuffled floats the gain is in runs of equal sign/exponent
    // bytes, which Z_RLE finds at twice the speed of the full match search, for 5 % more bytes
    // on a walk's log. Any inflate decodes it: HDF5's deflate filter does.
    ok_ = deflateInit2(&stream_, level, Z_DEFLATED, 15, 8, Z_RLE) == Z_OK;
  }
  ~Deflater() {
    if (ok_) deflateEnd(&stream_);
  }
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;

  /// Compresses `size` bytes into out (resized); false on a zlib error.
  bool compress(const unsigned char* in, std::size_t size, std::vector<unsigned char>& out) {
    if (!ok_ || deflateReset(&stream_) != Z_OK) return false;
    out.resize(deflateBound(&stream_, static_cast<uLong>(size)));
    stream_.next_in = const_cast<unsigned char*>(in);
    stream_.avail_in = static_cast<uInt>(size);
    stream_.next_out = out.data();
    stream_.avail_out = static_cast<uInt>(out.size());
    if (deflate(&stream_, Z_FINISH) != Z_STREAM_END) return false;
    out.resize(out.size() - stream_.avail_out);
    return true;
  }

 private:
  z_stream stream_{};
  bool ok_ = false;
};

/// HDF5's shuffle filter: byte b of every element, element after element, for b = 0..width-1.
void shuffleBytes(const unsigned char* in,
                  std::size_t count,
                  std::size_t width,
                  unsigned char* out) {
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t b = 0; b < width; ++b) out[b * count + i] = in[i * width + b];
}

class Hdf5Sink final : public LogSink {
 public:
  Hdf5Sink(const std::string& path,
           const std::vector<std::string>& names,
           const LogFileOptions& options)
      : path_(path),
        names_(names),
        columns_(static_cast<int>(names.size())),
        chunk_rows_(std::max(1, options.chunk_rows)),
        raw_chunk_rows_(std::min(chunk_rows_, kRawChunkRows)),
        level_(options.compression_level),
        compress_below_(options.compress_below),
        deflater_(std::max(1, options.compression_level)) {
    silenceHdf5();
    MCID_THROW_UNLESS(options.compression_level >= 0 && options.compression_level <= 9, InputError,
                      path, ": compression level must be 0..9, got ", options.compression_level);
    MCID_THROW_UNLESS(chunk_rows_ % raw_chunk_rows_ == 0, InputError, path,
                      ": chunk rows must be a multiple of ", raw_chunk_rows_);
    for (const std::string& name : names) {
      MCID_THROW_UNLESS(!name.empty() && name.find('/') == std::string::npos && name != ".",
                        InputError, path, ": signal name '", name, "' cannot name an HDF5 dataset");
      wide_.push_back(options.double_precision || name == "time");
    }
    file_ = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    MCID_THROW_UNLESS(file_.valid(), InputError, path, ": cannot create the log file");
    writeStringAttribute(file_.get(), path, "format", kFormat);
    writeNamesAttribute(file_.get(), path, names);
    for (const auto& [key, value] : options.attributes)
      writeStringAttribute(file_.get(), path, key, value);
    for (const auto& [key, value] : options.numeric_attributes)
      writeNumberAttribute(file_.get(), path, key, value);
    pending_.resize(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(chunk_rows_));
  }

  void write(const double* rows, int count) override {
    silenceHdf5();  // the writer thread
    const std::size_t width = static_cast<std::size_t>(columns_);
    while (count > 0) {
      const int take = std::min(count, chunk_rows_ - filled_);
      std::memcpy(&pending_[static_cast<std::size_t>(filled_) * width], rows,
                  static_cast<std::size_t>(take) * width * sizeof(double));
      rows += static_cast<std::size_t>(take) * width;
      count -= take;
      filled_ += take;
      if (filled_ == chunk_rows_) flushChunk();
    }
  }

  void finish() override {
    silenceHdf5();
    if (!file_.valid()) return;
    if (filled_ > 0 || datasets_.empty()) flushChunk();
    writeNumberAttribute(file_.get(), path_, "rows", static_cast<double>(rows_));
    datasets_.clear();
    check(H5Fflush(file_.get(), H5F_SCOPE_LOCAL), path_, "flush");
    check(H5Fclose(file_.release()), path_, "closing the file");
  }

 private:
  static constexpr int kColumnBlock = 8;  ///< columns transposed together (a cache line)

  /// Column c of the pending rows in its stored type, padded with zeros to a whole chunk.
  const unsigned char* storedColumn(const double* column, int c) {
    const std::size_t n = static_cast<std::size_t>(chunk_rows_);
    if (wide_[static_cast<std::size_t>(c)]) {
      wide_column_.assign(column, column + n);
      return reinterpret_cast<const unsigned char*>(wide_column_.data());
    }
    narrow_column_.resize(n);
    for (std::size_t r = 0; r < n; ++r) narrow_column_[r] = static_cast<float>(column[r]);
    return reinterpret_cast<const unsigned char*>(narrow_column_.data());
  }

  /// Shuffles and deflates `count` elements of `width` bytes into packed_.
  bool pack(const unsigned char* values, std::size_t count, std::size_t width) {
    shuffled_.resize(count * width);
    shuffleBytes(values, count, width, shuffled_.data());
    return deflater_.compress(shuffled_.data(), shuffled_.size(), packed_);
  }

  /// The datasets, each compressed or raw by how its first chunk deflates.
  void createDatasets(const std::vector<const double*>& first_chunk) {
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
    const hsize_t chunk = static_cast<hsize_t>(chunk_rows_);
    const hsize_t raw_chunk = static_cast<hsize_t>(raw_chunk_rows_);
    const Handle space = check(H5Screate_simple(1, &zero, &unlimited), H5Sclose, path_, "space");
    // HDF5 stores a raw dataset's last, partial chunk whole: small raw chunks waste little.
    const Handle raw = check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path_, "properties");
    check(H5Pset_chunk(raw.get(), 1, &raw_chunk), path_, "chunking");
    check(H5Pset_fill_time(raw.get(), H5D_FILL_TIME_NEVER), path_, "fill time");
    const Handle packed = check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path_, "properties");
    check(H5Pset_chunk(packed.get(), 1, &chunk), path_, "chunking");
    check(H5Pset_fill_time(packed.get(), H5D_FILL_TIME_NEVER), path_, "fill time");
    check(H5Pset_shuffle(packed.get()), path_, "shuffle filter");
    check(H5Pset_deflate(packed.get(), static_cast<unsigned>(std::max(1, level_))), path_,
          "deflate filter");
    const auto n = static_cast<std::size_t>(filled_);
    for (int c = 0; c < columns_; ++c) {
      const bool wide = wide_[static_cast<std::size_t>(c)];
      const std::size_t width = wide ? sizeof(double) : sizeof(float);
      bool compress = level_ > 0 && n > 0;
      if (compress) {
        const unsigned char* values = storedColumn(first_chunk[static_cast<std::size_t>(c)], c);
        compress = pack(values, n, width) && static_cast<double>(packed_.size()) <
                                                 compress_below_ * static_cast<double>(n * width);
      }
      const std::string& name = names_[static_cast<std::size_t>(c)];
      datasets_.push_back(check(
          H5Dcreate2(file_.get(), name.c_str(), wide ? H5T_IEEE_F64LE : H5T_IEEE_F32LE, space.get(),
                     H5P_DEFAULT, compress ? packed.get() : raw.get(), H5P_DEFAULT),
          H5Dclose, path_, "dataset '" + name + "'"));
      compressed_.push_back(compress);
    }
  }

  /// Writes one column's chunk: deflated whole, or raw in the raw chunks that hold its rows.
  void writeColumn(int c, const double* column) {
    const hid_t dataset = datasets_[static_cast<std::size_t>(c)].get();
    const bool wide = wide_[static_cast<std::size_t>(c)];
    const std::size_t width = wide ? sizeof(double) : sizeof(float);
    const unsigned char* values = storedColumn(column, c);
    const hsize_t extent = static_cast<hsize_t>(rows_ + filled_);
    check(H5Dset_extent(dataset, &extent), path_, "extending a dataset");
    if (compressed_[static_cast<std::size_t>(c)]) {
      const hsize_t offset = static_cast<hsize_t>(rows_);
      MCID_THROW_UNLESS(pack(values, static_cast<std::size_t>(chunk_rows_), width), InputError,
                        path_, ": deflate failed");
      check(H5Dwrite_chunk(dataset, H5P_DEFAULT, 0, &offset, packed_.size(), packed_.data()), path_,
            "writing rows");
      return;
    }
    const std::size_t raw_bytes = static_cast<std::size_t>(raw_chunk_rows_) * width;
    for (int r = 0; r < filled_; r += raw_chunk_rows_) {
      const hsize_t offset = static_cast<hsize_t>(rows_ + r);
      check(H5Dwrite_chunk(dataset, H5P_DEFAULT, 0, &offset, raw_bytes,
                           values + static_cast<std::size_t>(r) * width),
            path_, "writing rows");
    }
  }

  /// The pending rows, column by column, transposed a block of columns at a time.
  void flushChunk() {
    const std::size_t n = static_cast<std::size_t>(chunk_rows_);
    const std::size_t width = static_cast<std::size_t>(columns_);
    // Rows past `filled_` of a last, partial chunk are zeros (they compress to nothing).
    std::fill(
        pending_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(filled_) * width),
        pending_.end(), 0.0);
    block_.resize(kColumnBlock * n);
    std::vector<const double*> first_chunk;
    if (datasets_.empty()) transposed_all_.resize(width * n);
    for (int c0 = 0; c0 < columns_; c0 += kColumnBlock) {
      const int block = std::min(kColumnBlock, columns_ - c0);
      double* out =
          datasets_.empty() ? &transposed_all_[static_cast<std::size_t>(c0) * n] : block_.data();
      for (std::size_t r = 0; r < n; ++r) {
        const double* row = &pending_[r * width + static_cast<std::size_t>(c0)];
        for (int k = 0; k < block; ++k) out[static_cast<std::size_t>(k) * n + r] = row[k];
      }
      if (!datasets_.empty())
        for (int k = 0; k < block; ++k) writeColumn(c0 + k, out + static_cast<std::size_t>(k) * n);
    }
    if (datasets_.empty()) {  // the first chunk decides each column's storage, then is written
      for (int c = 0; c < columns_; ++c)
        first_chunk.push_back(&transposed_all_[static_cast<std::size_t>(c) * n]);
      createDatasets(first_chunk);
      for (int c = 0; c < columns_; ++c) writeColumn(c, first_chunk[static_cast<std::size_t>(c)]);
      transposed_all_ = {};
    }
    rows_ += filled_;
    filled_ = 0;
  }

  std::string path_;
  std::vector<std::string> names_;
  int columns_;
  int chunk_rows_;
  int raw_chunk_rows_;
  int level_;
  double compress_below_;
  Deflater deflater_;
  Handle file_;
  std::vector<Handle> datasets_;
  std::vector<bool> wide_, compressed_;
  std::vector<double> pending_;         ///< row-major, chunk_rows_ rows
  std::vector<double> block_;           ///< kColumnBlock columns of a chunk
  std::vector<double> transposed_all_;  ///< the first chunk, every column
  std::vector<double> wide_column_;
  std::vector<float> narrow_column_;
  std::vector<unsigned char> shuffled_, packed_;
  int filled_ = 0;
  long rows_ = 0;
};

std::string readStringAttribute(hid_t attribute, hid_t type, const std::string& path) {
  if (H5Tis_variable_str(type) > 0) {
    const Handle memory = utf8StringType(path);
    char* text = nullptr;
    check(H5Aread(attribute, memory.get(), &text), path, "reading an attribute");
    std::string out = text != nullptr ? text : "";
    H5free_memory(text);
    return out;
  }
  std::string out(H5Tget_size(type), '\0');
  check(H5Aread(attribute, type, out.data()), path, "reading an attribute");
  return out.substr(0, out.find('\0'));
}

struct AttributeVisit {
  LogTable* table;
  std::vector<std::string>* columns;
  const std::string* path;
};

herr_t visitAttribute(hid_t location, const char* name, const H5A_info_t*, void* data) {
  auto& visit = *static_cast<AttributeVisit*>(data);
  const Handle attribute(H5Aopen(location, name, H5P_DEFAULT), H5Aclose);
  if (!attribute.valid()) return -1;
  const Handle type(H5Aget_type(attribute.get()), H5Tclose);
  const Handle space(H5Aget_space(attribute.get()), H5Sclose);
  const hssize_t points = H5Sget_simple_extent_npoints(space.get());
  const H5T_class_t kind = H5Tget_class(type.get());
  const std::string key = name;
  try {
    if (key == "columns" && kind == H5T_STRING && points >= 0) {
      const Handle memory = utf8StringType(*visit.path);
      std::vector<char*> text(static_cast<std::size_t>(points), nullptr);
      if (H5Tis_variable_str(type.get()) <= 0) return -1;
      check(H5Aread(attribute.get(), memory.get(), text.data()), *visit.path, "columns");
      for (char* t : text) {
        visit.columns->push_back(t != nullptr ? t : "");
        H5free_memory(t);
      }
    } else if (kind == H5T_STRING && points == 1) {
      visit.table->attributes.emplace_back(
          key, readStringAttribute(attribute.get(), type.get(), *visit.path));
    } else if ((kind == H5T_FLOAT || kind == H5T_INTEGER) && points == 1) {
      double value = 0.0;
      check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), *visit.path, key);
      visit.table->numeric_attributes.emplace_back(key, value);
    }
  } catch (const InputError&) {
    return -1;
  }
  return 0;
}

herr_t visitLink(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

}  // namespace

std::unique_ptr<LogSink> makeHdf5Sink(const std::string& path,
                                      const std::vector<std::string>& names,
                                      const LogFileOptions& options) {
  return std::make_unique<Hdf5Sink>(path, names, options);
}

bool isHdf5File(const std::string& path) {
  static const char kSignature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, 8);
  return in.gcount() == 8 && std::equal(head, head + 8, kSignature);
}

LogTable readHdf5Log(const std::string& path) {
  silenceHdf5();
  const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  MCID_THROW_UNLESS(file.valid(), InputError, path, ": cannot open the file as HDF5");
  LogTable table;
  std::vector<std::string> columns;
  AttributeVisit visit{&table, &columns, &path};
  hsize_t index = 0;
  check(H5Aiterate2(file.get(), H5_INDEX_NAME, H5_ITER_NATIVE, &index, visitAttribute, &visit),
        path, "reading the attributes");
  if (columns.empty())  // a file written by another tool: every dataset, in name order
    check(H5Literate(file.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, visitLink, &columns), path,
          "listing the datasets");
  Eigen::Index rows = -1;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const std::string& name = columns[c];
    const Handle dataset(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    MCID_THROW_UNLESS(dataset.valid(), InputError, path, ": no dataset '", name,
                      "' (listed in the 'columns' attribute)");
    const Handle space(H5Dget_space(dataset.get()), H5Sclose);
    MCID_THROW_UNLESS(H5Sget_simple_extent_ndims(space.get()) == 1, InputError, path, ": dataset '",
                      name, "': expected one dimension");
    hsize_t length = 0;
    H5Sget_simple_extent_dims(space.get(), &length, nullptr);
    if (rows < 0) {
      rows = static_cast<Eigen::Index>(length);
      table.values.resize(rows, static_cast<Eigen::Index>(columns.size()));
    }
    MCID_THROW_UNLESS(static_cast<Eigen::Index>(length) == rows, InputError, path, ": dataset '",
                      name, "' has ", length, " rows, '", columns[0], "' has ", rows);
    if (rows > 0)
      check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                    table.values.col(static_cast<Eigen::Index>(c)).data()),
            path, "reading '" + name + "'");
  }
  table.names = std::move(columns);
  if (rows < 0) table.values.resize(0, 0);
  return table;
}

}  // namespace mcid::detail

// Recorders. The HDF5 file keeps the default (oldest) file format and is flushed after every
// append: such a file has no "open for writing" flag in its superblock, so any reader (h5py,
// h5dump) opens it after the writer was killed and sees every step flushed before the kill.
// The newer format (and SWMR writing, which needs it) leaves that flag set after a kill, and
// then only SWMR readers open the file until `h5clear -s` is run on it. See docs/OUTPUT.md.
#include "torslip/output/recorders.hpp"

#include <hdf5.h>
#include <pthread.h>
#include <signal.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>

namespace torslip {
namespace {

// The HDF5 error stack as text: the call that failed, then the deepest cause (which names the
// system error, e.g. "errno = 13, error message = 'Permission denied'").
std::string h5_error_text() {
  std::vector<std::string> descs;
  auto walk = [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
    if (e->desc && *e->desc) static_cast<std::vector<std::string>*>(data)->emplace_back(e->desc);
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, walk, &descs);
  H5Eclear2(H5E_DEFAULT);
  if (descs.empty()) return "HDF5 error";
  std::string text = descs.size() == 1 || descs.front() == descs.back()
                         ? descs.front()
                         : descs.front() + " (" + descs.back() + ")";
  // Some descriptions embed a ctime() stamp with its newline; keep the message on one line.
  for (char& c : text)
    if (c == '\n') c = ' ';
  return text;
}

// Owns one HDF5 identifier; closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      closer_ = o.closer_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  // Closes now; false when HDF5 reports an error.
  bool reset() {
    bool ok = true;
    if (id_ >= 0 && closer_) ok = closer_(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Holds SIGINT, SIGTERM and SIGHUP in this thread while the file is being changed, so that a
// stop request lands between two steps and never mid-flush (where it could leave metadata
// half-written). A signal that arrives meanwhile is delivered when this goes out of scope.
class DeferStopSignals {
 public:
  DeferStopSignals() {
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    sigaddset(&stop, SIGHUP);
    active_ = pthread_sigmask(SIG_BLOCK, &stop, &old_) == 0;
  }
  ~DeferStopSignals() {
    if (active_) pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  DeferStopSignals(const DeferStopSignals&) = delete;
  DeferStopSignals& operator=(const DeferStopSignals&) = delete;

 private:
  sigset_t old_{};
  bool active_ = false;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("cannot write " + path + ": " + what + ": " + h5_error_text());
}

Handle check(hid_t id, Handle::Closer closer, const std::string& path, const std::string& what) {
  if (id < 0) fail(path, what);
  return Handle(id, closer);
}

void check(herr_t rc, const std::string& path, const std::string& what) {
  if (rc < 0) fail(path, what);
}

// Creates the parent folder of `path` when it is missing.
void make_parent(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec)
    throw std::runtime_error("cannot write " + path + ": cannot create folder " +
                             parent.string() + ": " + ec.message());
}

// Integer columns hold counts; a value that is not a finite integer in int64 range is a bug
// upstream, and int64 cannot hold NaN.
std::int64_t to_int64(double v, const std::string& path, const std::string& column) {
  if (!std::isfinite(v) || std::fabs(v) > 9.0e18)
    throw std::runtime_error("cannot write " + path + ": integer column '" + column +
                             "' got a non-integer value");
  return static_cast<std::int64_t>(std::llround(v));
}

Handle utf8_string_type(const std::string& path) {
  Handle t = check(H5Tcopy(H5T_C_S1), H5Tclose, path, "string type");
  check(H5Tset_size(t.get(), H5T_VARIABLE), path, "string type");
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), path, "string type");
  return t;
}

// A scalar variable-length UTF-8 string attribute: the text lives in the global heap, so it
// has no 64 KB object-header limit, and h5py reads it as str.
void write_string_attribute(hid_t obj, const std::string& name, const std::string& value,
                            const std::string& path) {
  const std::string what = "attribute '" + name + "'";
  const htri_t exists = H5Aexists(obj, name.c_str());
  if (exists < 0) fail(path, what);
  if (exists > 0) check(H5Adelete(obj, name.c_str()), path, what);
  Handle type = utf8_string_type(path);
  Handle space = check(H5Screate(H5S_SCALAR), H5Sclose, path, what);
  Handle attr = check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                 H5P_DEFAULT),
                      H5Aclose, path, what);
  const char* text = value.c_str();
  check(H5Awrite(attr.get(), type.get(), &text), path, what);
}

template <typename T>
void write_scalar_attribute(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
                            T value, const std::string& path) {
  const std::string what = "attribute '" + name + "'";
  Handle space = check(H5Screate(H5S_SCALAR), H5Sclose, path, what);
  Handle attr = check(
      H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
      path, what);
  check(H5Awrite(attr.get(), mem_type, &value), path, what);
}

// A fixed-size 1-D dataset written whole.
void write_vector(hid_t group, const std::string& name, hid_t file_type, hid_t mem_type,
                  const void* data, hsize_t n, const std::string& units, const std::string& path) {
  const std::string what = "dataset /grid/" + name;
  Handle space = check(H5Screate_simple(1, &n, nullptr), H5Sclose, path, what);
  Handle ds = check(H5Dcreate2(group, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT),
                    H5Dclose, path, what);
  if (n > 0) check(H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), path, what);
  if (!units.empty()) write_string_attribute(ds.get(), "units", units, path);
}

// An extendible dataset whose first dimension counts the steps.
struct Series {
  Handle ds;
  hid_t mem_type = H5I_INVALID_HID;
  std::string name;  // full path in the file, for messages
};

Series create_extendible(hid_t group, const std::string& group_path, const std::string& name,
                         hid_t file_type, hid_t mem_type, std::vector<hsize_t> inner,
                         hsize_t chunk_steps, const void* fill, const std::string& units,
                         const std::string& path) {
  const std::string full = group_path + "/" + name;
  const std::string what = "dataset " + full;
  const int rank = static_cast<int>(inner.size()) + 1;
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{chunk_steps};
  for (hsize_t d : inner) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(d);
  }
  Handle space =
      check(H5Screate_simple(rank, dims.data(), maxdims.data()), H5Sclose, path, what);
  Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, path, what);
  check(H5Pset_chunk(dcpl.get(), rank, chunk.data()), path, what);
  if (fill) check(H5Pset_fill_value(dcpl.get(), mem_type, fill), path, what);
  Series s;
  s.ds = check(H5Dcreate2(group, name.c_str(), file_type, space.get(), H5P_DEFAULT, dcpl.get(),
                          H5P_DEFAULT),
               H5Dclose, path, what);
  s.mem_type = mem_type;
  s.name = full;
  if (!units.empty()) write_string_attribute(s.ds.get(), "units", units, path);
  return s;
}

// Grows the dataset to `steps` rows and writes `data` as row steps-1.
void append_row(const Series& s, hsize_t steps, const void* data, const std::string& path) {
  const std::string what = "appending to " + s.name;
  Handle space = check(H5Dget_space(s.ds.get()), H5Sclose, path, what);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1) fail(path, what);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), path, what);
  dims[0] = steps;
  check(H5Dset_extent(s.ds.get(), dims.data()), path, what);
  Handle file_space = check(H5Dget_space(s.ds.get()), H5Sclose, path, what);
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = steps - 1;
  count[0] = 1;
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr,
                            count.data(), nullptr),
        path, what);
  Handle mem_space = check(H5Screate_simple(rank, count.data(), nullptr), H5Sclose, path, what);
  check(H5Dwrite(s.ds.get(), s.mem_type, mem_space.get(), file_space.get(), H5P_DEFAULT, data),
        path, what);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

struct Hdf5Recorder::Impl {
  std::string path;
  std::vector<Column> columns;
  int elements = 0;
  FieldsRequest fields;
  hsize_t steps = 0;
  // Members are destroyed bottom-up: the file, declared first, closes after its datasets and
  // groups when the constructor throws half-way.
  Handle file;
  Handle series_group, grid_group, fields_group;
  std::vector<Series> series;
  Series traction, state;
  std::vector<std::int8_t> state_buffer;

  void close_objects() {
    bool ok = true;
    for (Series& s : series) ok = s.ds.reset() && ok;
    ok = traction.ds.reset() && ok;
    ok = state.ds.reset() && ok;
    ok = series_group.reset() && ok;
    ok = grid_group.reset() && ok;
    ok = fields_group.reset() && ok;
    if (!ok) fail(path, "closing datasets");
  }
};

Hdf5Recorder::Hdf5Recorder(const std::string& path, std::vector<Column> columns,
                           const ContactGrid& grid, FieldsRequest fields,
                           const std::vector<std::pair<std::string, std::string>>& attributes)
    : impl_(std::make_unique<Impl>()) {
  // Errors become exceptions carrying the stack's text; nothing is printed to stderr.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Impl& m = *impl_;
  m.path = path;
  m.columns = std::move(columns);
  m.fields = fields;
  m.elements = grid.size();
  const auto n = static_cast<hsize_t>(m.elements);

  const auto sized = [&](Eigen::Index size, const char* what) {
    if (size != grid.x.size())
      throw std::runtime_error("cannot write " + path + ": grid " + what + " has " +
                               std::to_string(size) + " entries for " +
                               std::to_string(grid.size()) + " elements");
  };
  sized(grid.y.size(), "y");
  sized(grid.area.size(), "area");
  sized(grid.pressure.size(), "pressure");
  sized(grid.friction.size(), "friction");
  sized(grid.region.size(), "region");
  if ((fields.traction || fields.state) && m.elements == 0)
    throw std::runtime_error("cannot write " + path + ": fields requested for an empty grid");

  make_parent(path);
  Handle fapl = check(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "file access list");
  // Keep locking (it stops a reader from catching a flush half-done) but do not fail on file
  // systems that have no locks.
  check(H5Pset_file_locking(fapl.get(), true, true), path, "file locking");
  m.file = check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose, path,
                 "creating the file");

  for (const auto& [name, value] : attributes)
    write_string_attribute(m.file.get(), name, value, path);

  // /series: one extendible dataset per column; 256 steps per chunk (2 KB).
  m.series_group = check(H5Gcreate2(m.file.get(), "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         H5Gclose, path, "group /series");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Column& c : m.columns) {
    if (c.integer)
      m.series.push_back(create_extendible(m.series_group.get(), "/series", c.name,
                                           H5T_STD_I64LE, H5T_NATIVE_INT64, {}, 256, nullptr,
                                           c.units, path));
    else  // NaN fill: an entry that was never written cannot pass for a value
      m.series.push_back(create_extendible(m.series_group.get(), "/series", c.name,
                                           H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, 256, &nan,
                                           c.units, path));
  }

  // /grid: the elements, fixed size.
  m.grid_group = check(H5Gcreate2(m.file.get(), "grid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       H5Gclose, path, "group /grid");
  const hid_t g = m.grid_group.get();
  write_vector(g, "x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.x.data(), n, "m", path);
  write_vector(g, "y", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.y.data(), n, "m", path);
  write_vector(g, "area", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.area.data(), n, "m^2", path);
  write_vector(g, "pressure", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.pressure.data(), n, "Pa",
               path);
  write_vector(g, "friction", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.friction.data(), n, "1",
               path);
  write_vector(g, "region", H5T_STD_I32LE, H5T_NATIVE_INT, grid.region.data(), n, "", path);
  // Optional extras, written when the grid carries them.
  if (grid.P.size() == grid.x.size())
    write_vector(g, "P", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.P.data(), n, "N", path);
  if (grid.ix.size() == grid.x.size() && grid.iy.size() == grid.x.size()) {
    write_vector(g, "ix", H5T_STD_I32LE, H5T_NATIVE_INT, grid.ix.data(), n, "", path);
    write_vector(g, "iy", H5T_STD_I32LE, H5T_NATIVE_INT, grid.iy.data(), n, "", path);
  }
  if (grid.r_inner.size() == grid.x.size() && grid.r_outer.size() == grid.x.size()) {
    write_vector(g, "r_inner", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.r_inner.data(), n, "m", path);
    write_vector(g, "r_outer", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.r_outer.data(), n, "m", path);
  }
  write_scalar_attribute(g, "h", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.h, path);
  write_scalar_attribute(g, "x0", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.x0, path);
  write_scalar_attribute(g, "y0", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, grid.y0, path);
  write_scalar_attribute(g, "nx", H5T_STD_I32LE, H5T_NATIVE_INT, grid.nx, path);
  write_scalar_attribute(g, "ny", H5T_STD_I32LE, H5T_NATIVE_INT, grid.ny, path);

  // /fields: one step per chunk, so each append writes whole chunks.
  if (fields.traction || fields.state) {
    m.fields_group =
        check(H5Gcreate2(m.file.get(), "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
              path, "group /fields");
    if (fields.traction)
      m.traction = create_extendible(m.fields_group.get(), "/fields", "traction", H5T_IEEE_F64LE,
                                     H5T_NATIVE_DOUBLE, {n, 2}, 1, &nan, "Pa", path);
    if (fields.state) {
      m.state = create_extendible(m.fields_group.get(), "/fields", "state", H5T_STD_I8LE,
                                  H5T_NATIVE_INT8, {n}, 1, nullptr, "", path);
      write_string_attribute(m.state.ds.get(), "meaning", "0 stick, 1 slip", path);
      m.state_buffer.resize(n);
    }
  }
  check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), path, "flushing");
}

Hdf5Recorder::~Hdf5Recorder() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; close() explicitly to see the error.
  }
}

void Hdf5Recorder::append(const std::vector<double>& row, const Eigen::VectorXd* traction,
                          const Eigen::VectorXi* state) {
  Impl& m = *impl_;
  if (m.file.get() < 0) throw std::runtime_error("cannot write " + m.path + ": file is closed");
  // Check everything before touching the file, so a bad call leaves all datasets equally long.
  if (row.size() != m.columns.size())
    throw std::runtime_error("cannot write " + m.path + ": row has " + std::to_string(row.size()) +
                             " values for " + std::to_string(m.columns.size()) + " columns");
  std::vector<std::int64_t> ints(row.size());
  for (std::size_t i = 0; i < row.size(); ++i)
    if (m.columns[i].integer) ints[i] = to_int64(row[i], m.path, m.columns[i].name);
  const Eigen::Index n = m.elements;
  if (m.fields.traction && (!traction || traction->size() != 2 * n))
    throw std::runtime_error("cannot write " + m.path + ": traction needs " +
                             std::to_string(2 * n) + " values");
  if (m.fields.state && (!state || state->size() != n))
    throw std::runtime_error("cannot write " + m.path + ": state needs " + std::to_string(n) +
                             " values");

  const DeferStopSignals defer;
  const hsize_t steps = m.steps + 1;
  for (std::size_t i = 0; i < row.size(); ++i)
    append_row(m.series[i], steps,
               m.columns[i].integer ? static_cast<const void*>(&ints[i]) : &row[i], m.path);
  if (m.fields.traction) append_row(m.traction, steps, traction->data(), m.path);
  if (m.fields.state) {
    for (Eigen::Index k = 0; k < n; ++k)
      m.state_buffer[static_cast<std::size_t>(k)] = static_cast<std::int8_t>((*state)[k]);
    append_row(m.state, steps, m.state_buffer.data(), m.path);
  }
  m.steps = steps;
  // Metadata and chunks reach the operating system now: a killed run keeps this step.
  check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), m.path, "flushing");
}

void Hdf5Recorder::set_attribute(const std::string& name, const std::string& value) {
  Impl& m = *impl_;
  if (m.file.get() < 0) throw std::runtime_error("cannot write " + m.path + ": file is closed");
  const DeferStopSignals defer;
  write_string_attribute(m.file.get(), name, value, m.path);
  check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), m.path, "flushing");
}

void Hdf5Recorder::close() {
  Impl& m = *impl_;
  if (m.file.get() < 0) return;
  const DeferStopSignals defer;
  // Mark closed first: a failure below is reported once, and a later close() does nothing.
  Handle file = std::move(m.file);
  const herr_t flushed = H5Fflush(file.get(), H5F_SCOPE_GLOBAL);
  if (flushed < 0) {
    const std::string text = h5_error_text();
    try {
      m.close_objects();
    } catch (...) {
    }
    throw std::runtime_error("cannot write " + m.path + ": flushing: " + text);
  }
  m.close_objects();
  if (!file.reset()) fail(m.path, "closing the file");
}

// ---------------------------------------------------------------------------------------------

struct CsvRecorder::Impl {
  std::string path;
  std::vector<Column> columns;
  std::FILE* file = nullptr;
  std::string line;

  [[noreturn]] void io_error(const std::string& what) const {
    const int err = errno;
    throw std::runtime_error("cannot write " + path + ": " + what + ": " + std::strerror(err));
  }
};

namespace {

// RFC 4180 quoting, only where a name needs it.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

// %.17g without the locale: 17 significant digits round-trip every double.
void append_double(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  std::array<char, 32> buf{};
  const auto r =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 17);
  out.append(buf.data(), r.ptr);
}

}  // namespace

CsvRecorder::CsvRecorder(const std::string& path, std::vector<Column> columns)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.columns = std::move(columns);
  make_parent(path);
  m.file = std::fopen(path.c_str(), "w");
  if (!m.file) m.io_error("cannot open");
  for (std::size_t i = 0; i < m.columns.size(); ++i) {
    if (i) m.line += ',';
    m.line += csv_field(m.columns[i].name);
  }
  m.line += '\n';
  if (std::fputs(m.line.c_str(), m.file) < 0 || std::fflush(m.file) != 0) m.io_error("header");
}

CsvRecorder::~CsvRecorder() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; close() explicitly to see the error.
  }
}

void CsvRecorder::append(const std::vector<double>& row) {
  Impl& m = *impl_;
  if (!m.file) throw std::runtime_error("cannot write " + m.path + ": file is closed");
  if (row.size() != m.columns.size())
    throw std::runtime_error("cannot write " + m.path + ": row has " + std::to_string(row.size()) +
                             " values for " + std::to_string(m.columns.size()) + " columns");
  m.line.clear();
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i) m.line += ',';
    if (m.columns[i].integer)
      m.line += std::to_string(to_int64(row[i], m.path, m.columns[i].name));
    else
      append_double(m.line, row[i]);
  }
  m.line += '\n';
  // One write and a flush per line: a killed run keeps every line finished before the kill.
  if (std::fwrite(m.line.data(), 1, m.line.size(), m.file) != m.line.size() ||
      std::fflush(m.file) != 0)
    m.io_error("writing a row");
}

void CsvRecorder::close() {
  Impl& m = *impl_;
  if (!m.file) return;
  std::FILE* f = m.file;
  m.file = nullptr;
  if (std::fclose(f) != 0) m.io_error("closing");
}

}  // namespace torslip

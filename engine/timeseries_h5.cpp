#include "engine/timeseries_h5.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "engine/error.hpp"

namespace moonpool {
namespace {

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "hid_t is held as int64_t");

// rows a chunk: each is written (and the file flushed) once, when it is full, because a part chunk
// written again later takes new space in the file and the old is not reused
constexpr hsize_t kChunkRows = 512;

// HDF5 prints its error stack on stderr by default; we report errors ourselves. Nor does it
// close its files at exit: after a failed write (disk full) that second close crashes inside
// the library, and every file was closed or left as its last flush wrote it anyway.
void quiet() {
  static const bool once = [] {
    H5dont_atexit();
    return H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr) >= 0;
  }();
  (void)once;
}

// closes an HDF5 id on scope exit
struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
};

hid_t vlenString() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

}  // namespace

Hdf5SeriesWriter::Hdf5SeriesWriter(const std::filesystem::path& file, const std::vector<std::string>& names,
                                   const std::vector<std::string>& units)
    : file_(file), buffer_(names.size() + 1) {
  quiet();
  const auto fail = [&](const std::string& what) {
    throw Error("cannot write " + file_.string() + ": " + what + (errno ? std::string(" (") + std::strerror(errno) + ")" : ""));
  };
  // SWMR needs the latest file format
  Id fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  H5Pset_libver_bounds(fapl.id, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  errno = 0;
  file_id_ = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id);
  if (file_id_ < 0) fail("cannot create the file");
  // channels in creation order; no modification times
  Id gcpl{H5Pcreate(H5P_GROUP_CREATE), H5Pclose};
  H5Pset_link_creation_order(gcpl.id, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  H5Pset_obj_track_times(gcpl.id, false);
  Id group{H5Gcreate2(file_id_, "channels", H5P_DEFAULT, gcpl.id, H5P_DEFAULT), H5Gclose};
  if (group.id < 0) fail("cannot create /channels");
  hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = kChunkRows;
  Id space{H5Screate_simple(1, &zero, &unlimited), H5Sclose};
  Id dcpl{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
  H5Pset_chunk(dcpl.id, 1, &chunk);
  H5Pset_shuffle(dcpl.id);
  H5Pset_deflate(dcpl.id, 4);
  H5Pset_obj_track_times(dcpl.id, false);
  Id str{vlenString(), H5Tclose};
  Id scalar{H5Screate(H5S_SCALAR), H5Sclose};
  const auto addDataset = [&](hid_t where, const std::string& name, const std::string& unit) {
    if (name.empty() || name.find('/') != std::string::npos || name == ".")
      fail("channel name '" + name + "' cannot name an HDF5 dataset");
    const hid_t d = H5Dcreate2(where, name.c_str(), H5T_IEEE_F64LE, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT);
    if (d < 0) fail("cannot create the dataset " + name);
    datasets_.push_back(d);
    Id attr{H5Acreate2(d, "unit", str.id, scalar.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    const char* text = unit.c_str();
    if (attr.id < 0 || H5Awrite(attr.id, str.id, &text) < 0) fail("cannot write the unit of " + name);
  };
  for (std::size_t i = 0; i < names.size(); ++i) addDataset(group.id, names[i], i < units.size() ? units[i] : "");
  addDataset(file_id_, "t", "s");
  // from here on readers see a consistent file at every flush
  if (H5Fstart_swmr_write(file_id_) < 0) fail("cannot start single-writer/multiple-reader mode");
  for (auto& b : buffer_) b.reserve(kChunkRows);
}

Hdf5SeriesWriter::~Hdf5SeriesWriter() {
  try {
    finish();
  } catch (const Error&) {
    // the error was reported by the append or flush that met it first
  }
  for (const hid_t d : datasets_) H5Dclose(d);
  if (file_id_ >= 0) H5Fclose(file_id_);
}

void Hdf5SeriesWriter::append(double t, const double* values) {
  const std::size_t n = datasets_.size() - 1;
  for (std::size_t i = 0; i < n; ++i) buffer_[i].push_back(values[i]);
  buffer_[n].push_back(t);
  if (buffer_[n].size() >= kChunkRows) finish();
}

void Hdf5SeriesWriter::finish() {
  const hsize_t rows = buffer_.back().size();
  if (rows == 0 || file_id_ < 0) return;
  const hsize_t start = static_cast<hsize_t>(on_disk_), end = start + rows;
  Id memory{H5Screate_simple(1, &rows, nullptr), H5Sclose};
  errno = 0;
  for (std::size_t i = 0; i < datasets_.size(); ++i) {
    bool ok = H5Dset_extent(datasets_[i], &end) >= 0;
    if (ok) {
      Id space{H5Dget_space(datasets_[i]), H5Sclose};
      ok = space.id >= 0 && H5Sselect_hyperslab(space.id, H5S_SELECT_SET, &start, nullptr, &rows, nullptr) >= 0 &&
           H5Dwrite(datasets_[i], H5T_NATIVE_DOUBLE, memory.id, space.id, H5P_DEFAULT, buffer_[i].data()) >= 0;
    }
    if (!ok) {
      const int err = errno ? errno : EIO;
      for (auto& b : buffer_) b.clear();
      throw Error("cannot write " + file_.string() + " (" + std::strerror(err) + "): it holds the " +
                  std::to_string(on_disk_) + " rows before");
    }
  }
  if (H5Fflush(file_id_, H5F_SCOPE_LOCAL) < 0) {
    const int err = errno ? errno : EIO;
    for (auto& b : buffer_) b.clear();
    throw Error("cannot write " + file_.string() + " (" + std::strerror(err) + "): it holds the " +
                std::to_string(on_disk_) + " rows before");
  }
  on_disk_ = static_cast<long>(end);
  for (auto& b : buffer_) b.clear();
}

Hdf5Series readHdf5Series(const std::filesystem::path& file) {
  quiet();
  const auto fail = [&](const std::string& what) -> void { throw Error(file.string() + ": " + what); };
  if (!std::filesystem::exists(file)) fail("not found");
  // as a SWMR reader: a file whose writer was killed still opens (it keeps its writing mark)
  Id f{H5Fopen(file.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) fail("not a readable HDF5 file");
  Hdf5Series s;
  const auto readVector = [&](hid_t where, const std::string& name, std::string* unit) {
    Id d{H5Dopen2(where, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (d.id < 0) fail("no dataset " + name);
    Id space{H5Dget_space(d.id), H5Sclose};
    if (H5Sget_simple_extent_ndims(space.id) != 1) fail(name + ": expected a vector");
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.id, &n, nullptr);
    std::vector<double> v(n);
    if (n > 0 && H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail(name + ": cannot read");
    if (unit && H5Aexists(d.id, "unit") > 0) {
      Id attr{H5Aopen(d.id, "unit", H5P_DEFAULT), H5Aclose};
      Id str{vlenString(), H5Tclose};
      char* text = nullptr;
      if (H5Aread(attr.id, str.id, &text) >= 0 && text) {
        *unit = text;
        Id sc{H5Screate(H5S_SCALAR), H5Sclose};
        H5Dvlen_reclaim(str.id, sc.id, H5P_DEFAULT, &text);
      }
    }
    return v;
  };
  Id group{H5Gopen2(f.id, "channels", H5P_DEFAULT), H5Gclose};
  if (group.id < 0) fail("no group /channels (not a Moonpool time series)");
  H5G_info_t info{};
  H5Gget_info(group.id, &info);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len = H5Lget_name_by_idx(group.id, ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) fail("cannot list /channels");
    std::string name(static_cast<std::size_t>(len), '\0');
    H5Lget_name_by_idx(group.id, ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, name.data(), name.size() + 1, H5P_DEFAULT);
    std::string unit;
    s.values.push_back(readVector(group.id, name, &unit));
    s.names.push_back(name);
    s.units.push_back(unit);
  }
  s.t = readVector(f.id, "t", nullptr);
  // a writer killed in the middle of a flush may leave the datasets of unequal length: the rows
  // every dataset holds are the whole ones
  std::size_t rows = s.t.size();
  for (const auto& v : s.values) rows = std::min(rows, v.size());
  s.t.resize(rows);
  for (auto& v : s.values) v.resize(rows);
  return s;
}

}  // namespace moonpool

#pragma once
// A run's time series as HDF5 (timeseries.h5): dataset /t [s] and one dataset per channel under
// /channels (in channel order, the link creation order), each a float64 vector with its unit as
// the string attribute "unit", chunked (512 rows) and compressed (shuffle + deflate 4).
// The file is written in HDF5's single-writer/multiple-reader mode: rows are buffered and written
// a whole chunk at a time (the last part chunk by finish()), the file flushed after each, so a
// run killed outright leaves every whole chunk of rows it filled. Such a file keeps HDF5's "open for
// writing" mark: open it as a SWMR reader (readHdf5Series does; h5py: swmr=True) or clear the mark
// with `h5clear -s` first. The whole rows are those every dataset holds (a
// writer killed in the middle of a flush may leave the datasets of unequal length).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace moonpool {

class Hdf5SeriesWriter {
 public:
  // Error when the file cannot be created
  Hdf5SeriesWriter(const std::filesystem::path& file, const std::vector<std::string>& names,
                   const std::vector<std::string>& units);
  ~Hdf5SeriesWriter();
  Hdf5SeriesWriter(const Hdf5SeriesWriter&) = delete;
  Hdf5SeriesWriter& operator=(const Hdf5SeriesWriter&) = delete;

  // buffer one row (one value per channel); writes a chunk when the buffer is full. Error when
  // the write fails (disk full): the file then holds the rows of the last successful write.
  void append(double t, const double* values);
  // write the buffered rows (the last, part chunk) and flush the file; Error as for append.
  // Rows appended after it go on filling (and rewrite) that part chunk.
  void finish();
  long rowsOnDisk() const { return on_disk_; }

 private:
  std::filesystem::path file_;
  std::int64_t file_id_ = -1;  // hid_t
  std::vector<std::int64_t> datasets_;  // the channels', then /t last
  std::vector<std::vector<double>> buffer_;  // per dataset, in datasets_ order
  long on_disk_ = 0;
};

// What a timeseries.h5 holds: the whole rows (the shortest dataset's length).
struct Hdf5Series {
  std::vector<std::string> names, units;
  std::vector<double> t;
  std::vector<std::vector<double>> values;  // values[channel][row]
};
// Error naming the file when it cannot be read or is not a Moonpool time series
Hdf5Series readHdf5Series(const std::filesystem::path& file);

}  // namespace moonpool

// The NetCDF classic header check: files libnetcdf writes pass in every classic format, and
// headers whose counts need more than the file holds are refused before libnetcdf sizes its
// tables from them.

#include "hydro/netcdf_header.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <fstream>
#include <string>

#include "../support/temp_files.hpp"
#include "hydro/capytaine_reader.hpp"
#include "hydro/wamit_reader.hpp"

namespace moonpool::hydro {
namespace {

namespace fs = std::filesystem;

void ok(int status) { ASSERT_EQ(status, NC_NOERR) << nc_strerror(status); }

// two dimensions, a global and a variable attribute of every width, two variables
void writeSound(const fs::path& file, int format) {
  int nc = 0, d[2] = {}, v = 0, w = 0;
  ok(nc_create(file.c_str(), NC_CLOBBER | format, &nc));
  ok(nc_def_dim(nc, "omega", 3, &d[0]));
  ok(nc_def_dim(nc, "radiating_dof", 6, &d[1]));
  ok(nc_put_att_text(nc, NC_GLOBAL, "capytaine_version", 5, "2.0.0"));
  const double g = 9.81;
  ok(nc_put_att_double(nc, NC_GLOBAL, "g", NC_DOUBLE, 1, &g));
  ok(nc_def_var(nc, "omega", NC_DOUBLE, 1, d, &v));
  const short s[3] = {1, 2, 3};
  ok(nc_put_att_short(nc, v, "flags", NC_SHORT, 3, s));
  ok(nc_def_var(nc, "added_mass", NC_FLOAT, 2, d, &w));
  ok(nc_enddef(nc));
  const double omega[3] = {0.5, 1.0, 1.5};
  ok(nc_put_var_double(nc, v, omega));
  ok(nc_close(nc));
}

std::string bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string refused(const fs::path& file) {
  try {
    checkClassicHeader(file);
  } catch (const HydroFileError& e) {
    return e.what();
  }
  return "";
}

TEST(NetcdfHeader, FilesLibnetcdfWritesPassInEveryClassicFormat) {
  test::TempFiles files("netcdf_header_sound");
  for (const int format : {0, NC_64BIT_OFFSET, NC_64BIT_DATA}) {
    const fs::path f = files.write("sound.nc", "");
    writeSound(f, format);
    EXPECT_EQ(refused(f), "") << "format " << format;
  }
}

TEST(NetcdfHeader, CountsBeyondTheFileAreRefusedNamingTheField) {
  test::TempFiles files("netcdf_header_bad");
  const std::string head = std::string("CDF\x01", 4) + be32(0);
  // 2^31 - 1 dimensions in a 20-byte file (what made libnetcdf ask for gigabytes)
  const fs::path dims = files.write("dims.nc", head + be32(0x0A) + be32(0x7FFFFFFF) + std::string(8, '\0'));
  const std::string e = refused(dims);
  EXPECT_NE(e.find("dims.nc: expected a NetCDF file, but its classic header is corrupt: dimensions: 2147483647 "
                   "declared, more than the file holds"),
            std::string::npos)
      << e;
  // one global attribute of 10^9 doubles
  const std::string attr = head + be32(0) + be32(0) + be32(0x0C) + be32(1) + be32(1) + std::string("g\0\0\0", 4) + be32(6) +
                           be32(1000000000) + std::string(16, '\0');
  EXPECT_NE(refused(files.write("attr.nc", attr)).find("an attribute's values: 1000000000 declared"), std::string::npos);
  // a name longer than the file
  const std::string name = head + be32(0x0A) + be32(1) + be32(0x10000000) + "omega";
  EXPECT_NE(refused(files.write("name.nc", name)).find("a dimension's name: 268435456 declared"), std::string::npos);
  // a list with a wrong tag
  EXPECT_NE(refused(files.write("tag.nc", head + be32(0x0B) + be32(1) + std::string(40, '\0'))).find("expected the list's tag 10"),
            std::string::npos);
  // a sound file cut inside its header
  const fs::path sound = files.write("sound.nc", "");
  writeSound(sound, 0);
  const fs::path cut = files.write("cut.nc", bytes(sound).substr(0, 60));
  EXPECT_NE(refused(cut).find("cut short"), std::string::npos) << refused(cut);
  // and the reader refuses it the same way, with a bad-input error
  EXPECT_THROW(readCapytaine(dims), HydroFileError);
}

TEST(NetcdfHeader, FilesThatAreNotClassicAreLeftToLibnetcdf) {
  test::TempFiles files("netcdf_header_other");
  EXPECT_EQ(refused(files.write("hdf5.nc", "\x89HDF\r\n\x1a\n" + std::string(100, '\xff'))), "");
  EXPECT_EQ(refused(files.write("text.nc", "omega, added_mass\n")), "");
  EXPECT_EQ(refused(files.write("empty.nc", "")), "");
}

}  // namespace
}  // namespace moonpool::hydro

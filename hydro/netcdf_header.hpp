#pragma once
// A NetCDF classic header (CDF-1, CDF-2 and CDF-5), checked before libnetcdf opens the file:
// libnetcdf sizes its tables from the header's counts (dimensions, attributes, variables, name
// lengths, attribute values) before it knows whether the file holds them, so a corrupt header of
// a few bytes can make it ask for gigabytes. Every count is checked here against the bytes left
// in the file. Other files (NetCDF-4, which is HDF5, or no NetCDF at all) are not looked at.

#include <filesystem>

namespace moonpool::hydro {

// Throws HydroFileError naming the file and the header field when a classic header declares more
// than the file holds (or is cut short); nothing for a sound header or a file that is not classic.
void checkClassicHeader(const std::filesystem::path& file);

}  // namespace moonpool::hydro

#pragma once
// Plots of a weather-window analysis through gnuplot (render::runProgram, no shell): Hs over the
// record with its limit and the workable starts shaded, and the workable start fraction per month.

#include <filesystem>
#include <vector>

#include "study/weather_windows.hpp"

namespace moonpool::study {

// Write out_dir/weather_hs.png and out_dir/weather_monthly.png; returns their paths. Throws Error
// when gnuplot is missing or fails (its temporary script and data are removed either way).
std::vector<std::filesystem::path> writeWeatherPlots(const std::filesystem::path& out_dir, const WeatherAnalysis& a);

}  // namespace moonpool::study

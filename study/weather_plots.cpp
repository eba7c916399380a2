#include "study/weather_plots.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "engine/error.hpp"
#include "render/gnuplot.hpp"

namespace moonpool::study {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::vector<fs::path> writeWeatherPlots(const fs::path& out_dir_in, const WeatherAnalysis& a) {
  const fs::path out_dir = fs::absolute(out_dir_in);
  const std::string tag = ".moonpool_weather_" + std::to_string(getpid());
  render::ScratchFiles temp;
  const fs::path series = out_dir / (tag + "_series.dat"), monthly = out_dir / (tag + "_monthly.dat"),
                 script = out_dir / (tag + ".gp");
  temp.paths = {series, monthly, script};
  const auto& s = a.record.samples;
  double hs_top = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::isfinite(s[i].hs)) hs_top = std::max(hs_top, s[i].hs);
    if (std::isfinite(a.hs_limit[i])) hs_top = std::max(hs_top, a.hs_limit[i]);
  }
  hs_top = hs_top > 0.0 ? 1.05 * hs_top : 1.0;
  {
    // t [s since 1970], Hs, limit, shade height at workable starts (NaN elsewhere)
    std::ofstream out(series, std::ios::binary);
    for (std::size_t i = 0; i < s.size(); ++i)
      out << s[i].t << " " << num(s[i].hs) << " " << num(a.hs_limit[i]) << " "
          << (a.workable_start[i] ? num(hs_top) : "NaN") << "\n";
    if (!out) throw Error("cannot write " + series.string());
  }
  {
    std::ofstream out(monthly, std::ios::binary);
    for (std::size_t k = 0; k + 1 < a.months.size(); ++k)
      out << k << " " << a.months[k].month << " " << num(a.months[k].workable_start_fraction) << "\n";
    if (!out) throw Error("cannot write " + monthly.string());
  }
  const fs::path hs_png = out_dir / "weather_hs.png", monthly_png = out_dir / "weather_monthly.png";
  const std::string title = a.record.file.filename().string();
  const double width_s = a.cadence_h * 3600.0;
  std::ofstream gp(script, std::ios::binary);
  gp << "set terminal pngcairo size 1400,480 noenhanced background '#ffffff' font 'sans,10'\n"
     << "set grid lc rgb '#dddddd'\nset key outside right top\n"
     << "set output " << render::gnuplotQuoted(hs_png.string()) << "\n"
     << "set title " << render::gnuplotQuoted(title + ": Hs, its limit and the workable starts (Tpop " +
                               num(a.cadence_h * static_cast<double>(a.records_per_tpop)) + " h)") << "\n"
     << "set xdata time\nset timefmt '%s'\nset format x '%Y-%m-%d'\nset xtics rotate by -30\n"
     << "set xrange ['" << s.front().t << "':'" << s.back().t << "']\n"
     << "set ylabel 'Hs [m]'\nset yrange [0:" << num(hs_top) << "]\n"
     << "set boxwidth " << num(width_s) << " absolute\n"
     << "plot " << render::gnuplotQuoted(series.string()) << " using 1:4 with boxes fs solid 0.35 noborder lc rgb '#2ca02c' title 'workable start', \\\n"
     << "     '' using 1:2 with lines lw 1 lc rgb '#1f77b4' title 'Hs', \\\n"
     << "     '' using 1:3 with lines lw 1 dt 2 lc rgb '#d62728' title 'limit (alpha x Hs_max)'\n"
     << "set output " << render::gnuplotQuoted(monthly_png.string()) << "\n"
     << "unset xdata\nset autoscale x\nset format x '%g'\nset xtics norotate\nset boxwidth 0.7 relative\n"
     << "set title " << render::gnuplotQuoted(title + ": workable start fraction per month") << "\n"
     << "set ylabel 'workable start fraction [-]'\nset yrange [0:1.05]\nset key off\n"
     << "plot " << render::gnuplotQuoted(monthly.string()) << " using 1:3:xtic(2) with boxes fs solid 0.6 lc rgb '#1f77b4'\n"
     << "set output\n";
  gp.close();
  if (!gp) throw Error("cannot write " + script.string());
  for (const fs::path& p : {hs_png, monthly_png}) {
    std::error_code ec;
    fs::remove(p, ec);
  }
  if (const std::string failed = render::runGnuplot(script); !failed.empty())
    throw Error("cannot make the weather plots: " + failed);
  return {hs_png, monthly_png};
}

}  // namespace moonpool::study

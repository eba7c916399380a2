// Weather windows on small records made here, with windows known by hand: workable starts over
// Tpop, missing records, the monthly table and waiting times, alpha, the heading interpolation,
// and the errors (a period outside the table, Tpop beyond 72 h).
#include "study/weather_windows.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/error.hpp"

namespace fs = std::filesystem;
using namespace moonpool;
using namespace moonpool::study;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// an hourly record from t0 with the given Hs (NaN: missing) at Tp 8 s
MetoceanRecord hourly(UnixTime t0, const std::vector<double>& hs, double dir = kNaN) {
  MetoceanRecord r;
  r.file = "site.csv";
  r.format = "CSV";
  for (std::size_t i = 0; i < hs.size(); ++i)
    r.samples.push_back({t0 + static_cast<UnixTime>(i) * 3600, hs[i], 8.0, dir, kNaN, kNaN, static_cast<int>(i) + 2});
  r.has_direction = std::isfinite(dir);
  return r;
}

// one heading, Hs_max 2 m at Tp 6-10 s
OperabilityTable flatTable(double hs_max = 2.0) {
  std::vector<OperabilityCell> cells;
  for (const double tp : {6.0, 10.0}) {
    OperabilityCell c;
    c.tp_s = tp;
    c.heading_deg = 0.0;
    c.hs_max_m = hs_max;
    cells.push_back(c);
  }
  return OperabilityTable(cells, "operability.csv");
}

const WindowStats& all(const WeatherAnalysis& a) { return a.months.back(); }

}  // namespace

TEST(WeatherWindows, WorkableStartsOfAKnownRecord) {
  // hours 0-11: calm 0-4, a storm at 5-6, calm 7-11; Tpop 3 h = 3 records
  const std::vector<double> hs = {1, 1, 1, 1, 1, 3, 3, 1, 1, 1, 1, 1};
  WeatherDef def;
  def.duration_h = 2.0;
  def.contingency_h = 1.0;
  const WeatherAnalysis a = analyzeWeather(hourly(unixTime(2020, 1, 1, 0, 0, 0), hs), flatTable(), std::nullopt, def);
  ASSERT_EQ(a.records_per_tpop, 3u);
  // starts 0-2 (0-4 calm) and 7-9 (7-11 calm); 10 and 11 run past the record's end
  const std::vector<bool> expected = {true, true, true, false, false, false, false, true, true, true, false, false};
  EXPECT_EQ(a.workable_start, expected);
  const WindowStats& w = all(a);
  EXPECT_EQ(w.month, "all");
  EXPECT_EQ(w.records, 12u);
  EXPECT_EQ(w.starts, 10u);
  EXPECT_EQ(w.workable_starts, 6u);
  EXPECT_DOUBLE_EQ(w.workable_start_fraction, 0.6);
  EXPECT_EQ(w.windows, 2u);
  // waits from starts 0-9: 0 0 0 4 3 2 1 0 0 0 -> mean 1.0 h; p90 of the sorted waits: 3 + 0.1 (4 - 3)
  EXPECT_DOUBLE_EQ(w.mean_wait_h, 1.0);
  EXPECT_NEAR(w.p90_wait_h, 3.1, 1e-12);
  EXPECT_EQ(w.unresolved_waits, 0u);
  bool alpha_note = false;
  for (const std::string& n : a.notes) alpha_note |= n.find("no alpha table given: alpha = 1") != std::string::npos;
  EXPECT_TRUE(alpha_note);
}

TEST(WeatherWindows, MissingRecordsAreNotWorkableAndSaidSo) {
  // hour 3 has no row at all, hour 6 has no Hs: starts over them are not workable
  MetoceanRecord r = hourly(unixTime(2020, 1, 1, 0, 0, 0), {1, 1, 1, 1, 1, 1, kNaN, 1, 1, 1});
  r.samples.erase(r.samples.begin() + 3);
  WeatherDef def;
  def.duration_h = 2.0;
  const WeatherAnalysis a = analyzeWeather(r, flatTable(), std::nullopt, def);
  ASSERT_EQ(a.record.samples.size(), 10u);  // the missing hour is a slot again
  const std::vector<bool> expected = {true, true, false, false, true, false, false, true, true, false};
  EXPECT_EQ(a.workable_start, expected);
  EXPECT_EQ(all(a).missing_records, 2u);
  bool said = false;
  for (const std::string& n : a.notes) said |= n.find("2 missing records count as not workable") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(WeatherWindows, MonthlyRowsAndUnresolvedWaits) {
  // 2020-01-31 22:00 to 2020-02-01 03:00; calm until 01:00, then rough to the end
  const WeatherAnalysis a = analyzeWeather(hourly(unixTime(2020, 1, 31, 22, 0, 0), {1, 1, 1, 1, 3, 3}), flatTable(),
                                           std::nullopt, WeatherDef{1.0, 0.0, std::nullopt});
  ASSERT_EQ(a.months.size(), 3u);
  EXPECT_EQ(a.months[0].month, "2020-01");
  EXPECT_EQ(a.months[0].records, 2u);
  EXPECT_DOUBLE_EQ(a.months[0].workable_start_fraction, 1.0);
  EXPECT_EQ(a.months[0].windows, 1u);
  EXPECT_EQ(a.months[1].month, "2020-02");
  EXPECT_EQ(a.months[1].records, 4u);
  EXPECT_DOUBLE_EQ(a.months[1].workable_start_fraction, 0.5);
  EXPECT_EQ(a.months[1].windows, 0u);  // the window began in January
  EXPECT_EQ(a.months[1].unresolved_waits, 2u);  // 02:00 and 03:00: no workable start after them
  EXPECT_DOUBLE_EQ(a.months[1].mean_wait_h, 0.0);
  EXPECT_EQ(all(a).windows, 1u);
}

TEST(WeatherWindows, AlphaScalesTheLimit) {
  // Hs 1.7 m against 2 m: workable with alpha 1, not with alpha 0.8 (limit 1.6 m)
  const AlphaTable alpha({24.0}, {1.0, 4.0}, {{0.8, 0.8}}, "alpha.csv");
  const MetoceanRecord r = hourly(unixTime(2020, 1, 1, 0, 0, 0), {1.7, 1.7, 1.5, 1.5});
  const WeatherAnalysis with = analyzeWeather(r, flatTable(), alpha, WeatherDef{1.0, 0.0, std::nullopt});
  EXPECT_EQ(with.workable_start, (std::vector<bool>{false, false, true, true}));
  EXPECT_DOUBLE_EQ(with.hs_limit[0], 1.6);
  EXPECT_DOUBLE_EQ(with.alpha[0], 0.8);
  const WeatherAnalysis without = analyzeWeather(r, flatTable(), std::nullopt, WeatherDef{1.0, 0.0, std::nullopt});
  EXPECT_EQ(without.workable_start, (std::vector<bool>{true, true, true, true}));
}

TEST(WeatherWindows, HeadingFromTheRecordAndTheVesselHeading) {
  // waves from the north on a vessel heading north (head seas) travel towards its stern: 180 deg;
  // from the east (starboard) towards port: 90 deg
  EXPECT_DOUBLE_EQ(sceneWaveHeadingDeg(0.0, 0.0), 180.0);
  EXPECT_DOUBLE_EQ(sceneWaveHeadingDeg(90.0, 0.0), 90.0);
  EXPECT_DOUBLE_EQ(sceneWaveHeadingDeg(270.0, 90.0), 0.0);  // following seas
  // head seas allow 3 m, beam seas 1 m
  std::vector<OperabilityCell> cells;
  for (const double tp : {6.0, 10.0}) {
    for (const auto& [h, hs] : {std::pair{90.0, 1.0}, std::pair{180.0, 3.0}}) {
      OperabilityCell c;
      c.tp_s = tp;
      c.heading_deg = h;
      c.hs_max_m = hs;
      cells.push_back(c);
    }
  }
  const OperabilityTable table(cells, "operability.csv");
  const MetoceanRecord r = hourly(unixTime(2020, 1, 1, 0, 0, 0), {2, 2, 2}, 0.0);  // from the north
  const WeatherAnalysis head = analyzeWeather(r, table, std::nullopt, WeatherDef{1.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(head.hs_limit[0], 3.0);
  EXPECT_TRUE(head.workable_start[0]);
  const WeatherAnalysis beam = analyzeWeather(r, table, std::nullopt, WeatherDef{1.0, 0.0, 270.0});
  EXPECT_DOUBLE_EQ(beam.hs_limit[0], 1.0);
  EXPECT_FALSE(beam.workable_start[0]);
  const WeatherAnalysis oblique = analyzeWeather(r, table, std::nullopt, WeatherDef{1.0, 0.0, 315.0});  // 135 deg
  EXPECT_DOUBLE_EQ(oblique.hs_limit[0], 2.0);
  // no vessel heading: the smallest over the headings, and the notes say so
  const WeatherAnalysis none = analyzeWeather(r, table, std::nullopt, WeatherDef{1.0, 0.0, std::nullopt});
  EXPECT_DOUBLE_EQ(none.hs_limit[0], 1.0);
}

TEST(WeatherWindows, BadInputNamesTheRecordLine) {
  MetoceanRecord r = hourly(unixTime(2020, 1, 1, 0, 0, 0), {1, 1, 1});
  r.samples[1].tp = 12.5;
  try {
    analyzeWeather(r, flatTable(), std::nullopt, WeatherDef{1.0, 0.0, std::nullopt});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("site.csv:3: Tp 12.5 s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("from 6 to 10 s"), std::string::npos) << e.what();
  }
  EXPECT_FALSE((WeatherDef{60.0, 13.0, std::nullopt}.validate().empty()));  // Tpop 73 h
  EXPECT_TRUE((WeatherDef{60.0, 12.0, std::nullopt}.validate().empty()));
  EXPECT_THROW(analyzeWeather(r, flatTable(), std::nullopt, WeatherDef{0.0, 1.0, std::nullopt}), Error);
}

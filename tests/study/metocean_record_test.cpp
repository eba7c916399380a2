// Metocean records: the real NDBC historical file's parsing against counts taken from the file
// itself, a realtime sample (newest first, MM, units line, 10-minute rows with waves every 30
// minutes), the plain CSV, and the errors on bad input.
#include "study/metocean_record.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/error.hpp"
#include "tests/support/temp_files.hpp"

namespace fs = std::filesystem;
using namespace moonpool;
using namespace moonpool::study;

namespace {

const test::TempFiles kFiles("metocean_test");

fs::path writeTemp(const std::string& name, const std::string& text) { return kFiles.write(name, text); }

// the message of the Error f throws
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const fs::path kNdbc = fs::path(MOONPOOL_SHARED_DIR) / "data/metocean/ndbc_44005_2012.txt";

}  // namespace

TEST(MetoceanRecord, CalendarTimes) {
  EXPECT_EQ(unixTime(1970, 1, 1, 0, 0, 0), 0);
  EXPECT_EQ(unixTime(2012, 1, 1, 0, 0, 0), 1325376000);  // date -u -d 2012-01-01 +%s
  EXPECT_EQ(unixTime(2012, 3, 1, 0, 0, 0) - unixTime(2012, 2, 28, 0, 0, 0), 2 * 86400);  // a leap year
  EXPECT_EQ(formatTime(unixTime(2012, 12, 14, 5, 50, 0)), "2012-12-14 05:50");
  EXPECT_EQ(formatMonth(unixTime(2011, 12, 31, 23, 50, 0)), "2011-12");
}

// Counts from the file (awk 'NR>1{n++; if($9==99.00)hs++; if($6==999)wd++} END{print n, hs, wd}'
// gives 8347 29 377; the row times step by one hour except at 9 gaps that miss 12 hours, from
// 2011-12-31 23:50 to 2012-12-14 05:50: 8359 hourly slots).
TEST(MetoceanRecord, NdbcHistoricalFileMatchesItsCounts) {
  if (!fs::exists(kNdbc)) GTEST_SKIP() << "no " << kNdbc << " (the shared metocean records are absent)";
  const MetoceanRecord r = readNdbc(kNdbc);
  EXPECT_EQ(r.format, "NDBC historical");
  ASSERT_EQ(r.samples.size(), 8347u);
  std::size_t no_waves = 0, no_wind_dir = 0, no_wind = 0;
  for (const MetoceanSample& s : r.samples) {
    no_waves += s.hasWaves() ? 0 : 1;
    no_wind_dir += std::isnan(s.wind_dir_from) ? 1 : 0;
    no_wind += std::isnan(s.wind_speed) ? 1 : 0;
  }
  EXPECT_EQ(no_waves, 29u);
  EXPECT_EQ(no_wind_dir, 377u);
  EXPECT_EQ(no_wind, 377u);
  EXPECT_FALSE(r.has_direction);  // MWD is 999 throughout
  // the first row: 2011 12 31 23 50 316 4.8 6.0 0.92 5.56 4.88 999 ...
  EXPECT_EQ(formatTime(r.samples[0].t), "2011-12-31 23:50");
  EXPECT_DOUBLE_EQ(r.samples[0].hs, 0.92);
  EXPECT_DOUBLE_EQ(r.samples[0].tp, 5.56);
  EXPECT_DOUBLE_EQ(r.samples[0].wind_speed, 4.8);
  EXPECT_DOUBLE_EQ(r.samples[0].wind_dir_from, 316.0);
  EXPECT_EQ(r.samples[0].line, 2);

  EXPECT_EQ(waveCadence(r), 3600);
  const MetoceanRecord g = resampleToWaveCadence(r);
  ASSERT_EQ(g.samples.size(), 8359u);
  std::size_t missing = 0;
  for (const MetoceanSample& s : g.samples) missing += s.hasWaves() ? 0 : 1;
  EXPECT_EQ(missing, 12u + 29u);
  EXPECT_EQ(formatTime(g.samples.back().t), "2012-12-14 05:50");
  // 2012-01-02 06:50 and 07:50 have no row (the README of the data names them)
  const auto at = [&](UnixTime t) { return g.samples[static_cast<std::size_t>((t - g.samples[0].t) / 3600)]; };
  EXPECT_FALSE(at(unixTime(2012, 1, 2, 6, 50, 0)).hasWaves());
  EXPECT_FALSE(at(unixTime(2012, 1, 2, 7, 50, 0)).hasWaves());
  EXPECT_TRUE(at(unixTime(2012, 1, 2, 8, 50, 0)).hasWaves());
  EXPECT_NE(g.notes.back().find("8347 rows -> 8359 records"), std::string::npos) << g.notes.back();
  EXPECT_NE(g.notes.back().find("41 records missing"), std::string::npos) << g.notes.back();
}

// The sample: 2024-05-01 04:00-11:50 every 10 min, newest first, the 09:10 row left out, waves at
// :10 and :40 (Hs 1.00 m + 0.05 m per half hour), the 07:40 waves MM.
TEST(MetoceanRecord, NdbcRealtimeSample) {
  const MetoceanRecord r = readMetoceanRecord(fs::path(MOONPOOL_TEST_DATA) / "ndbc_realtime_sample.txt");
  EXPECT_EQ(r.format, "NDBC realtime");
  ASSERT_EQ(r.samples.size(), 47u);
  EXPECT_EQ(formatTime(r.samples.front().t), "2024-05-01 04:00");  // reversed: oldest first
  EXPECT_EQ(r.samples.front().line, 49);
  EXPECT_TRUE(r.has_direction);
  EXPECT_EQ(waveCadence(r), 1800);
  const MetoceanRecord g = resampleToWaveCadence(r);
  ASSERT_EQ(g.samples.size(), 16u);  // 04:10 to 11:40 every 30 min
  EXPECT_EQ(formatTime(g.samples.front().t), "2024-05-01 04:10");
  EXPECT_DOUBLE_EQ(g.samples.front().hs, 1.00);
  EXPECT_DOUBLE_EQ(g.samples.front().tp, 8.0);
  EXPECT_DOUBLE_EQ(g.samples.front().wave_dir_from, 180.0);
  EXPECT_DOUBLE_EQ(g.samples.front().wind_speed, 5.1);  // the wind of the same row
  EXPECT_DOUBLE_EQ(g.samples.back().hs, 1.75);
  EXPECT_FALSE(g.samples[7].hasWaves());   // 07:40: MM
  EXPECT_FALSE(g.samples[10].hasWaves());  // 09:10: no row
  EXPECT_TRUE(g.samples[9].hasWaves());
  std::size_t missing = 0;
  for (const MetoceanSample& s : g.samples) missing += s.hasWaves() ? 0 : 1;
  EXPECT_EQ(missing, 2u);
  EXPECT_NE(g.notes.back().find("wave cadence of 30 min: 47 rows -> 16 records"), std::string::npos) << g.notes.back();
}

TEST(MetoceanRecord, CsvWithOptionalColumnsAndMissingValues) {
  const fs::path p = writeTemp("site.csv",
                               "time, hs, tp, wave_dir_from\n"
                               "2020-03-01T00:00Z, 1.2, 8.5, 270\n"
                               "2020-03-01T03:00, , 8.0, 265\n"
                               "2020-03-01 06:00:00, 1.4, nan, \n"
                               "2020-03-01T09:00, 1.5, 9.0, 280\n");
  const MetoceanRecord r = readMetoceanRecord(p);
  EXPECT_EQ(r.format, "CSV");
  ASSERT_EQ(r.samples.size(), 4u);
  EXPECT_EQ(r.samples[0].t, unixTime(2020, 3, 1, 0, 0, 0));
  EXPECT_DOUBLE_EQ(r.samples[0].wave_dir_from, 270.0);
  EXPECT_TRUE(std::isnan(r.samples[0].wind_speed));
  EXPECT_FALSE(r.samples[1].hasWaves());
  EXPECT_FALSE(r.samples[2].hasWaves());
  EXPECT_EQ(r.samples[3].line, 5);
  EXPECT_TRUE(r.has_direction);
  // waves at 00:00 and 09:00 only: the one interval between them sets the cadence
  EXPECT_EQ(waveCadence(r), 9 * 3600);
}

TEST(MetoceanRecord, BadInputNamesFileAndLine) {
  const fs::path no_hs = writeTemp("no_hs.txt", "#YY  MM DD hh mm WDIR WSPD DPD\n2012 01 01 00 50 300 5.0 8.0\n");
  EXPECT_NE(errorOf([&] { readNdbc(no_hs); }).find("no_hs.txt:1: no WVHT column"), std::string::npos);
  const fs::path no_tp = writeTemp("no_tp.csv", "time,hs\n2012-01-01T00:00,1.0\n");
  EXPECT_NE(errorOf([&] { readMetoceanCsv(no_tp); }).find("no_tp.csv:1: no 'tp' column"), std::string::npos);
  const fs::path back = writeTemp("back.txt",
                                  "YY  MM DD hh mm WVHT DPD\n2012 01 01 00 50 1.0 8.0\n2012 01 01 01 50 1.0 8.0\n"
                                  "2012 01 01 00 50 1.0 8.0\n");
  const std::string e = errorOf([&] { readNdbc(back); });
  EXPECT_NE(e.find("back.txt:4: time 2012-01-01 00:50 after 2012-01-01 01:50 at line 3: times go back and forth"),
            std::string::npos)
      << e;
  const fs::path back_csv = writeTemp("back.csv", "time,hs,tp\n2012-01-01T02:00,1,8\n2012-01-01T01:00,1,8\n");
  EXPECT_NE(errorOf([&] { readMetoceanCsv(back_csv); }).find("back.csv:3: time"), std::string::npos);
  const fs::path ragged = writeTemp("ragged.txt", "YY  MM DD hh mm WVHT DPD\n2012 01 01 00 50 1.0\n");
  EXPECT_NE(errorOf([&] { readNdbc(ragged); }).find("ragged.txt:2: expected 7 fields"), std::string::npos);
  const fs::path word = writeTemp("word.csv", "time,hs,tp\n2012-01-01T00:00,high,8\n");
  EXPECT_NE(errorOf([&] { readMetoceanCsv(word); }).find("word.csv:2: hs: expected a number"), std::string::npos);
  const fs::path typo = writeTemp("typo.csv", "time,hs,tp,wave_dir_form\n");
  EXPECT_NE(errorOf([&] { readMetoceanCsv(typo); }).find("did you mean 'wave_dir_from'"), std::string::npos);
  const fs::path one = writeTemp("one.csv", "time,hs,tp\n2012-01-01T00:00,1,8\n");
  EXPECT_NE(errorOf([&] { waveCadence(readMetoceanCsv(one)); }).find("fewer than two records"), std::string::npos);
}

// found by the fuzz target (tests/fuzz/metocean_record): a time field too large for an int, and a
// mistyped year that would have made millions of empty slots (seconds and a gigabyte)
TEST(MetoceanRecord, AFarOffTimeIsAnErrorNamingTheGapNotMillionsOfSlots) {
  const fs::path huge = writeTemp("huge.txt", "YY  MM DD hh mm WVHT DPD\n1e300 01 01 00 50 1.0 8.0\n");
  EXPECT_NE(errorOf([&] { readNdbc(huge); }).find("huge.txt:2: YY: expected a whole number"), std::string::npos);
  const fs::path year = writeTemp("year.csv",
                                  "time,hs,tp\n1006-01-01T00:00Z,1.2,8\n2012-01-01T01:00Z,1.3,8\n2012-01-01T02:00Z,1.3,8\n"
                                  "2012-01-01T03:00Z,1.3,8\n");
  const std::string e = errorOf([&] { resampleToWaveCadence(readMetoceanCsv(year)); });
  EXPECT_NE(e.find("year.csv: the record's 4 rows span"), std::string::npos) << e;
  EXPECT_NE(e.find("the largest gap is from 1006-01-01 00:00 (line 2) to 2012-01-01 01:00 (line 3): is a time wrong?"),
            std::string::npos)
      << e;
  // a record with a long gap but most slots present is resampled as before
  std::string text = "time,hs,tp\n";
  for (int d = 1; d <= 28; ++d)
    for (int h = 0; h < 24; ++h) text += "2012-02-" + std::string(d < 10 ? "0" : "") + std::to_string(d) + "T" +
                                         (h < 10 ? "0" : "") + std::to_string(h) + ":00Z,1,8\n";
  text += "2012-06-01T00:00Z,1,8\n";
  EXPECT_NO_THROW(resampleToWaveCadence(readMetoceanCsv(writeTemp("gap.csv", text))));
}

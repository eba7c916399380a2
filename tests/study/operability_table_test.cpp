// The operability table as the weather windows read it: interpolation in Tp and heading, empty
// cells, periods outside the table, and the errors on a malformed operability.csv.
#include "study/operability_table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "engine/error.hpp"
#include "tests/support/temp_files.hpp"

namespace fs = std::filesystem;
using namespace moonpool;
using namespace moonpool::study;

namespace {

const test::TempFiles kFiles("optable_test");

fs::path writeTemp(const std::string& name, const std::string& text) { return kFiles.write(name, text); }

const char* kHeader = "tp_s,heading_deg,hs_max_m,governing_criterion,margin,cases,seeds,note\n";

}  // namespace

TEST(OperabilityTable, InterpolatesInTpAndHeading) {
  const fs::path p = writeTemp("t.csv", std::string(kHeader) +
                                            "6,0,2.0,a,0.1,30,3,\n6,90,1.0,a,0.1,30,3,\n"
                                            "10,0,3.0,a,0.1,30,3,\n10,90,2.0,a,0.1,30,3,\n");
  const OperabilityTable t = OperabilityTable::read(p);
  EXPECT_DOUBLE_EQ(*t.hsLimit(6.0, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(*t.hsLimit(8.0, 0.0), 2.5);    // halfway in Tp
  EXPECT_DOUBLE_EQ(*t.hsLimit(8.0, 45.0), 2.0);   // halfway in both: (2 + 1 + 3 + 2) / 4
  EXPECT_DOUBLE_EQ(*t.hsLimit(6.0, 225.0), 1.5);  // around the circle: 90 -> 360 (= 0), halfway
  EXPECT_NEAR(*t.hsLimit(6.0, -45.0), 1.0 + 225.0 / 270.0, 1e-12);  // 315 deg: 225 of the 270 deg from 90 to 360
  EXPECT_DOUBLE_EQ(*t.hsLimit(10.0, std::nullopt), 2.0);  // no heading: the smallest over headings
  EXPECT_FALSE(t.hsLimit(5.9, 0.0));
  EXPECT_FALSE(t.hsLimit(10.1, 0.0));
}

TEST(OperabilityTable, EmptyCellAllowsNothingBesideIt) {
  const fs::path p = writeTemp("e.csv", std::string(kHeader) + "6,0,,a,-0.5,15,3,even the lowest\n8,0,2.0,a,0.1,30,3,\n"
                                                               "10,0,3.0,a,0.1,30,3,\n");
  const OperabilityTable t = OperabilityTable::read(p);
  EXPECT_DOUBLE_EQ(*t.hsLimit(6.0, std::nullopt), 0.0);
  EXPECT_DOUBLE_EQ(*t.hsLimit(7.0, std::nullopt), 0.0);
  EXPECT_DOUBLE_EQ(*t.hsLimit(8.0, std::nullopt), 2.0);
  EXPECT_DOUBLE_EQ(*t.hsLimit(9.0, std::nullopt), 2.5);
}

TEST(OperabilityTable, MalformedFilesNameFileAndLine) {
  const auto message = [](const fs::path& p) {
    try {
      OperabilityTable::read(p);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message(writeTemp("h.csv", "tp_s,heading_deg\n8,0\n")).find("h.csv:1: no column 'hs_max_m'"), std::string::npos);
  EXPECT_NE(message(writeTemp("n.csv", std::string(kHeader) + "8,0,two,a,0,1,1,\n")).find("n.csv:2: hs_max_m: expected a number"),
            std::string::npos);
  EXPECT_NE(message(writeTemp("d.csv", std::string(kHeader) + "8,0,1,a,0,1,1,\n8,0,2,a,0,1,1,\n"))
                .find("d.csv:3: a second row for Tp 8 s"),
            std::string::npos);
  EXPECT_NE(message(writeTemp("g.csv", std::string(kHeader) + "8,0,1,a,0,1,1,\n8,90,1,a,0,1,1,\n10,0,1,a,0,1,1,\n"))
                .find("no row for Tp 10 s at heading 90 deg"),
            std::string::npos);
  EXPECT_NE(message(writeTemp("s.csv", std::string(kHeader) + "8,0\n")).find("s.csv:2: expected a value in column 'hs_max_m'"),
            std::string::npos);
}

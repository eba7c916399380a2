// The alpha factor table: interpolation in Hs, the conservative Tpop row, and malformed tables.
#include "study/alpha_table.hpp"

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

const test::TempFiles kFiles("alpha_test");

fs::path writeTemp(const std::string& name, const std::string& text) { return kFiles.write(name, text); }

std::string message(const fs::path& p) {
  try {
    AlphaTable::read(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// illustrative values, not a standard's
const char* kTable =
    "# alpha against Tpop and design Hs\n"
    "tpop_h, 1, 2, 4\n"
    "12, 0.70, 0.75, 0.85\n"
    "24, 0.60, 0.70, 0.80   # second row\n"
    "72, 0.50, 0.60, 0.70\n";

}  // namespace

TEST(AlphaTable, LinearInHsAndTheNextLongerTpopRow) {
  const AlphaTable t = AlphaTable::read(writeTemp("a.csv", kTable));
  EXPECT_DOUBLE_EQ(t.alpha(12.0, 2.0), 0.75);
  EXPECT_DOUBLE_EQ(t.alpha(12.0, 3.0), 0.80);  // halfway between the 2 m and 4 m columns
  EXPECT_DOUBLE_EQ(t.alpha(12.0, 0.5), 0.70);  // below the first column: the first column
  EXPECT_DOUBLE_EQ(t.alpha(12.0, 6.0), 0.85);  // beyond the last: the last
  EXPECT_DOUBLE_EQ(t.alpha(6.0, 1.0), 0.70);   // Tpop up to 12 h
  EXPECT_DOUBLE_EQ(t.alpha(13.0, 1.0), 0.60);  // 13 h takes the 24 h row (alpha falls with Tpop)
  EXPECT_DOUBLE_EQ(t.alpha(72.0, 4.0), 0.70);
  EXPECT_THROW(t.alpha(80.0, 1.0), Error);
}

TEST(AlphaTable, MalformedTablesNameFileAndLine) {
  EXPECT_NE(message(writeTemp("h.csv", "hours, 1, 2\n12, 0.7, 0.8\n")).find("h.csv:1: expected the header 'tpop_h"),
            std::string::npos);
  EXPECT_NE(message(writeTemp("r.csv", "tpop_h, 1, 2\n12, 0.7\n")).find("r.csv:2: expected 3 values"), std::string::npos);
  EXPECT_NE(message(writeTemp("n.csv", "tpop_h, 1, 2\n12, 0.7, x\n")).find("n.csv:2: alpha: expected a number, got 'x'"),
            std::string::npos);
  EXPECT_NE(message(writeTemp("b.csv", "tpop_h, 1, 2\n12, 0.7, 1.2\n")).find("b.csv:2: alpha must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(message(writeTemp("o.csv", "tpop_h, 1, 2\n24, 0.7, 0.8\n12, 0.8, 0.9\n")).find("o.csv:3: tpop_h must be > 0 and increase"),
            std::string::npos);
  EXPECT_NE(message(writeTemp("c.csv", "tpop_h, 2, 1\n")).find("c.csv:1: the Hs of the columns must be > 0 and increasing"),
            std::string::npos);
  EXPECT_NE(message(writeTemp("e.csv", "tpop_h, 1\n")).find("no Tpop rows"), std::string::npos);
}

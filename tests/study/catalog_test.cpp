// The built-in studies: each one a user runs by name loads, expands to distinct cases, and quotes
// its published figures against cells that exist, so a misspelt cell cannot silently print no
// comparison.

#include <gtest/gtest.h>

#include <set>

#include "study/catalog.hpp"
#include "study/matrix.hpp"

namespace moonpool::study {
namespace {

TEST(Catalog, EveryBuiltInStudyLoadsAndQuotesExistingCells) {
  const std::vector<scene::CatalogEntry> studies = builtinStudies();
  ASSERT_GE(studies.size(), 8u);  // the seven tables of the seeds and the R4 sensitivity study
  for (const scene::CatalogEntry& entry : studies) {
    SCOPED_TRACE(entry.name);
    const StudyDef def = loadStudy(resolveStudy(entry.name));
    EXPECT_EQ(def.name, entry.name);
    const std::vector<CaseDef> cases = expandCases(def);
    ASSERT_FALSE(cases.empty());
    std::set<std::string> ids;
    for (const CaseDef& c : cases) ids.insert(c.id);
    EXPECT_EQ(ids.size(), cases.size()) << "two cases of one study resolve to the same scene and seed";
    std::set<std::string> metrics;
    for (const MetricDef& m : def.metrics) metrics.insert(m.name);
    for (const ReferenceDef& r : def.references) {
      EXPECT_TRUE(metrics.count(r.metric)) << "published figure of an uncollected metric " << r.metric;
      bool found = false;
      for (const CaseDef& c : cases) {
        bool all = true;
        for (const auto& [name, value] : r.cell) {
          bool match = false;
          for (const auto& [p, v] : c.params) match = match || (p == name && v == value);
          all = all && match;
        }
        found = found || all;
      }
      EXPECT_TRUE(found) << r.source << ": no case of the study has its cell";
    }
  }
}

}  // namespace
}  // namespace moonpool::study

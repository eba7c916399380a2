// The case matrix: product order, zipped and table axes, derived keys, seeds, and case ids that
// follow the resolved scene and seed.

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "engine/error.hpp"
#include "study/matrix.hpp"

namespace moonpool::study {
namespace {

const std::filesystem::path kData = std::filesystem::path(MOONPOOL_TEST_DATA) / "study";

std::filesystem::path write(const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "moonpool_matrix";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kData / "tiny_drop.yaml", dir / "tiny_drop.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "s.yaml") << "scene: tiny_drop.yaml\n" << text;
  return dir / "s.yaml";
}

TEST(Matrix, ProductInAxisOrderSeedsInnermost) {
  const std::vector<CaseDef> cases = expandCases(loadStudy(kData / "tiny.study.yaml"));
  ASSERT_EQ(cases.size(), 8u);  // 2 heights x 2 masses x 2 seeds
  EXPECT_EQ(cases[0].cell, "height=[0, 0, 1] mass=500 weight=4905");
  EXPECT_EQ(cases[1].cell, cases[0].cell);
  EXPECT_EQ(*cases[0].seed, 1u);
  EXPECT_EQ(*cases[1].seed, 2u);
  EXPECT_EQ(cases[2].cell, "height=[0, 0, 1] mass=1500 weight=14715");
  EXPECT_EQ(cases[4].cell, "height=[0, 0, 2] mass=500 weight=4905");
  EXPECT_EQ(cases[7].overrides, (std::vector<std::string>{"simulation.duration=0.4", "bodies.box.position=[0, 0, 2]",
                                                          "bodies.box.mass=1500"}));
  std::set<std::string> ids;
  for (const CaseDef& c : cases) ids.insert(c.id);
  EXPECT_EQ(ids.size(), cases.size());
  // expanding again gives the same ids
  EXPECT_EQ(expandCases(loadStudy(kData / "tiny.study.yaml"))[5].id, cases[5].id);
}

TEST(Matrix, ZipTableAndDerivedKeys) {
  const std::vector<CaseDef> cases = expandCases(loadStudy(write(R"(
axes:
  - name: sea
    columns: {hs: environment.gravity, tp: simulation.duration}
    rows:
      WS1: [9.8, 0.3]
      WS2: [9.7, 0.2]
  - zip:
      - {name: speed, key: bodies.box.mass, values: [100, 200, 400]}
      - {name: start, range: {from: 10, to: 30, step: 10}}
derived:
  - {name: stop, value: start + 16 / speed}
  - {key: output.interval, value: tp / 10}
)")));
  ASSERT_EQ(cases.size(), 6u);  // 2 rows x 3 zipped points, the scene's own seed
  EXPECT_FALSE(cases[0].seed);
  EXPECT_EQ(cases[5].cell, "sea=WS2 hs=9.7 tp=0.2 speed=400 start=30 stop=30.04");
  EXPECT_EQ(cases[5].overrides, (std::vector<std::string>{"environment.gravity=9.7", "simulation.duration=0.2",
                                                          "bodies.box.mass=400", "output.interval=0.02"}));
}

TEST(Matrix, CaseIdIsTheResolvedSceneAndSeed) {
  const auto scene = kData / "tiny_drop.yaml";
  const std::string a = caseId(scene, {"bodies.box.mass=10"}, 1);
  EXPECT_EQ(a.size(), 16u);
  EXPECT_EQ(a, caseId(scene, {"bodies.box.mass=10"}, 1));
  EXPECT_NE(a, caseId(scene, {"bodies.box.mass=10"}, 2));
  EXPECT_NE(a, caseId(scene, {"bodies.box.mass=11"}, 1));
  EXPECT_NE(caseId(scene, {}, std::nullopt), caseId(scene, {}, 1));
  // the same scene reached two ways is the same case: a later override replaces an earlier one
  EXPECT_EQ(a, caseId(scene, {"bodies.box.mass=3", "bodies.box.mass=10"}, 1));
  // where a value came from does not count, what it is does
  EXPECT_EQ(caseId(scene, {"simulation.dt=0.01"}, 1), caseId(scene, {}, 1));
}

TEST(Matrix, AnAxisThatSetsNothingIsAnError) {
  try {
    expandCases(loadStudy(write("axes:\n  - {name: x, values: [1, 2]}\n")));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("give the same scene and seed"), std::string::npos) << e.what();
  }
  // a derived value that cannot be computed names its key
  try {
    expandCases(loadStudy(write("axes:\n  - {name: x, key: bodies.box.mass, values: [0, 2]}\n"
                                "derived:\n  - {key: environment.gravity, value: 1 / x}\n")));
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("derived.0.value: '1 / x' is not a finite number"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace moonpool::study

// Study files are validated like scenes: file:line:column, key path, did-you-mean.

#include <gtest/gtest.h>

#include <fstream>

#include "engine/error.hpp"
#include "study/study_def.hpp"

namespace moonpool::study {
namespace {

const std::filesystem::path kData = std::filesystem::path(MOONPOOL_TEST_DATA) / "study";

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "moonpool_study_def";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kData / "tiny_drop.yaml", dir / "tiny_drop.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const auto file = dir / name;
  std::ofstream(file) << "scene: tiny_drop.yaml\n" << text;
  return file;
}

std::string error(const std::string& text) {
  try {
    loadStudy(write("bad.yaml", text));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(StudyDef, ReadsEveryPart) {
  const StudyDef d = loadStudy(kData / "tiny.study.yaml", {"environment.gravity=9.8"});
  EXPECT_EQ(d.name, "tiny");
  EXPECT_EQ(d.scene.filename(), "tiny_drop.yaml");
  EXPECT_EQ(d.overrides, (std::vector<std::string>{"simulation.duration=0.4", "environment.gravity=9.8"}));
  ASSERT_EQ(d.axes.size(), 2u);
  EXPECT_EQ(d.axes[0].points[1].sets.front(), (std::pair<std::string, std::string>{"bodies.box.position", "[0, 0, 2]"}));
  ASSERT_EQ(d.axes[1].points.size(), 2u);
  EXPECT_EQ(d.axes[1].points[1].label, "1500");
  ASSERT_EQ(d.derived.size(), 1u);
  EXPECT_EQ(d.derived[0].name, "weight");
  EXPECT_EQ(*d.seeds, (std::vector<unsigned long long>{1, 2}));
  ASSERT_EQ(d.metrics.size(), 2u);
  EXPECT_EQ(d.metrics[1].path, "channels.box.z.min");
  ASSERT_EQ(d.tables.size(), 1u);
  EXPECT_EQ(d.tables[0].rows, "mass");
  EXPECT_TRUE(isStudyFile(kData / "tiny.study.yaml"));
  EXPECT_FALSE(isStudyFile(kData / "tiny_drop.yaml"));
}

TEST(StudyDef, TablesZipsAndSeedCounts) {
  const StudyDef d = loadStudy(write("t.yaml", R"(
axes:
  - name: sea
    columns: {hs: environment.waves.hs, tp: environment.waves.tp, note: ""}
    rows:
      WS1: [0.5, 10, calm]
      WS2: [1.0, 8, rough]
  - zip:
      - {name: speed, key: a.b, values: [0.1, 0.2, 0.3]}
      - {name: stop, key: a.c, range: {from: 10, to: 30, step: 10}}
seeds: {first: 5, count: 3}
)"));
  ASSERT_EQ(d.axes.size(), 2u);
  const AxisPoint& ws2 = d.axes[0].points[1];
  EXPECT_EQ(ws2.label, "WS2");
  EXPECT_EQ(ws2.sets, (std::vector<std::pair<std::string, std::string>>{{"environment.waves.hs", "1.0"},
                                                                        {"environment.waves.tp", "8"}}));
  EXPECT_EQ(ws2.numbers.at("tp"), 8.0);
  EXPECT_EQ(ws2.params.back(), (std::pair<std::string, std::string>{"note", "rough"}));
  EXPECT_EQ(d.axes[1].name, "speed+stop");
  ASSERT_EQ(d.axes[1].points.size(), 3u);
  EXPECT_EQ(d.axes[1].points[2].label, "0.3/30");
  EXPECT_EQ(*d.seeds, (std::vector<unsigned long long>{5, 6, 7}));
}

TEST(StudyDef, ErrorsNameFileLineKeyAndSuggest) {
  std::string e = error("axse: []\n");
  EXPECT_NE(e.find("bad.yaml:2:1: axse: unknown key (did you mean 'axes'?)"), std::string::npos) << e;
  e = error("axes:\n  - {name: hs, key: a.b, vaules: [1]}\n");
  EXPECT_NE(e.find("axes.hs"), std::string::npos) << e;
  EXPECT_NE(e.find("values: or range:"), std::string::npos) << e;
  e = error("axes:\n  - {name: hs, key: a.b, values: [1], range: {from: 1, to: 2, step: 1}}\n");
  EXPECT_NE(e.find("one of them"), std::string::npos) << e;
  e = error("axes:\n  - {name: hs, key: a.b, range: {from: 2, to: 1, step: 1}}\n");
  EXPECT_NE(e.find("bad.yaml:3:47: axes.hs.range.to: must be >= from (got 1)"), std::string::npos) << e;
  e = error("axes:\n  - zip:\n    - {name: a, key: a, values: [1, 2]}\n    - {name: b, key: b, values: [1]}\n");
  EXPECT_NE(e.find("same number of values"), std::string::npos) << e;
  e = error("axes:\n  - {name: tp, key: a, values: [8]}\nderived:\n  - {key: b, value: tpp * 2}\n");
  EXPECT_NE(e.find("derived.0.value: 'tpp' is not a numeric axis or earlier derived name (did you mean 'tp'?)"),
            std::string::npos)
      << e;
  e = error("axes:\n  - {name: tp, key: a, values: [8]}\nderived:\n  - {key: b, value: 'tp *'}\n");
  EXPECT_NE(e.find("derived.0.value: expression ends early"), std::string::npos) << e;
  e = error("axes:\n  - {name: tp, key: a, values: [8]}\n  - {name: tp, key: b, values: [1]}\n");
  EXPECT_NE(e.find("used twice"), std::string::npos) << e;
  e = error("axes:\n  - {name: status, key: a, values: [8]}\n");
  EXPECT_NE(e.find("a column of the results"), std::string::npos) << e;
  e = error("seeds: [1, 1]\n");
  EXPECT_NE(e.find("seeds: a seed appears twice"), std::string::npos) << e;
  e = error("axes:\n  - {name: tp, key: a, values: [8]}\ncollect: {m: channels.x.max}\n"
            "tables:\n  - {name: t, rows: tpp}\n");
  EXPECT_NE(e.find("tables.t.rows: 'tpp' is none of tp, statistic, metric (did you mean 'tp'?)"), std::string::npos)
      << e;
  e = error("collect: {m: channels.x.max}\nplots:\n  - {metric: mm, x: tp}\n");
  EXPECT_NE(e.find("plots.0.metric: 'mm' is none of m"), std::string::npos) << e;
  try {
    std::ofstream(write("noscene.yaml", "")) << "name: x\n";
    loadStudy(std::filesystem::temp_directory_path() / "moonpool_study_def" / "noscene.yaml");
    ADD_FAILURE();
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("a study needs scene:"), std::string::npos) << err.what();
  }
  e = error("scene_x: 1\n");
  EXPECT_NE(e.find("did you mean"), std::string::npos) << e;
}

TEST(StudyDef, UnknownBuiltInSceneIsNamed) {
  const auto dir = std::filesystem::temp_directory_path() / "moonpool_study_def";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "scene: r1_lift_of\n";
  try {
    loadStudy(dir / "s.yaml");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:1:8: scene:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'r1_lift_off'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace moonpool::study

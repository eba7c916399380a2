// The generated reference pages of docs/: the readers' key log, the merge of the hand-written
// source with what was recorded, and the committed pages against the code.

#include "scenes/reference.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "engine/error.hpp"
#include "scenes/scene.hpp"

namespace moonpool::scene {
namespace {

namespace fs = std::filesystem;

class Reference : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("moonpool_reference_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

const char* kScene = R"(simulation: {dt: 0.02, duration: 1}
bodies:
  - name: crate
    mass_t: 2
    shapes: [{type: box, size: [1, 1, 1]}]
  - name: drum
    mass: 500
    shapes: [{type: cylinder, radius: 0.5, length: 1}]
)";

TEST_F(Reference, TheLogRecordsEveryKeyAskedWithItsTypeAndDefault) {
  const fs::path f = write("s.yaml", kScene);
  KeyLog log;
  loadScene(f);
  const Recorded keys = log.keys();
  // list items by <name> when they are named, by <i> otherwise
  ASSERT_TRUE(keys.count("bodies.<name>.mass_t"));
  EXPECT_EQ(keys.at("bodies.<name>.mass_t").types, std::set<std::string>{"number"});
  ASSERT_TRUE(keys.count("bodies.<name>.shapes.<i>.size"));
  EXPECT_EQ(keys.at("bodies.<name>.shapes.<i>.size").types, std::set<std::string>{"[x, y, z]"});
  // a key asked for only in one branch (a cylinder's length) is recorded when a scene reaches it
  EXPECT_TRUE(keys.count("bodies.<name>.shapes.<i>.length"));
  ASSERT_TRUE(keys.count("simulation.dt"));
  EXPECT_EQ(keys.at("simulation.dt").defaults, std::set<std::string>{"0.01"});
  ASSERT_TRUE(keys.count("bodies.<name>.kind"));
  EXPECT_EQ(keys.at("bodies.<name>.kind").types, std::set<std::string>{"one of dynamic, static"});
  EXPECT_EQ(keys.at("bodies.<name>.kind").defaults, std::set<std::string>{"dynamic"});
  // a quantity in two units is two keys; an accessor built on another records once, as itself
  EXPECT_TRUE(keys.count("bodies.<name>.mass"));
  EXPECT_EQ(keys.at("bodies.<name>.position").types, std::set<std::string>{"[x, y, z]"});
  EXPECT_EQ(keys.at("bodies.<name>.position").defaults, std::set<std::string>{"[0, 0, 0]"});
  // no concrete names or indices leak into the patterns
  for (const auto& [k, v] : keys) {
    EXPECT_EQ(k.find("crate"), std::string::npos) << k;
    EXPECT_EQ(k.find(".0."), std::string::npos) << k;
  }
}

TEST_F(Reference, NothingIsRecordedWithoutAnOpenLogAndErrorsAreUnchanged) {
  const fs::path f = write("s.yaml", kScene);
  loadScene(f);  // no log open
  {
    KeyLog log;
    EXPECT_TRUE(log.keys().empty());
  }
  const fs::path bad = write("bad.yaml", std::string(kScene) + "    mas: 3\n");
  std::string plain, logged;
  try {
    loadScene(bad);
  } catch (const Error& e) {
    plain = e.what();
  }
  try {
    KeyLog log;
    loadScene(bad);
  } catch (const Error& e) {
    logged = e.what();
  }
  EXPECT_NE(plain.find("bodies.drum.mas: unknown key (did you mean 'mass'?)"), std::string::npos) << plain;
  EXPECT_EQ(plain, logged);
}

TEST_F(Reference, TheMergeAddsTypeAndDefaultAndNamesWhatIsMissingOnEitherSide) {
  Recorded recorded;
  recorded["simulation.dt"] = {{"number"}, {"0.01"}};
  recorded["simulation.new_key"] = {{"true/false"}, {"false"}};
  const std::string source =
      "# Keys\n\nProse stays.\n\n| key | unit | meaning |\n|---|---|---|\n"
      "| `simulation.dt` | s | internal step, `a \\| b` kept |\n"
      "| `simulation.gone` | – | a key nobody reads |\n\nMore prose.\n";
  const ReferencePage page = mergeReference(source, "docs/src/x.md", recorded, sceneKeysKind());
  EXPECT_NE(page.text.find("Prose stays.\n"), std::string::npos);
  EXPECT_NE(page.text.find("| key | type | default | unit | meaning |\n|---|---|---|---|---|\n"), std::string::npos);
  EXPECT_NE(page.text.find("| `simulation.dt` | number | `0.01` | s | internal step, `a \\| b` kept |\n"),
            std::string::npos)
      << page.text;
  EXPECT_EQ(page.text.find("simulation.gone"), std::string::npos);
  EXPECT_NE(page.text.find("More prose.\n"), std::string::npos);
  ASSERT_EQ(page.problems.size(), 2u);
  // a documented key no reader asks for: the source's line
  EXPECT_NE(page.problems[0].find("docs/src/x.md:8: `simulation.gone` is documented"), std::string::npos)
      << page.problems[0];
  // an accepted key without documentation: where to add which row
  EXPECT_NE(page.problems[1].find("`simulation.new_key` (true/false, default `false`)"), std::string::npos)
      << page.problems[1];
  // after the last row of its section, the one sharing most of its path
  EXPECT_NE(page.problems[1].find("add the row `| `simulation.new_key` | <unit> | <meaning> |` to docs/src/x.md after "
                                  "line 8 (`simulation.gone`), then run ./moonpool docs"),
            std::string::npos)
      << page.problems[1];
}

TEST_F(Reference, AnUndocumentedKeyGoesAfterTheRowSharingMostOfItsPath) {
  Recorded recorded;
  for (const char* k : {"bodies.<name>.mass", "bodies.<name>.shapes.<i>.size", "bodies.<name>.shapes.<i>.radius",
                        "name", "seed", "simulation.dt", "wires.<name>.length"})
    recorded[k] = {{"number"}, {""}};
  const std::string source =
      "| key | unit | meaning |\n|---|---|---|\n"
      "| `name` | – | name |\n"
      "| `bodies.<name>.mass` | kg | mass |\n"
      "| `bodies.<name>.shapes.<i>.size` | m | size |\n"
      "| `simulation.dt` | s | step |\n";
  const ReferencePage page = mergeReference(source, "docs/src/x.md", recorded, sceneKeysKind());
  ASSERT_EQ(page.problems.size(), 3u);
  EXPECT_NE(page.problems[0].find("`bodies.<name>.shapes.<i>.radius` | <unit> | <meaning> |` to docs/src/x.md after "
                                  "line 5 (`bodies.<name>.shapes.<i>.size`)"),
            std::string::npos)
      << page.problems[0];
  // a top-level key: after the last top-level row
  EXPECT_NE(page.problems[1].find("`seed` | <unit> | <meaning> |` to docs/src/x.md after line 3 (`name`)"),
            std::string::npos)
      << page.problems[1];
  // a new section: no row to follow
  EXPECT_NE(page.problems[2].find("`wires.<name>.length` | <unit> | <meaning> |` to a `| key | unit | meaning |` "
                                  "table of docs/src/x.md, then"),
            std::string::npos)
      << page.problems[2];
}

}  // namespace
}  // namespace moonpool::scene

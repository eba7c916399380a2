// The `mooring:` scene key read into a MooringDef, with the weight in water from mass and
// diameter, and errors that name the key.

#include "scenes/mooring.hpp"

#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "scenes/scene_tree.hpp"

namespace moonpool::scene {
namespace {

station::MooringDef read(const std::string& yaml, double rho = 1025.0, double g = 9.81) {
  const Node root = parseText(yaml, Origin{"moored.yaml", 1, 1});
  Reader r(*root.find("mooring"), "mooring");
  return readMooring(r, rho, g);
}

std::string errorOf(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SceneMooring, ReadsCatenaryLinesWithTheirWeightInWater) {
  // the OC3 spar's line (Jonkman 2010): 77.7066 kg/m, 0.09 m, in 1025 kg/m^3 at g = 9.80665
  // weighs 698.094 N/m in water
  const auto def = read(R"(mooring:
  lines:
    - name: line1
      body: spar
      fairlead: [5.2, 0, -70]
      anchor: [853.87, 0, -320]
      length: 902.2
      mass_per_length: 77.7066
      diameter: 0.09
      EA: 384.243e6
    - name: line2
      body: spar
      fairlead: [-2.6, 4.5, -70]
      anchor: [-426.9, 739.5, -320]
      pretension_horizontal: 7.4e5
      weight_in_water: 698.094
      EA: 384.243e6
)",
                        1025.0, 9.80665);
  ASSERT_EQ(def.lines.size(), 2u);
  const station::MooringLineDef& a = def.lines[0];
  EXPECT_EQ(a.name, "line1");
  EXPECT_EQ(a.body, "spar");
  EXPECT_TRUE(a.anchor_body.empty());
  EXPECT_EQ(a.p_BF, Vec3(5.2, 0, -70));
  EXPECT_EQ(a.p_A, Vec3(853.87, 0, -320));
  EXPECT_DOUBLE_EQ(*a.length, 902.2);
  EXPECT_FALSE(a.pretension_horizontal);
  EXPECT_NEAR(a.w, 698.094, 5e-3);  // the published value is rounded to 1e-3 N/m
  EXPECT_DOUBLE_EQ(a.EA, 384.243e6);
  const station::MooringLineDef& b = def.lines[1];
  EXPECT_FALSE(b.length);
  EXPECT_DOUBLE_EQ(*b.pretension_horizontal, 7.4e5);
  EXPECT_DOUBLE_EQ(b.w, 698.094);
}

TEST(SceneMooring, ReadsALinearStiffness) {
  const auto def = read(R"(mooring:
  linear:
    - body: barge
      reference: [0, 0, -5]
      stiffness: [[4e4, 0, 0, 0, 0, 0], [0, 5e4, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0],
                  [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 1e7]]
      pretension: [1e5, 0, 0, 0, 0, 0]
)");
  ASSERT_EQ(def.linear.size(), 1u);
  EXPECT_EQ(def.linear[0].body, "barge");
  EXPECT_EQ(def.linear[0].p_BR, Vec3(0, 0, -5));
  EXPECT_EQ(def.linear[0].K(1, 1), 5e4);
  EXPECT_EQ(def.linear[0].K(5, 5), 1e7);
  EXPECT_EQ(def.linear[0].K.sum(), 4e4 + 5e4 + 1e7);
  EXPECT_EQ(def.linear[0].F0(0), 1e5);
}

const char* kLine = R"(mooring:
  lines:
    - name: l1
      body: spar
      fairlead: [5, 0, -70]
      anchor: [850, 0, -320]
)";

TEST(SceneMooring, ErrorsNameTheKey) {
  // length and pretension together
  std::string e = errorOf(std::string(kLine) + "      length: 900\n      pretension_horizontal: 1e6\n"
                                               "      weight_in_water: 700\n");
  EXPECT_NE(e.find("mooring.lines.l1.pretension_horizontal"), std::string::npos) << e;
  // neither
  e = errorOf(std::string(kLine) + "      weight_in_water: 700\n");
  EXPECT_NE(e.find("length"), std::string::npos) << e;
  // no weight at all
  e = errorOf(std::string(kLine) + "      length: 900\n");
  EXPECT_NE(e.find("weight_in_water"), std::string::npos) << e;
  // a line that would float
  e = errorOf(std::string(kLine) + "      length: 900\n      mass_per_length: 5\n      diameter: 0.1\n");
  EXPECT_NE(e.find("mooring.lines.l1.diameter"), std::string::npos) << e;
  // a misspelt key, with its line and a suggestion
  e = errorOf(std::string(kLine) + "      length: 900\n      weight_in_water: 700\n      EA: 1e9\n      fairled: [0, 0, 0]\n");
  EXPECT_NE(e.find("moored.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'fairlead'"), std::string::npos) << e;
  // a definition problem at its key
  e = errorOf(std::string(kLine) + "      length: 900\n      weight_in_water: 700\n      EA: -1\n");
  EXPECT_NE(e.find("mooring.lines.l1.EA"), std::string::npos) << e;
  // a linear stiffness of the wrong shape
  e = errorOf("mooring:\n  linear:\n    - body: b\n      stiffness: [[1, 2, 3, 4, 5, 6]]\n");
  EXPECT_NE(e.find("mooring.linear.0.stiffness"), std::string::npos) << e;
  // a name used twice
  e = errorOf(std::string(kLine) + "      length: 900\n      weight_in_water: 700\n" +
              "    - {name: l1, body: spar, anchor: [0, 850, -320], length: 900, weight_in_water: 700}\n");
  EXPECT_NE(e.find("used twice"), std::string::npos) << e;
}

}  // namespace
}  // namespace moonpool::scene

#include "scenes/couplings.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/error.hpp"
#include "scenes/operations.hpp"

namespace moonpool::scene {
namespace {

Node tree(const std::string& text) { return parseText(text, Origin{"scene.yaml", 1, 1}); }

crane::CouplingsDef couplings(const std::string& text) {
  const Node root = tree(text);
  Reader r(root, "");
  Reader c = r.map("couplings");
  return readCouplings(c);
}

// the text as a scene file, so that errors carry its lines
std::string errorOf(const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("moonpool_couplings_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "scene.yaml";
  std::ofstream(file) << text;
  std::string what;
  try {
    const Node root = loadTree(file);
    Reader r(root, "");
    Reader c = r.map("couplings");
    readCouplings(c);
  } catch (const Error& e) {
    what = e.what();
  }
  std::filesystem::remove_all(dir);
  return what;
}

TEST(CouplingsKeys, EveryKindIsRead) {
  const crane::CouplingsDef d = couplings(R"(couplings:
  docking_cones:
    - {name: cone1, pin_body: jacket, pin: [1, 2, -3], cone_body: pile, bottom: [0, 0, 5], capture_length: 2,
       mouth_radius: 0.5, bottom_radius: 0.05, curve: [[0, 0], [0.1, 1.0e5]], damping: 2.0e4}
  grippers:
    - {name: grip, body_a: vessel, point_a: [3, 0, 10], body_b: pile, stiffness: 2.0e6, damping: 1.0e5, engaged: false}
  bumpers:
    - {name: fender, body_a: jacket, points: [[1, 0, 0], [2, 0, 0]], body_b: barge, surface_point: [0, 0, 4],
       normal: [0, 1, 0], axis: [1, 0, 0], half_lengths: [5, 2], stiffness: 3.0e5, damping: 1.0e4}
    - {name: ball, body_a: a, point_a: [0, 0, 1], body_b: b, surface: point, radius: 0.3}
  lifting_arms:
    - {name: arm1, support_body: vessel, support_point: [10, 5, 20], module_body: topside, contact_point: [0, 5, -2],
       stiffness: 5.0e7, lateral_stiffness: 1.0e6}
  springs:
    - {name: tether, point_a: [0, 0, 100], body_b: jacket, rest_length: 90, stiffness: 1.0e5, mode: tension_only}
  sea_fastenings:
    - {name: seafastening_1, body_a: barge, body_b: jacket, damping_ratio: 0.5}
)");
  ASSERT_EQ(d.docking_cones.size(), 1u);
  const auto& c = d.docking_cones[0];
  EXPECT_EQ(c.pin_body, "jacket");
  EXPECT_EQ(c.p_AP, Vec3(1, 2, -3));
  EXPECT_EQ(c.p_BC, Vec3(0, 0, 5));
  EXPECT_EQ(c.curve.points.size(), 2u);
  EXPECT_DOUBLE_EQ(c.curve.points[1].second, 1e5);
  EXPECT_DOUBLE_EQ(c.mouth_radius, 0.5);
  EXPECT_DOUBLE_EQ(c.damping, 2e4);
  ASSERT_EQ(d.grippers.size(), 1u);
  EXPECT_FALSE(d.grippers[0].engaged);
  EXPECT_TRUE(d.grippers[0].body_a == "vessel" && d.grippers[0].p_BG == Vec3::Zero());
  ASSERT_EQ(d.bumpers.size(), 2u);
  EXPECT_EQ(d.bumpers[0].points_A.size(), 2u);
  EXPECT_DOUBLE_EQ(d.bumpers[0].half_length_v, 2.0);
  EXPECT_EQ(d.bumpers[1].surface, crane::BumperSurface::Point);
  EXPECT_EQ(d.bumpers[1].points_A.at(0), Vec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(d.lifting_arms.at(0).stiffness, 5e7);
  EXPECT_EQ(d.springs.at(0).mode, crane::SpringMode::TensionOnly);
  EXPECT_TRUE(d.springs.at(0).body_a.empty());  // fixed in W
  EXPECT_DOUBLE_EQ(d.sea_fastenings.at(0).damping_ratio, 0.5);
  EXPECT_DOUBLE_EQ(d.sea_fastenings.at(0).stiffness, 0.0);  // automatic
}

TEST(CouplingsKeys, SoilGridSharesTheStiffnessPerArea) {
  // a 4 m x 2 m bottom face in 4 x 2 cells: 1 m^2 per point
  const crane::CouplingsDef d = couplings(R"(couplings:
  bumpers:
    - name: soil
      body_a: manifold
      grid: {center: [0, 0, -1.5], size: [4, 2], count: [4, 2]}
      body_b: seabed
      stiffness_per_area: 2.0e6
      damping_per_area: 1.0e4
)");
  const auto& b = d.bumpers.at(0);
  ASSERT_EQ(b.points_A.size(), 8u);
  EXPECT_EQ(b.points_A.front(), Vec3(-1.5, -0.5, -1.5));
  EXPECT_EQ(b.points_A.back(), Vec3(1.5, 0.5, -1.5));
  EXPECT_DOUBLE_EQ(b.stiffness, 2e6);
  EXPECT_DOUBLE_EQ(b.damping, 1e4);
}

TEST(CouplingsKeys, ErrorsNameTheFileLineAndKey) {
  const std::string unknown = errorOf("couplings:\n  springs:\n    - {name: s, body_b: x, stifness: 3}\n");
  EXPECT_NE(unknown.find("scene.yaml:3"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("couplings.springs.s.stifness: unknown key (did you mean 'stiffness'?)"), std::string::npos)
      << unknown;
  const std::string both =
      errorOf("couplings:\n  springs:\n    - {name: s, body_b: x, stiffness: 3, curve: [[0, 0], [1, 1]]}\n");
  EXPECT_NE(both.find("give stiffness or curve, not both"), std::string::npos) << both;
  const std::string curve = errorOf("couplings:\n  bumpers:\n    - {name: b, body_a: x, curve: [[0, 0], [0, 1]]}\n");
  EXPECT_NE(curve.find("couplings.bumpers.b.curve: x must increase"), std::string::npos) << curve;
  const std::string twice = errorOf(
      "couplings:\n  springs: [{name: s, body_b: x}]\n  grippers: [{name: s, body_b: x}]\n");
  EXPECT_NE(twice.find("the name 's' is used twice"), std::string::npos) << twice;
  const std::string kind = errorOf("couplings:\n  springs: [{name: s, body_b: x, mode: tension_onl}]\n");
  EXPECT_NE(kind.find("did you mean 'tension_only'"), std::string::npos) << kind;
  const std::string soil = errorOf("couplings:\n  bumpers: [{name: b, body_a: x, stiffness_per_area: 1}]\n");
  EXPECT_NE(soil.find("stiffness_per_area: needs grid"), std::string::npos) << soil;
}

std::vector<crane::ActionDef> operation(const std::string& text) {
  const Node root = tree(text);
  Reader r(root, "");
  return readOperation(r, "operation");
}

std::string operationError(const std::string& text) {
  try {
    operation(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(OperationKeys, ReleaseEngageAndHeaveCompensation) {
  const auto a = operation(R"(operation:
  - {at: 30, release: seafastening_1}
  - {when: "hook.z > 12", heave_compensation: main_wire, on: true}
  - {at: 40, heave_compensation: main_wire, on: false}
  - {at: 10, engage: gripper}
  - {at: 5, winch: main_wire, speed: 0.5}
)");
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].kind, crane::ActionKind::Release);
  EXPECT_EQ(a[0].target, "seafastening_1");
  EXPECT_DOUBLE_EQ(*a[0].at, 30.0);
  EXPECT_EQ(a[1].kind, crane::ActionKind::HeaveCompensation);
  EXPECT_EQ(a[1].channel, "hook.z");
  EXPECT_TRUE(a[1].above);
  EXPECT_TRUE(a[1].on);
  EXPECT_FALSE(a[2].on);
  EXPECT_EQ(a[3].kind, crane::ActionKind::Engage);
  EXPECT_EQ(a[3].target, "gripper");
  EXPECT_EQ(a[4].kind, crane::ActionKind::WinchSpeed);  // the existing syntax still reads
  EXPECT_DOUBLE_EQ(a[4].amount, 0.5);
  const std::string no_on = operationError("operation: [{at: 1, heave_compensation: w}]\n");
  EXPECT_NE(no_on.find("needs on: true or false"), std::string::npos) << no_on;
  const std::string two = operationError("operation: [{at: 1, release: a, engage: b}]\n");
  EXPECT_NE(two.find("an action does one thing"), std::string::npos) << two;
  const std::string stray = operationError("operation: [{at: 1, release: a, on: true}]\n");
  EXPECT_NE(stray.find("unknown key"), std::string::npos) << stray;
}

}  // namespace
}  // namespace moonpool::scene

#include "scenes/wind.hpp"

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "engine/error.hpp"

namespace moonpool::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Node tree(const std::string& text) { return parseText(text, Origin{"scene.yaml", 1, 1}); }

// the message of the Error that f throws ("" when it throws none)
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SceneWind, ReadsEveryKey) {
  const Node n = tree(
      "speed: 10\nheading_deg: 90\nprofile: npd\nalpha: 0.12\nair_density: 1.2\ngust: api\n"
      "gust_height: 50\napi_a: 0.03\ncomponents: 300\nf_min: 0.001\nf_max: 2\n"
      "discretisation: jittered\nseed: 17\n");
  Reader r(n, "environment.wind");
  const hydro::WindDef d = readWind(r, 5);
  EXPECT_EQ(d.speed, 10.0);
  EXPECT_DOUBLE_EQ(d.direction, 90 * kDeg);
  EXPECT_EQ(d.profile, hydro::WindProfile::npd);
  EXPECT_EQ(d.alpha, 0.12);
  EXPECT_EQ(d.air_density, 1.2);
  EXPECT_EQ(d.gust, hydro::GustSpectrum::api);
  EXPECT_EQ(d.gust_height, 50.0);
  EXPECT_EQ(d.api_a, 0.03);
  EXPECT_EQ(d.n_components, 300);
  EXPECT_EQ(d.f_min, 0.001);
  EXPECT_EQ(d.f_max, 2.0);
  EXPECT_EQ(d.discretisation, hydro::Discretisation::jittered);
  EXPECT_EQ(d.seed, 17u);
}

TEST(SceneWind, DefaultsTakeTheRunSeed) {
  const Node n = tree("speed: 8\n");
  Reader r(n, "environment.wind");
  const hydro::WindDef d = readWind(r, 5);
  EXPECT_EQ(d.seed, 5u);
  EXPECT_EQ(d.profile, hydro::WindProfile::power_law);
  EXPECT_EQ(d.alpha, 0.11);
  EXPECT_EQ(d.gust, hydro::GustSpectrum::none);
  EXPECT_EQ(d.direction, 0.0);
}

TEST(SceneWind, ErrorsNameTheLineAndKey) {
  // from a file, so that every value has its line
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "wind_scene.yaml";
  std::ofstream(file) << "speed: 8\nalpha: -1\n";
  const Node bad = loadTree(file);
  Reader r1(bad, "environment.wind");
  const std::string e1 = errorOf([&] { readWind(r1, 1); });
  EXPECT_NE(e1.find("wind_scene.yaml:2"), std::string::npos) << e1;
  EXPECT_NE(e1.find("environment.wind.alpha"), std::string::npos) << e1;

  const Node typo = tree("sped: 8\n");
  Reader r2(typo, "environment.wind");
  const std::string e2 = errorOf([&] { readWind(r2, 1); });
  EXPECT_NE(e2.find("did you mean 'speed'"), std::string::npos) << e2;

  const Node gust = tree("speed: 8\ngust: froya\n");
  Reader r3(gust, "environment.wind");
  EXPECT_NE(errorOf([&] { readWind(r3, 1); }).find("environment.wind.gust"), std::string::npos);
}

TEST(SceneWind, LoadTablesInDegreesWithFourOrSevenColumns) {
  const Node n = tree(
      "wind_loads:\n"
      "  - name: deckhouse\n"
      "    point: [10, 0, 30]\n"
      "    area: 1200\n"
      "    length: 60\n"
      "    table_deg: [[0, 0.8, 0, 0], [90, 0, 0.9, 0.05], [180, -0.7, 0, 0]]\n"
      "  - point: [0, 0, 40]\n"
      "    table_deg: [[-90, 0, -1, 0, 0.1, 0, 0], [90, 0, 1, 0.2, -0.1, 0, 0]]\n"
      "current_loads:\n"
      "  - point: [0, 0, -4.5]\n"
      "    draft: 9\n"
      "    length: 238\n"
      "    table_deg: [[0, 0.03, 0, 0], [90, 0, 0.9, 0.06]]\n");
  Reader body(n, "bodies.hlv");
  const auto wind = readCoefficientLoads(body, "hlv", hydro::FlowKind::wind, 1.226);
  ASSERT_EQ(wind.size(), 2u);
  EXPECT_EQ(wind[0].name, "deckhouse");
  EXPECT_EQ(wind[0].body, "hlv");
  EXPECT_EQ(wind[0].p_BR, Vec3(10, 0, 30));
  EXPECT_EQ(wind[0].area, 1200.0);
  EXPECT_EQ(wind[0].length, 60.0);
  EXPECT_EQ(wind[0].density, 1.226);
  EXPECT_DOUBLE_EQ(wind[0].table.angle[1], 90 * kDeg);
  EXPECT_EQ(wind[0].table.c[1], (std::array<double, 6>{0, 0.9, 0, 0, 0, 0.05}));  // Cmz last
  EXPECT_EQ(wind[1].name, "wind_2");
  EXPECT_EQ(wind[1].table.c[1], (std::array<double, 6>{0, 1, 0.2, -0.1, 0, 0}));
  const auto current = readCoefficientLoads(body, "hlv", hydro::FlowKind::current, 1025.0);
  ASSERT_EQ(current.size(), 1u);
  EXPECT_EQ(current[0].flow, hydro::FlowKind::current);
  EXPECT_EQ(current[0].area, 9.0 * 238.0);  // T Lpp, seed 001 eq. 12-13
  EXPECT_EQ(current[0].length, 238.0);      // Lpp, eq. 14
  EXPECT_EQ(current[0].density, 1025.0);
}

TEST(SceneWind, TurbinePreset) {
  const Node n = tree("wind_loads:\n  - preset: turbine\n    tower_base: [0, 0, -25]\n");
  Reader body(n, "bodies.owt");
  const auto loads = readCoefficientLoads(body, "owt", hydro::FlowKind::wind, 1.2);
  const auto expected = hydro::turbineWindLoads("owt", Vec3(0, 0, -25));
  ASSERT_EQ(loads.size(), expected.size());
  for (std::size_t i = 0; i < loads.size(); ++i) {
    EXPECT_EQ(loads[i].name, expected[i].name);
    EXPECT_EQ(loads[i].p_BR, expected[i].p_BR);
    EXPECT_EQ(loads[i].density, 1.2);  // the scene's air
  }
  EXPECT_EQ(loads[0].p_BR.z(), 119.0 - 25.0);  // the rotor at hub height above the tower base
}

TEST(SceneWind, LoadErrors) {
  const auto error = [](const std::string& text, hydro::FlowKind flow) {
    const Node n = tree(text);
    Reader body(n, "bodies.b");
    return errorOf([&] { readCoefficientLoads(body, "b", flow, 1.0); });
  };
  const std::string cols = error("wind_loads:\n  - table_deg: [[0, 1, 2, 3, 4]]\n", hydro::FlowKind::wind);
  EXPECT_NE(cols.find("bodies.b.wind_loads.0.table_deg"), std::string::npos) << cols;
  const std::string both =
      error("current_loads:\n  - {area: 5, draft: 2, length: 3, table_deg: [[0, 1, 0, 0]]}\n", hydro::FlowKind::current);
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  const std::string order =
      error("wind_loads:\n  - table_deg: [[90, 1, 0, 0], [0, 1, 0, 0]]\n", hydro::FlowKind::wind);
  EXPECT_NE(order.find("greater than the previous"), std::string::npos) << order;
  const std::string preset = error("current_loads:\n  - preset: turbine\n", hydro::FlowKind::current);
  EXPECT_NE(preset.find("wind load"), std::string::npos) << preset;
  const std::string area = error("wind_loads:\n  - {area: -1, table_deg: [[0, 1, 0, 0]]}\n", hydro::FlowKind::wind);
  EXPECT_NE(area.find("bodies.b.wind_loads.0.area"), std::string::npos) << area;
}

}  // namespace
}  // namespace moonpool::scene

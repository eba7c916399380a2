// The corpus of malformed scenes and data files in tests/data/bad/, through the moonpool
// program as a user runs it: each case's exit code, a part of its message, and the file:line it
// points at. A case is the file, the command (check, by default), and what the user must see.

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "render/video_writer.hpp"

namespace moonpool {
namespace {

namespace fs = std::filesystem;
const fs::path kBad = fs::path(MOONPOOL_TEST_DATA) / "bad";

struct Case {
  const char* category;
  const char* file;     // in tests/data/bad/
  const char* command;  // check, run, inspect (hydro inspect), solve (hydro solve)
  const char* message;  // a part of stderr
  const char* where;    // "file:line" in tests/data/bad/ the message points at; "" when it names the file only
  int exit_code = 1;
};

// clang-format off
const Case kCases[] = {
  // syntax
  {"syntax", "syntax_empty.yaml", "check", "the file holds no keys (it is empty or only comments)", "syntax_empty.yaml:1"},
  {"syntax", "syntax_comments_only.yaml", "check", "the file holds no keys (it is empty or only comments)", "syntax_comments_only.yaml:1"},
  {"syntax", "syntax_unclosed_bracket.yaml", "check", "malformed YAML", "syntax_unclosed_bracket.yaml:"},
  {"syntax", "syntax_bad_indent.yaml", "check", "malformed YAML", "syntax_bad_indent.yaml:3"},
  {"syntax", "syntax_duplicate_key.yaml", "check", "key 'dt' appears twice in the same mapping", "syntax_duplicate_key.yaml:3"},
  {"syntax", "syntax_alias_bomb.yaml", "check", "the YAML expands to more than 200000 values", "syntax_alias_bomb.yaml:"},
  {"syntax", "syntax_deep_nesting.yaml", "check", "nested more than 64 levels deep", "syntax_deep_nesting.yaml:2"},
  {"syntax", "syntax_top_level_list.yaml", "check", "scene: expected a mapping of keys, got a list", "syntax_top_level_list.yaml:1"},
  {"syntax", "syntax_top_level_scalar.yaml", "check", "scene: expected a mapping of keys, got a value", "syntax_top_level_scalar.yaml:1"},
  {"syntax", "syntax_binary_garbage.yaml", "check", "malformed YAML", "syntax_binary_garbage.yaml:3"},
  {"syntax", "syntax_unknown_alias.yaml", "check", "malformed YAML", "syntax_unknown_alias.yaml:2"},
  {"syntax", "syntax_key_is_list.yaml", "check", "a key must be a plain name", "syntax_key_is_list.yaml:1"},
  {"syntax", "syntax_tab_indent.yaml", "check", "malformed YAML", "syntax_tab_indent.yaml:2"},
  // types
  {"types", "types_dt_text.yaml", "check", "simulation.dt: expected a number, got 'fast'", "types_dt_text.yaml:2"},
  {"types", "types_bodies_map.yaml", "check", "bodies: expected a list, got a mapping", "types_bodies_map.yaml:2"},
  {"types", "types_position_two.yaml", "check", "bodies.box.position: expected a list of 3 numbers [x, y, z], got 2", "types_position_two.yaml:5"},
  {"types", "types_mass_list.yaml", "check", "bodies.box.mass_t: expected a number, got a list", "types_mass_list.yaml:3"},
  {"types", "types_flag_text.yaml", "check", "video.enabled: expected true or false, got 'maybe'", "types_flag_text.yaml:7"},
  {"types", "types_locked_unknown.yaml", "check", "unknown degree of freedom 'q'", "types_locked_unknown.yaml:6"},
  {"types", "types_integer_fraction.yaml", "check", "simulation.seed: expected a whole number, got '1.5'", "types_integer_fraction.yaml:2"},
  {"types", "types_shape_unknown.yaml", "check", "cone", "types_shape_unknown.yaml:4"},
  {"types", "types_nan.yaml", "check", "simulation.dt: expected a number, got '.nan'", "types_nan.yaml:2"},
  {"types", "types_simulation_list.yaml", "check", "simulation: expected a mapping of keys, got a list", "types_simulation_list.yaml:1"},
  // ranges
  {"ranges", "ranges_dt_negative.yaml", "check", "simulation.dt: must be > 0 [s] (got -0.01)", "ranges_dt_negative.yaml:2"},
  {"ranges", "ranges_duration_zero.yaml", "check", "simulation.duration: must be > 0 [s] (got 0)", "ranges_duration_zero.yaml:2"},
  {"ranges", "ranges_mass_negative.yaml", "check", "bodies.box.mass_t: must be >= 0 (got -10)", "ranges_mass_negative.yaml:3"},
  {"ranges", "ranges_box_size_zero.yaml", "check", "size", "ranges_box_size_zero.yaml:4"},
  {"ranges", "ranges_interval_not_multiple.yaml", "check", "output.interval", "ranges_interval_not_multiple.yaml:4"},
  {"ranges", "ranges_colour_above_one.yaml", "check", "bodies.box.colour: must be [r, g, b] in [0, 1]", "ranges_colour_above_one.yaml:6"},
  {"ranges", "ranges_density_zero.yaml", "check", "density", "ranges_density_zero.yaml:"},
  {"ranges", "ranges_below_seabed.yaml", "check", "bodies.box.position: the body starts below the seabed", "ranges_below_seabed.yaml:7"},
  {"ranges", "ranges_seed_negative.yaml", "check", "simulation.seed: must be >= 0 (got -3)", "ranges_seed_negative.yaml:2"},
  {"ranges", "ranges_wave_hs_negative.yaml", "check", "hs", "ranges_wave_hs_negative.yaml:"},
  {"ranges", "ranges_gravity_negative.yaml", "check", "environment.gravity: must be >= 0 [m/s^2] (got -9.81)", "ranges_gravity_negative.yaml:2"},
  // units
  {"units", "units_both_mass.yaml", "check", "bodies.box.mass_t: give mass or mass_t, not both", "units_both_mass.yaml:3"},
  {"units", "units_both_rpy.yaml", "check", "bodies.box.rpy_deg: give rpy or rpy_deg, not both", "units_both_rpy.yaml:7"},
  {"units", "units_camera_fov_both.yaml", "check", "give fov or fov_deg, not both", "units_camera_fov_both.yaml:8"},
  // unknown keys
  {"unknown keys", "unknown_top_level.yaml", "check", "bodys: unknown key (did you mean 'bodies'?)", "unknown_top_level.yaml:1"},
  {"unknown keys", "unknown_body_key.yaml", "check", "bodies.box.mas_t: unknown key (did you mean 'mass_t'?)", "unknown_body_key.yaml:3"},
  {"unknown keys", "unknown_waves_key.yaml", "check", "environment.waves.hz: unknown key (did you mean 'hs'?)", "unknown_waves_key.yaml:2"},
  {"unknown keys", "unknown_sling_key.yaml", "check", "lifting.slings.sling_1.lenght: unknown key (did you mean 'length'?)", "unknown_sling_key.yaml:22"},
  // references
  {"references", "ref_sling_payload.yaml", "check", "lifting.slings.sling_1.payload: no body named 'paylaod' (did you mean 'payload'?)", "ref_sling_payload.yaml:22"},
  {"references", "ref_operation_winch.yaml", "check", "operation.0.winch: no wire named 'main_wir' (did you mean 'main_wire'?)", "ref_operation_winch.yaml:24"},
  {"references", "ref_wire_crane.yaml", "check", "lifting.wires.main_wire.crane: no crane named 'crain' (did you mean 'crane'?)", "ref_wire_crane.yaml:17"},
  {"references", "ref_criterion_pair.yaml", "check", "criteria.gap.pair: no body named 'deck'", "ref_criterion_pair.yaml:24"},
  {"references", "ref_contacts_pair.yaml", "check", "contacts.force_pairs: no body named 'hok' (did you mean 'hook'?)", "ref_contacts_pair.yaml:24"},
  {"references", "ref_operation_slew.yaml", "check", "operation.0.slew: no crane named 'crane_2' (did you mean 'crane'?)", "ref_operation_slew.yaml:24"},
  {"references", "ref_duplicate_body.yaml", "check", "the body name 'box' is used twice", "ref_duplicate_body.yaml:6"},
  {"references", "ref_follow_camera.yaml", "check", "a follow camera needs body: the name of a body of the scene", "ref_follow_camera.yaml:8"},
  // conditions on output channels
  {"conditions", "cond_unknown_channel.yaml", "check", "operation.0.when: the action's condition reads the output channel 'paylod.z', which the scene does not have (did you mean 'payload.z'?)", "cond_unknown_channel.yaml:24"},
  {"conditions", "cond_bad_operator.yaml", "check", "operation.0.when: expected 'channel < value' or 'channel > value'", "cond_bad_operator.yaml:24"},
  {"conditions", "cond_bad_value.yaml", "check", "operation.0.when: expected 'channel < value' or 'channel > value'", "cond_bad_value.yaml:24"},
  {"conditions", "cond_criterion_channel.yaml", "check", "criteria.t.channel: the criterion reads the output channel 'main_wire.tensoin', which the scene does not have (did you mean 'main_wire.tension'?)", "cond_criterion_channel.yaml:24"},
  {"conditions", "cond_overlay_channel.yaml", "check", "video.overlay.1: the overlay reads the output channel 'payload.zz'", "cond_overlay_channel.yaml:24"},
  // files
  {"files", "files_missing_include.yaml", "check", "include: file not found", "files_missing_include.yaml:1"},
  {"files", "files_include_self.yaml", "check", "includes itself", "files_include_self.yaml:2"},
  {"files", "files_include_directory.yaml", "check", "not a regular file", ""},
  {"files", "files_missing_mesh.yaml", "check", "mesh file not found", ""},
  {"files", "files_include_not_mapping.yaml", "check", "is not a mapping", "files_include_not_mapping.yaml:1"},
  {"files", "files_include_empty.yaml", "check", "the file holds no keys", "parts/empty.yaml:1"},
  // hydrodynamic databases
  {"databases", "db_missing.yaml", "check", "bodies.barge.hydro.database.file: cannot read the hydrodynamic database", "db_missing.yaml:9"},
  {"databases", "db_garbage_1.yaml", "check", "bodies.barge.hydro.database.file: cannot read the hydrodynamic database", "db_garbage_1.yaml:9"},
  {"databases", "db_truncated_1.yaml", "check", "db/truncated.1:2", "db_truncated_1.yaml:9"},
  {"databases", "db_periods_mismatch.yaml", "check", "db/periods.3", "db_periods_mismatch.yaml:9"},
  {"databases", "db_bad_hst.yaml", "check", "db/bad_hst.hst:1", "db_bad_hst.yaml:9"},
  {"databases", "db_bad_out.yaml", "check", "db/bad_out.out:", "db_bad_out.yaml:9"},
  {"databases", "db_garbage_nc.yaml", "check", "db/garbage.nc", "db_garbage_nc.yaml:9"},
  {"databases", "db_hdf_garbage_nc.yaml", "check", "expected a NetCDF file", "db_hdf_garbage_nc.yaml:9"},
  {"databases", "db_body_index.yaml", "check", "asks for database body 3 but the database has 1", "db_body_index.yaml:9"},
  {"databases", "db_binary_1.yaml", "check", "cannot read the hydrodynamic database", "db_binary_1.yaml:9"},
  {"databases", "db/garbage.1", "inspect", "db/garbage.1:", "db/garbage.1:"},
  {"databases", "db/garbage.nc", "inspect", "expected a NetCDF file", ""},
  // meshes
  {"meshes", "mesh_binary_garbage.yaml", "check", "meshes/garbage.stl", ""},
  {"meshes", "mesh_obj_bad_index.yaml", "check", "meshes/bad_index.obj", ""},
  {"meshes", "mesh_obj_no_faces.yaml", "check", "meshes/no_faces.obj", ""},
  {"meshes", "mesh_stl_ascii_broken.yaml", "check", "meshes/broken.stl", ""},
  {"meshes", "mesh_gdf_truncated.yaml", "check", "unexpected end of file", "mesh_gdf_truncated.yaml:9"},
  {"meshes", "mesh_gdf_npan_text.yaml", "check", "meshes/npan_text.gdf:4: expected a number for NPAN, got 'many'", "mesh_gdf_npan_text.yaml:9"},
  {"meshes", "mesh_nemoh_bad_vertex.yaml", "check", "meshes/bad_vertex.dat:6: vertex id 99 is not in the vertex list", "mesh_nemoh_bad_vertex.yaml:9"},
  {"meshes", "mesh_nemoh_no_end.yaml", "check", "unexpected end of file in the vertex list", "mesh_nemoh_no_end.yaml:9"},
  {"meshes", "mesh_gdf_binary.yaml", "check", "meshes/binary.gdf:", "mesh_gdf_binary.yaml:9"},
  {"meshes", "mesh_ply_bad_header.yaml", "check", "meshes/header_hang.ply:2: expected 'format ascii 1.0'", "meshes/header_hang.ply:2"},
  {"meshes", "mesh_hydro_missing.yaml", "check", "nowhere.obj", ""},
  {"meshes", "meshes/truncated.gdf", "solve", "unexpected end of file", "meshes/truncated.gdf:"},
  {"meshes", "meshes/bad_vertex.dat", "solve", "vertex id 99 is not in the vertex list", "meshes/bad_vertex.dat:6"},
  // couplings and the operation script
  {"couplings", "coupling_spring_nothing.yaml", "check", "stiffness and damping are both 0: it would do nothing", "coupling_spring_nothing.yaml:8"},
  {"couplings", "coupling_spring_negative.yaml", "check", "stiffness must be >= 0 N/m", "coupling_spring_negative.yaml:8"},
  {"script", "script_without_lifting.yaml", "check", "the operation script moves lifting gear: add lifting:", "script_without_lifting.yaml:7"},
  {"script", "script_two_things.yaml", "check", "an action does one thing", "script_two_things.yaml:24"},
  {"script", "mooring_without_water.yaml", "check", "mooring lines hang in water: add environment.water", "mooring_without_water.yaml:7"},
};
// clang-format on

std::vector<std::string> commandLine(const Case& c) {
  const std::string file = (kBad / c.file).string();
  const std::string command = c.command;
  if (command == "inspect") return {MOONPOOL_BINARY, "hydro", "inspect", file};
  if (command == "solve") {
    const auto out = fs::temp_directory_path() / "moonpool_bad_input_solve";
    return {MOONPOOL_BINARY, "hydro", "solve", file, "--out", out.string(), "--cache", (out / "cache").string()};
  }
  return {MOONPOOL_BINARY, command, file};
}

class BadInput : public testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitCodeMessageAndLocation) {
  const Case& c = GetParam();
  const auto r = render::runProgram(commandLine(c));
  EXPECT_EQ(r.exit_code, c.exit_code) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("error: "), std::string::npos) << r.stderr_text;
  EXPECT_EQ(r.stderr_text.find("internal error"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find(c.message), std::string::npos) << "expected: " << c.message << "\ngot: " << r.stderr_text;
  const std::string where = c.where;
  if (!where.empty()) {
    // "file:line:" or "file:line" followed by the column: the message points at the line
    const std::string at = (kBad / where).string();
    EXPECT_NE(r.stderr_text.find(at), std::string::npos) << "expected the location " << at << "\ngot: " << r.stderr_text;
  } else {
    EXPECT_NE(r.stderr_text.find(kBad.string()), std::string::npos) << "the message names no file: " << r.stderr_text;
  }
  // nothing raw from a binary file reaches the terminal: every byte printable or UTF-8 text
  for (const char ch : r.stderr_text) {
    const auto b = static_cast<unsigned char>(ch);
    EXPECT_TRUE(b >= 0x20 || b == '\n' || b == '\t') << "control byte " << int(b) << " in: " << r.stderr_text;
    if (b < 0x20 && b != '\n' && b != '\t') break;
  }
}

std::string caseName(const testing::TestParamInfo<Case>& info) {
  std::string name = info.param.file;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name + "_" + info.param.command;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, testing::ValuesIn(kCases), caseName);

// the corpus is the size, covers its categories, and every file of it is a case
TEST(BadInputCorpus, EveryFileIsACase) {
  std::set<std::string> cases, categories;
  for (const Case& c : kCases) {
    cases.insert(c.file);
    categories.insert(c.category);
  }
  EXPECT_GE(std::size(kCases), 60u);
  for (const char* needed : {"syntax", "types", "ranges", "units", "unknown keys", "references", "files", "databases",
                             "meshes", "conditions"})
    EXPECT_TRUE(categories.count(needed)) << needed;
  for (const auto& e : fs::directory_iterator(kBad))
    if (e.is_regular_file()) EXPECT_TRUE(cases.count(e.path().filename().string())) << e.path() << " is not a case";
}

}  // namespace
}  // namespace moonpool

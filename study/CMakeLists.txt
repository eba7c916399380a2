pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)

# Studies (batch runs over scene parameters, their results and tables) and the planning on top of
# them: metocean records, weather windows at a site, the operability table and its search.
add_library(moonpool_study
  alpha_table.cpp
  catalog.cpp
  collect.cpp
  expression.cpp
  extremes.cpp
  matrix.cpp
  metocean_record.cpp
  operability_def.cpp
  operability_report.cpp
  operability_run.cpp
  operability_search.cpp
  operability_table.cpp
  plan.cpp
  reference.cpp
  reference_keys.cpp
  report.cpp
  runner.cpp
  slurm_runner.cpp
  store.cpp
  study_def.cpp
  weather_plots.cpp
  weather_windows.cpp)
target_link_libraries(moonpool_study PUBLIC moonpool_scenes moonpool_render PRIVATE PkgConfig::SQLITE3 nlohmann_json::nlohmann_json)
target_compile_definitions(moonpool_study PRIVATE MOONPOOL_STUDIES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/builtin")
moonpool_warnings(moonpool_study)

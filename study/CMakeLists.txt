pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)

add_library(moonpool_study
  catalog.cpp
  collect.cpp
  expression.cpp
  extremes.cpp
  matrix.cpp
  plan.cpp
  report.cpp
  runner.cpp
  store.cpp
  study_def.cpp)
target_link_libraries(moonpool_study PUBLIC moonpool_scenes PRIVATE PkgConfig::SQLITE3 nlohmann_json::nlohmann_json)
target_compile_definitions(moonpool_study PRIVATE MOONPOOL_STUDIES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/builtin")
moonpool_warnings(moonpool_study)

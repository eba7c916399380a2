add_executable(moonpool
  main.cpp
  bench.cpp
  hydro_command.cpp
  hydro_solve.cpp
  operability.cpp
  progress.cpp
  run.cpp
  study.cpp
  weather.cpp)
target_link_libraries(moonpool PRIVATE moonpool_scenes moonpool_study CLI11::CLI11)
moonpool_warnings(moonpool)
target_compile_definitions(moonpool PRIVATE MOONPOOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

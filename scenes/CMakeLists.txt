add_library(moonpool_scenes
  catalog.cpp
  couplings.cpp
  reader.cpp
  scene.cpp
  environment.cpp
  visual.cpp
  mating.cpp
  mooring.cpp
  operations.cpp
  criteria.cpp
  positioning.cpp
  references.cpp
  reference.cpp
  scene_tree.cpp
  wind.cpp)
target_link_libraries(moonpool_scenes PUBLIC moonpool_engine moonpool_hydro moonpool_crane moonpool_station moonpool_render PRIVATE PkgConfig::YAMLCPP)
target_compile_definitions(moonpool_scenes PRIVATE MOONPOOL_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
moonpool_warnings(moonpool_scenes)

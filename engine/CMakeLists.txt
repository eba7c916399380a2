add_library(moonpool_engine
  body_def.cpp
  channels.cpp
  contact_monitor.cpp
  criteria.cpp
  energy_audit.cpp
  mesh_io.cpp
  results.cpp
  timeseries_h5.cpp
  sha256.cpp
  simulation.cpp
  statics.cpp
  tri_mesh.cpp
  world.cpp)
target_include_directories(moonpool_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(moonpool_engine PUBLIC PkgConfig::BULLET Eigen3::Eigen PRIVATE assimp::assimp nlohmann_json::nlohmann_json OpenSSL::Crypto PkgConfig::HDF5)
moonpool_warnings(moonpool_engine)

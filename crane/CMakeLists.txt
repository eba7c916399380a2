add_library(moonpool_crane
  couplings.cpp
  crane.cpp
  lifting_gear.cpp
  mating.cpp
  operation.cpp
  winch.cpp)
target_link_libraries(moonpool_crane PUBLIC moonpool_engine moonpool_station)
moonpool_warnings(moonpool_crane)

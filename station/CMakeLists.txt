add_library(moonpool_station
  catenary.cpp
  mooring.cpp)
target_link_libraries(moonpool_station PUBLIC moonpool_engine)
moonpool_warnings(moonpool_station)

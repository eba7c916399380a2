# Planning on top of the studies: metocean records, weather windows at a site, the operability
# table and its search, the study file's operability: block.
add_library(moonpool_study_planning
  alpha_table.cpp
  metocean_record.cpp
  operability_def.cpp
  operability_search.cpp
  operability_table.cpp
  weather_plots.cpp
  weather_windows.cpp)
target_link_libraries(moonpool_study_planning PUBLIC moonpool_scenes moonpool_render)
moonpool_warnings(moonpool_study_planning)

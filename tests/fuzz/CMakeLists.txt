# libFuzzer targets (clang), built with AddressSanitizer and UndefinedBehaviorSanitizer by
# -DMOONPOOL_FUZZ=ON (see the top-level CMakeLists.txt). Each reads tests/fuzz/<target>/corpus/.
# ./moonpool fuzz [SECONDS] builds them in build-fuzz/ and runs each (docs/robustness.md).
# The file readers compile only the sources they need, so that CI builds them in a minute; the
# scene loader needs the scene library, and with it the whole project.
function(moonpool_fuzz name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  list(TRANSFORM F_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
  add_executable(fuzz_${name} ${name}.cpp ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# the readers' sources, compiled once for the targets that share them
add_library(fuzz_hydro_files OBJECT ${PROJECT_SOURCE_DIR}/hydro/wamit_reader.cpp ${PROJECT_SOURCE_DIR}/hydro/database.cpp)
add_library(fuzz_mesh_files OBJECT ${PROJECT_SOURCE_DIR}/engine/mesh_io.cpp ${PROJECT_SOURCE_DIR}/engine/tri_mesh.cpp)
target_include_directories(fuzz_hydro_files PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(fuzz_mesh_files PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_hydro_files PRIVATE Eigen3::Eigen)
target_link_libraries(fuzz_mesh_files PRIVATE Eigen3::Eigen assimp::assimp)

moonpool_fuzz(scene_tree SOURCES scenes/scene_tree.cpp scenes/reader.cpp LIBS PkgConfig::YAMLCPP Eigen3::Eigen)
moonpool_fuzz(scene_loader LIBS moonpool_scenes)
moonpool_fuzz(wamit_reader LIBS fuzz_hydro_files Eigen3::Eigen)
moonpool_fuzz(capytaine_reader SOURCES hydro/capytaine_reader.cpp hydro/netcdf_header.cpp LIBS fuzz_hydro_files Eigen3::Eigen PkgConfig::NETCDF)
moonpool_fuzz(panel_mesh_reader SOURCES hydro/bem/mesh_formats.cpp hydro/bem/panel_mesh.cpp
              LIBS fuzz_mesh_files Eigen3::Eigen assimp::assimp)
moonpool_fuzz(mesh_loader LIBS fuzz_mesh_files Eigen3::Eigen assimp::assimp)
moonpool_fuzz(metocean_record SOURCES study/metocean_record.cpp scenes/scene_tree.cpp LIBS PkgConfig::YAMLCPP Eigen3::Eigen)
moonpool_fuzz(study_file SOURCES study/study_def.cpp study/expression.cpp study/operability_def.cpp
              study/operability_search.cpp scenes/scene_tree.cpp scenes/reader.cpp scenes/criteria.cpp engine/criteria.cpp
              scenes/catalog.cpp engine/results.cpp engine/timeseries_h5.cpp
              LIBS PkgConfig::YAMLCPP Eigen3::Eigen nlohmann_json::nlohmann_json PkgConfig::HDF5)
target_compile_definitions(fuzz_study_file PRIVATE MOONPOOL_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")

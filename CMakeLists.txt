cmake_minimum_required(VERSION 3.25)
project(moonpool VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(MOONPOOL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MOONPOOL_NATIVE "Compile for this machine's CPU (-march=native)" ON)

find_package(PkgConfig REQUIRED)
# bullet-float64 is Debian's double-precision build; CMake's FindBullet would silently pick the
# single-precision one (see README, "Dependencies").
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)
# HDF5 time series (timeseries.h5), for the engine and the study reader's fuzz target
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp 5.2 CONFIG REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)

# ./moonpool builds on the machine that runs it: its vector units make the panel method's dense
# complex LU 4-5x faster. The whole project at once (Eigen's fixed-size types must have one
# alignment in every translation unit); AVX-512 is left out (GCC 12 warns inside its headers, and
# it brings no gain here).
if(MOONPOOL_NATIVE)
  add_compile_options(-march=native -mno-avx512f)
endif()

# Sanitizers: -DMOONPOOL_SANITIZE=ON builds everything with AddressSanitizer and
# UndefinedBehaviorSanitizer (./moonpool test --sanitize, in build-sanitize/);
# -DMOONPOOL_FUZZ=ON (clang) also builds the libFuzzer targets of tests/fuzz (./moonpool fuzz, in
# build-fuzz/). See docs/robustness.md.
option(MOONPOOL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOONPOOL_FUZZ "Build the libFuzzer targets (clang; implies MOONPOOL_SANITIZE)" OFF)
if(MOONPOOL_SANITIZE OR MOONPOOL_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MOONPOOL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# warnings for our own targets only
function(moonpool_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
endfunction()

add_subdirectory(engine)
add_subdirectory(hydro)
add_subdirectory(crane)
add_subdirectory(station)
add_subdirectory(render)
add_subdirectory(scenes)
add_subdirectory(study)
add_subdirectory(cli)

if(MOONPOOL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MOONPOOL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

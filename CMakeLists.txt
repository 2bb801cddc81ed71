# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.22)
project(cagekit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(CAGEKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CAGEKIT_BUILD_TESTS "Build the tests" ON)
option(CAGEKIT_BUILD_BENCH "Build the benchmarks" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(CAGEKIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Error bounds of the floating-point filters assume no FMA contraction (docs/numeric-model.md).
add_compile_options(-ffp-contract=off)

find_package(CGAL 5.5 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx gmp)

file(GLOB_RECURSE CAGEKIT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(cagekit STATIC ${CAGEKIT_SOURCES})
target_include_directories(cagekit PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(cagekit PUBLIC PkgConfig::GMPXX PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json)
target_compile_options(cagekit PRIVATE -Wall -Wextra -Wno-unused-parameter)
if(CAGEKIT_SANITIZE)
  # CGAL 5.5's algebraic kernel copies uninitialized enum/bool members (UB inside CGAL): ASan only.
  set_source_files_properties(src/three_finger/arrangement_cgal.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=undefined")
  # CGAL 5.5's arrangement iterators (inside minkowski_sum_2) downcast face bases before they are Faces (UBSan vptr).
  set_source_files_properties(src/geometry/offset_cgal.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()

file(GLOB CAGEKIT_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/cagekit/*.cpp)
add_executable(cagekit_cli ${CAGEKIT_APP_SOURCES})
set_target_properties(cagekit_cli PROPERTIES OUTPUT_NAME cagekit RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(cagekit_cli PRIVATE cagekit CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(cagekit_cli PRIVATE -Wall -Wextra -Wno-unused-parameter)

if(CAGEKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CAGEKIT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

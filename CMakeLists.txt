cmake_minimum_required(VERSION 3.22)
project(sphdrop VERSION 0.1.0 LANGUAGES CXX)

# Release by default: this is a numerics code, and a Debug build is a deliberate choice.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Portable by default so that pinned regression checksums hold on any x86-64 machine; the
# contraction of a*b+c into FMA is off so that a native build gives the same numbers.
option(SPHDROP_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
# -fno-math-errno: sqrt never sets errno here, and without the errno path it inlines as one
# instruction (results are unchanged).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno)
if(SPHDROP_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(TBB REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(spdlog REQUIRED)
find_package(doctest REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)

configure_file(engine/version.hpp.in ${CMAKE_BINARY_DIR}/generated/sphdrop_version.hpp @ONLY)
# The surface-tension calibration table is compiled in; editing the CSV re-runs this step.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS scenarios/tension_calibration.csv)
file(READ scenarios/tension_calibration.csv SPH_TENSION_TABLE)
configure_file(scenarios/tension_table.hpp.in ${CMAKE_BINARY_DIR}/generated/tension_table.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS scenarios/wall_viscosity_calibration.csv)
file(READ scenarios/wall_viscosity_calibration.csv SPH_WALL_TABLE)
configure_file(scenarios/wall_table.hpp.in ${CMAKE_BINARY_DIR}/generated/wall_table.hpp @ONLY)

# kernels/: header-only value types.
add_library(sph_kernels INTERFACE)
target_include_directories(sph_kernels INTERFACE ${CMAKE_SOURCE_DIR})

# engine/: storage, neighbour search, stages, task graph, integrator, timing, I/O.
file(GLOB SPH_ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp engine/stages/*.cpp engine/io/*.cpp)
add_library(sph_engine STATIC ${SPH_ENGINE_SOURCES})
target_include_directories(sph_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(sph_engine PUBLIC sph_kernels TBB::tbb Eigen3::Eigen spdlog::spdlog
                                 nlohmann_json::nlohmann_json PRIVATE nanoflann::nanoflann)

# scenarios/: scene objects (drop, wall, adhesion) and the named scenes.
file(GLOB SPH_SCENARIO_SOURCES CONFIGURE_DEPENDS scenarios/*.cpp scenarios/probes/*.cpp scenarios/scenes/*.cpp)
add_library(sph_scenarios STATIC ${SPH_SCENARIO_SOURCES})
target_link_libraries(sph_scenarios PUBLIC sph_engine tomlplusplus::tomlplusplus)

# perf/studies: the multi-run studies and sweeps the CLI offers.
file(GLOB SPH_STUDY_SOURCES CONFIGURE_DEPENDS perf/studies/*.cpp)
if(SPH_STUDY_SOURCES)
  add_library(sph_studies STATIC ${SPH_STUDY_SOURCES})
  target_link_libraries(sph_studies PUBLIC sph_scenarios)
  target_compile_definitions(sph_studies PRIVATE SPHDROP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set(SPH_STUDIES sph_studies)
endif()

# The CLI: a thin main over the engine.
file(GLOB SPH_CLI_SOURCES CONFIGURE_DEPENDS engine/cli/*.cpp)
add_executable(sphdrop ${SPH_CLI_SOURCES})
target_link_libraries(sphdrop PRIVATE sph_scenarios ${SPH_STUDIES} CLI11::CLI11)
target_compile_definitions(sphdrop PRIVATE SPHDROP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(sphdrop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
add_subdirectory(tests)
add_subdirectory(perf)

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

# Native by default, as GROMACS and LAMMPS build: configure detects the host's SIMD level and
# compiles for it; SPHDROP_PORTABLE=ON builds for baseline x86-64 (SSE2) for packagers. The
# numbers do not depend on the choice: the pair loops run a fixed 8-lane batch whatever the
# register width (kernels/simd.hpp), and the contraction of a*b+c into FMA is off.
option(SPHDROP_PORTABLE "Build for baseline x86-64 instead of this machine's CPU" OFF)
# -fno-math-errno: sqrt never sets errno here, and without the errno path it inlines as one
# instruction (results are unchanged).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-math-errno)
# GCC 12 reports a false -Wrestrict in std::string's inlined copy once AVX is on (GCC bug 105329).
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(NOT SPHDROP_PORTABLE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native SPHDROP_HAS_MARCH_NATIVE)
  if(SPHDROP_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  else()
    message(WARNING "the compiler does not take -march=native: building portable")
  endif()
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

# The layers, each a target that links only the layers below it: kernels < engine < scenarios <
# app < the sphdrop executable (perf/'s benchmarks sit beside app, on scenarios). An include from a
# lower layer into a higher one fails the build (tools/check_layers.sh, run before any layer
# compiles, and the ctest `layers`).
file(GLOB_RECURSE SPH_LAYER_SOURCES CONFIGURE_DEPENDS kernels/*pp engine/*pp scenarios/*pp app/*pp perf/*pp)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/layers.ok
                   COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_layers.sh ${CMAKE_SOURCE_DIR}
                   COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/layers.ok
                   DEPENDS ${SPH_LAYER_SOURCES} tools/check_layers.sh
                   COMMENT "Checking that no layer includes a higher one")
add_custom_target(sph_layers DEPENDS ${CMAKE_BINARY_DIR}/layers.ok)

# kernels/: header-only value types.
add_library(sph_kernels INTERFACE)
target_include_directories(sph_kernels INTERFACE ${CMAKE_SOURCE_DIR})

# engine/: storage, neighbour search, stages, task graph, integrator, timing, I/O.
file(GLOB SPH_ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp engine/stages/*.cpp engine/io/*.cpp)
add_library(sph_engine STATIC ${SPH_ENGINE_SOURCES})
target_include_directories(sph_engine PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(sph_engine PUBLIC sph_kernels TBB::tbb Eigen3::Eigen spdlog::spdlog
                                 nlohmann_json::nlohmann_json PRIVATE nanoflann::nanoflann)
add_dependencies(sph_engine sph_layers)

# scenarios/: scene objects (drop, wall, adhesion), the named scenes, their probes (analyzers) and
# updaters, the run layer (run/: schedule, loop, checkpoint format; writers/) and the runner.
file(GLOB SPH_SCENARIO_SOURCES CONFIGURE_DEPENDS scenarios/*.cpp scenarios/probes/*.cpp scenarios/scenes/*.cpp
     scenarios/run/*.cpp scenarios/updaters/*.cpp scenarios/writers/*.cpp)
add_library(sph_scenarios STATIC ${SPH_SCENARIO_SOURCES})
# toml++ header-only, with its std::to_chars float printer (compiled out of Debian's shared
# library, which prints 0.05 as 0.050000000000000003): params.toml stays readable.
add_library(sph_toml INTERFACE)
target_include_directories(sph_toml INTERFACE
                           $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(sph_toml INTERFACE TOML_HEADER_ONLY=1 TOML_FLOAT_CHARCONV=1)
target_link_libraries(sph_scenarios PUBLIC sph_engine sph_toml)

# app/: the commands of the CLI and the multi-run commands (calibrate, sweep, study, plan, collect).
file(GLOB SPH_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp app/cli/*.cpp app/studies/*.cpp)
list(REMOVE_ITEM SPH_APP_SOURCES ${CMAKE_SOURCE_DIR}/app/cli/main.cpp)
add_library(sph_app STATIC ${SPH_APP_SOURCES})
target_link_libraries(sph_app PUBLIC sph_scenarios CLI11::CLI11)

# The executable: main() alone, over the app layer.
add_executable(sphdrop app/cli/main.cpp)
target_link_libraries(sphdrop PRIVATE sph_app)
set_target_properties(sphdrop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Run-time data (scenarios/data_folder.hpp): the calibration tables, the experiment's tables and
# the plot scripts, in share/sphdrop beside the binary in the build tree and under the prefix
# once installed (cmake --install build --prefix DIR: DIR/bin/sphdrop, DIR/share/sphdrop/).
set(SPH_DATA_DESTINATION share/sphdrop)
file(GLOB_RECURSE SPH_DATA_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/data data/*)
file(GLOB SPH_PLOT_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/app app/plots/*.py)
foreach(file ${SPH_DATA_FILES})
  configure_file(data/${file} ${CMAKE_BINARY_DIR}/${SPH_DATA_DESTINATION}/${file} COPYONLY)
endforeach()
foreach(file ${SPH_PLOT_FILES})
  configure_file(app/${file} ${CMAKE_BINARY_DIR}/${SPH_DATA_DESTINATION}/${file} COPYONLY)
endforeach()
install(TARGETS sphdrop RUNTIME DESTINATION bin)
install(DIRECTORY data/ DESTINATION ${SPH_DATA_DESTINATION})
install(DIRECTORY app/plots DESTINATION ${SPH_DATA_DESTINATION} FILES_MATCHING PATTERN "*.py")

enable_testing()
add_subdirectory(tests)
add_subdirectory(perf)

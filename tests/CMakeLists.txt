# One doctest executable; every TEST_CASE becomes a ctest test (ctest -N lists them).
file(GLOB_RECURSE SPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sphdrop_tests ${SPH_TEST_SOURCES})
target_link_libraries(sphdrop_tests PRIVATE sph_scenarios ${SPH_STUDIES} doctest::doctest)
target_include_directories(sphdrop_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sphdrop_tests PRIVATE
  SPHDROP_BINARY="$<TARGET_FILE:sphdrop>" SPHDROP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(sphdrop_tests sphdrop)
include(doctest)
doctest_discover_tests(sphdrop_tests)

# The plot scripts (perf/plots/), run on synthetic outputs with Debian's python3-matplotlib.
add_test(NAME plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plots/test_plots.sh ${CMAKE_SOURCE_DIR})

# VTK frames read back with VTK's own reader (python3-vtk9), not with the code that wrote them.
add_test(NAME vtk_frames_read_back COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/engine/io/test_vtk_frames.py
         $<TARGET_FILE:sphdrop>)

# Checkpoints: SIGKILL and SIGINT mid-run, resumed to the same checksum as an uninterrupted run.
add_test(NAME checkpoint_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/engine/io/test_checkpoint.sh $<TARGET_FILE:sphdrop>)

# Planned studies (perf/studies/unit_runner.hpp): a coarse Table 1 direct and planned under GNU
# parallel -j 2, killed half-way and rerun, gives the same table1.csv and checksums.
add_test(NAME study_plan_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/perf/studies/test_plan.sh $<TARGET_FILE:sphdrop>)
# The same under a single-node Slurm that the test starts and stops (installing slurm-wlm and
# munge with tools/setup-slurm.sh if they are missing; 77, skipped, only if it cannot).
add_test(NAME study_plan_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/perf/studies/test_slurm.sh $<TARGET_FILE:sphdrop>
         ${CMAKE_SOURCE_DIR})
set_tests_properties(study_plan_slurm PROPERTIES SKIP_RETURN_CODE 77)

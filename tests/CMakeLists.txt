# One doctest executable; every TEST_CASE becomes a ctest test (ctest -N lists them).
file(GLOB_RECURSE SPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sphdrop_tests ${SPH_TEST_SOURCES})
target_link_libraries(sphdrop_tests PRIVATE sph_app doctest::doctest)
target_include_directories(sphdrop_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sphdrop_tests PRIVATE
  SPHDROP_BINARY="$<TARGET_FILE:sphdrop>" SPHDROP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(sphdrop_tests sphdrop)
# Every test sees the shipped calibrations only: a user's own folder (~/.config/sphdrop/calibrations)
# must not move the pinned checksums.
set(SPH_TEST_ENVIRONMENT "SPHDROP_CALIBRATIONS=${CMAKE_CURRENT_BINARY_DIR}/no-user-calibrations")
include(doctest)
doctest_discover_tests(sphdrop_tests PROPERTIES ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")

# The layers (tools/check_layers.sh): the tree passes, and an upward include is refused.
add_test(NAME layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_check_layers.sh ${CMAKE_SOURCE_DIR})

# The plot scripts (app/plots/), run on synthetic outputs with Debian's python3-matplotlib.
add_test(NAME plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/plots/test_plots.sh ${CMAKE_SOURCE_DIR})

# VTK frames read back with VTK's own reader (python3-vtk9), not with the code that wrote them.
add_test(NAME vtk_frames_read_back COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/engine/io/test_vtk_frames.py
         $<TARGET_FILE:sphdrop>)

# Checkpoints: SIGKILL and SIGINT mid-run, resumed to the same checksum as an uninterrupted run.
add_test(NAME checkpoint_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/engine/io/test_checkpoint.sh $<TARGET_FILE:sphdrop>)

# Planned studies (app/studies/unit_runner.hpp): a coarse Table 1 direct and planned under GNU
# parallel -j 2, killed half-way and rerun, gives the same table1.csv and checksums.
add_test(NAME study_plan_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/studies/test_plan.sh $<TARGET_FILE:sphdrop>)
# The same under a single-node Slurm that the test starts and stops (installing slurm-wlm and
# munge with tools/setup-slurm.sh if they are missing; 77, skipped, only if it cannot).
add_test(NAME study_plan_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/studies/test_slurm.sh $<TARGET_FILE:sphdrop>
         ${CMAKE_SOURCE_DIR})
set_tests_properties(study_plan_slurm PROPERTIES SKIP_RETURN_CODE 77)

set_tests_properties(plots vtk_frames_read_back checkpoint_resume study_plan_parallel study_plan_slurm
                     PROPERTIES ENVIRONMENT "${SPH_TEST_ENVIRONMENT}")

include(GoogleTest)

# One test program per module folder: tests/<module>/*_test.cpp -> exsim_<module>_tests.
# In a unity build (the asan preset) a module's test files share batches, so their helpers in
# anonymous namespaces must have distinct names; shared ones live in tests/support/.
set(EXSIM_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
function(exsim_test_module module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(exsim_${module}_tests ${sources})
  target_link_libraries(exsim_${module}_tests PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main exsim_warnings)
  target_include_directories(exsim_${module}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(exsim_${module}_tests PRIVATE
    EXSIM_TEST_DATA_DIR="${EXSIM_TEST_DATA_DIR}"
    EXSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    EXSIM_BIN="$<TARGET_FILE:exsim>")
  gtest_discover_tests(exsim_${module}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
endfunction()

exsim_test_module(grid exsim::grid)
exsim_test_module(sensor exsim::sensor)
exsim_test_module(mapping exsim::mapping)
exsim_test_module(planning exsim::planning)
exsim_test_module(robot exsim::robot)
exsim_test_module(strategy exsim::strategy)
exsim_test_module(sim exsim::experiment)
exsim_test_module(reference exsim::reference)
exsim_test_module(experiment exsim::experiment)
exsim_test_module(render exsim::render)
# End-to-end tests drive the real binary.
exsim_test_module(cli exsim::core nlohmann_json::nlohmann_json)
if(TARGET exsim_cli_tests)
  add_dependencies(exsim_cli_tests exsim)
endif()

# The viewer (only when it is built): unit tests of its window-free parts and its command
# line errors; then, if xvfb-run exists, whole runs in a virtual X server.
if(TARGET exsim_viewer)
  exsim_test_module(viewer exsim_viewer)
  add_dependencies(exsim_viewer_tests exsim)
  find_program(EXSIM_XVFB_RUN xvfb-run)
  if(EXSIM_XVFB_RUN)
    add_executable(exsim_viewer_xvfb_tests viewer/view_window_xvfb.cpp)
    target_link_libraries(exsim_viewer_xvfb_tests PRIVATE exsim::core nlohmann_json::nlohmann_json
                                                          GTest::gtest GTest::gtest_main exsim_warnings)
    target_compile_definitions(exsim_viewer_xvfb_tests PRIVATE EXSIM_BIN="$<TARGET_FILE:exsim>"
                                                               EXSIM_XVFB_RUN="${EXSIM_XVFB_RUN}")
    add_dependencies(exsim_viewer_xvfb_tests exsim)
    # One virtual X server at a time: parallel 'xvfb-run -a' can race for a display number.
    gtest_discover_tests(exsim_viewer_xvfb_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS viewer RESOURCE_LOCK xvfb TIMEOUT 120)
  else()
    message(STATUS "exsim: xvfb-run not found, the viewer's window tests are skipped")
  endif()
endif()

# Sharded benches through a real, throwaway single-node Slurm cluster (munged, slurmctld,
# slurmd started and stopped by the script itself); skipped (77) when slurmctld is not
# installed. Not under the sanitizers: it tests the scripts and Slurm, not the code again.
if(NOT EXSIM_SANITIZE)
  add_test(NAME slurm_cluster
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_cluster_test.sh $<TARGET_FILE:exsim>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_cluster PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 150
                                                RESOURCE_LOCK slurm)
endif()
# An install into a temporary prefix, and a tiny project outside exsim built against it with
# find_package(exsim) that runs a short simulation (tests/install/).
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCXX=${CMAKE_CXX_COMPILER}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 900)
# The robustness suite's quick subset (scripts/robustness.sh --quick, issue 20): coarse map
# files under map.resolution_m: auto, forced 0.5 m cells, small and large robots, a 5 m
# scanner; every run complete with 0 contacts or stuck with a stated reason. A few seconds.
add_test(NAME robustness.quick
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/robustness.sh --quick --jobs 2
                 --exsim $<TARGET_FILE:exsim> --out ${CMAKE_CURRENT_BINARY_DIR}/robustness_quick)
set_tests_properties(robustness.quick PROPERTIES LABELS robustness TIMEOUT 600 PROCESSORS 2)

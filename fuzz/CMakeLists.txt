# Fuzz targets, one per input format (docs: README "Fuzzing"). Each *_fuzz.cpp defines
# LLVMFuzzerTestOneInput and is built twice:
#  - with clang and libFuzzer (EXSIM_BUILD_FUZZERS, the `fuzz` preset) as exsim_fuzz_<name>,
#    smoke-tested for EXSIM_FUZZ_SMOKE_S seconds over its seeds and regression inputs;
#  - with the main compiler (EXSIM_BUILD_TESTS, not EXSIM_SANITIZE) as exsim_fuzz_replay_<name>,
#    which runs the seeds and the regression corpus once, so the release build replays past
#    findings (the sanitizer builds replay them through the fuzz smoke).
# Seeds: fuzz/make_seeds.sh assembles them from the repo's maps, configs and test data plus
# the hand-made ones in fuzz/seeds/<name>/; findings live in fuzz/regression/<name>/.
set(EXSIM_FUZZ_SMOKE_S 3 CACHE STRING "Seconds each fuzz target runs in the test suite")
set(EXSIM_FUZZ_SEEDS_DIR ${CMAKE_BINARY_DIR}/fuzz/seeds)
set(EXSIM_FUZZ_REGRESSION_DIR ${CMAKE_CURRENT_SOURCE_DIR}/regression)

find_program(EXSIM_BASH bash REQUIRED)
add_test(NAME fuzz.seeds COMMAND ${EXSIM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.sh
                                 ${EXSIM_FUZZ_SEEDS_DIR})
set_tests_properties(fuzz.seeds PROPERTIES FIXTURES_SETUP exsim_fuzz_seeds LABELS fuzz)

if(EXSIM_BUILD_FUZZERS)
  add_custom_target(exsim_fuzzers)
endif()

function(exsim_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS;SOURCES" ${ARGN})
  set(sources ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp ${F_SOURCES})
  set(inputs ${EXSIM_FUZZ_SEEDS_DIR}/${name} ${EXSIM_FUZZ_REGRESSION_DIR}/${name})
  if(EXSIM_BUILD_FUZZERS)
    add_executable(exsim_fuzz_${name} ${sources})
    target_link_libraries(exsim_fuzz_${name} PRIVATE ${F_LIBS} exsim_warnings)
    target_include_directories(exsim_fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_options(exsim_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(exsim_fuzzers exsim_fuzz_${name})
    # New inputs go to the first folder (scratch, in the build tree); the others are read.
    set(scratch ${CMAKE_BINARY_DIR}/fuzz/smoke/${name})
    file(MAKE_DIRECTORY ${scratch})
    add_test(NAME fuzz.smoke.${name}
             COMMAND exsim_fuzz_${name} -max_total_time=${EXSIM_FUZZ_SMOKE_S} -timeout=20
                     -rss_limit_mb=2048 -malloc_limit_mb=512 -print_final_stats=1 ${scratch}
                     ${inputs})
    set_tests_properties(fuzz.smoke.${name} PROPERTIES FIXTURES_REQUIRED exsim_fuzz_seeds
                         LABELS fuzz TIMEOUT 300)
  endif()
  # Not in the sanitizer build: there the fuzz preset's smoke runs the same seeds and
  # regression inputs first, under clang's ASan + UBSan (and the asan tree builds faster).
  if(EXSIM_BUILD_TESTS AND NOT EXSIM_SANITIZE)
    add_executable(exsim_fuzz_replay_${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    target_link_libraries(exsim_fuzz_replay_${name} PRIVATE ${F_LIBS} exsim_warnings)
    target_include_directories(exsim_fuzz_replay_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    add_test(NAME fuzz.replay.${name} COMMAND exsim_fuzz_replay_${name} ${inputs})
    set_tests_properties(fuzz.replay.${name} PROPERTIES FIXTURES_REQUIRED exsim_fuzz_seeds
                         LABELS fuzz TIMEOUT 300)
  endif()
endfunction()

exsim_fuzz_target(ros_map LIBS exsim::grid)
exsim_fuzz_target(pgm LIBS exsim::grid)
exsim_fuzz_target(png LIBS exsim::grid)
exsim_fuzz_target(houseexpo LIBS exsim::grid)
exsim_fuzz_target(config_yaml LIBS exsim::sim)
exsim_fuzz_target(set LIBS exsim::sim)
exsim_fuzz_target(experiment LIBS exsim::experiment)
exsim_fuzz_target(input_script LIBS exsim::robot
                  SOURCES ${PROJECT_SOURCE_DIR}/src/viewer/input_script.cpp
                          ${PROJECT_SOURCE_DIR}/src/viewer/operator_input.cpp)
exsim_fuzz_target(run_csv LIBS exsim::experiment)

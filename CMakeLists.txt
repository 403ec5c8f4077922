cmake_minimum_required(VERSION 3.22)
project(exsim VERSION 0.1.0 DESCRIPTION "Exploration strategies for a robot with a rotating scanner" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Options exist only when exsim is the top-level project, so embedding it stays quiet.
if(PROJECT_IS_TOP_LEVEL)
  option(EXSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
  option(EXSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
  option(EXSIM_BUILD_VIEWER "Build the SDL2 + Dear ImGui viewer (skipped if SDL2 is missing)" ON)
  option(EXSIM_VALIDATE "Expensive invariant checks every tick (for tests)" OFF)
  option(EXSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
  option(EXSIM_BUILD_PYTHON "Build the Python module 'import exsim' (pybind11, /usr/bin/python3)" ON)
  option(EXSIM_BUILD_FUZZERS "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
else()
  set(EXSIM_BUILD_TESTS OFF)
  set(EXSIM_BUILD_BENCHMARKS OFF)
  set(EXSIM_BUILD_VIEWER OFF)
  set(EXSIM_BUILD_PYTHON OFF)
  set(EXSIM_BUILD_FUZZERS OFF)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_library(exsim_warnings INTERFACE)
target_compile_options(exsim_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(EXSIM_SANITIZE)
  target_compile_options(exsim_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
  target_link_options(exsim_warnings INTERFACE -fsanitize=address,undefined)
  target_compile_definitions(exsim_warnings INTERFACE EXSIM_SANITIZED=1)
endif()
if(EXSIM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EXSIM_BUILD_FUZZERS needs clang (libFuzzer); use the fuzz preset")
  endif()
  # Library code gets libFuzzer's coverage instrumentation without its main(); the fuzz
  # targets link -fsanitize=fuzzer themselves (fuzz/CMakeLists.txt).
  target_compile_options(exsim_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(exsim_warnings INTERFACE -fsanitize=address,undefined)
  target_compile_definitions(exsim_warnings INTERFACE EXSIM_SANITIZED=1)
endif()
if(EXSIM_VALIDATE)
  target_compile_definitions(exsim_warnings INTERFACE EXSIM_VALIDATE=1)
endif()

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# The reference tour's set cover (GLPK) and TSP heuristics (LEMON): Find modules in cmake/.
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(GLPK REQUIRED)
find_package(LEMON REQUIRED)

# Where the bundled maps live; the binary also honours EXSIM_MAPS_DIR at run time.
set(EXSIM_MAPS_DIR "${PROJECT_SOURCE_DIR}/maps")

add_subdirectory(src)

# cmake --install: the CLI, the module libraries, their headers under include/exsim/ and an
# exsimConfig.cmake, so that find_package(exsim CONFIG REQUIRED) gives exsim::core (README).
if(PROJECT_IS_TOP_LEVEL)
  include(CMakePackageConfigHelpers)
  # The static libraries name exsim_warnings (link options only, e.g. the sanitizers).
  set_target_properties(exsim_warnings PROPERTIES EXPORT_NAME warnings)
  install(TARGETS exsim_warnings EXPORT exsimTargets)
  set(EXSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/exsim)
  install(EXPORT exsimTargets NAMESPACE exsim:: DESTINATION ${EXSIM_INSTALL_CMAKEDIR})
  configure_package_config_file(cmake/exsimConfig.cmake.in
                                ${CMAKE_CURRENT_BINARY_DIR}/exsimConfig.cmake
                                INSTALL_DESTINATION ${EXSIM_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/exsimConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/exsimConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/exsimConfigVersion.cmake
                cmake/FindGLPK.cmake cmake/FindLEMON.cmake
          DESTINATION ${EXSIM_INSTALL_CMAKEDIR})
  # The real bundled maps; an installed exsim finds them with EXSIM_MAPS_DIR.
  install(DIRECTORY maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/exsim/maps)
endif()

if(EXSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(EXSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(EXSIM_BUILD_FUZZERS OR EXSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(fuzz)
endif()

if(EXSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

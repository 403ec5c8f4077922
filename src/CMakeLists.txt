# One static library per module, in the order data flows. A module may only link the ones
# before it, so the dependency direction is enforced by CMake, not by convention.
include(GNUInstallDirs)

function(exsim_module name)
  cmake_parse_arguments(M "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)  # a module still being written
    set(sources ${CMAKE_CURRENT_BINARY_DIR}/empty_${name}.cpp)
    file(WRITE ${sources} "")
  endif()
  add_library(exsim_${name} STATIC ${sources})
  add_library(exsim::${name} ALIAS exsim_${name})
  # Installed, the module's headers sit in include/exsim/<module>/: users write
  # <exsim/sim/simulation.h>, and include/exsim is on the path too so that the headers' own
  # "grid/cell.h" includes resolve (README "Installing").
  target_include_directories(exsim_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/exsim>)
  target_link_libraries(exsim_${name} PUBLIC ${M_DEPS} PRIVATE exsim_warnings ${M_PRIVATE_DEPS})
  set_target_properties(exsim_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  install(TARGETS exsim_${name} EXPORT exsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${name}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/exsim/${name} FILES_MATCHING PATTERN "*.h")
  # PIC code may have its functions interposed by default (GCC), which keeps GCC from
  # inlining a module's own functions into each other; nothing here is meant to be replaced.
  target_compile_options(exsim_${name} PRIVATE
                         $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endfunction()

exsim_module(grid PRIVATE_DEPS yaml-cpp PNG::PNG nlohmann_json::nlohmann_json)
target_compile_definitions(exsim_grid PRIVATE EXSIM_MAPS_DIR="${EXSIM_MAPS_DIR}")
exsim_module(sensor DEPS exsim::grid)
exsim_module(mapping DEPS exsim::grid exsim::sensor)
exsim_module(planning DEPS exsim::mapping)
exsim_module(robot DEPS exsim::planning)
exsim_module(strategy DEPS exsim::robot exsim::planning exsim::mapping)
exsim_module(sim DEPS exsim::strategy PRIVATE_DEPS yaml-cpp)
# The offline reference tour; GLPK and LEMON stay private (no public header includes them).
exsim_module(reference DEPS exsim::sim PRIVATE_DEPS GLPK::GLPK LEMON::LEMON)
# LEMON 1.3 calls std::allocator::construct/destroy, removed in C++20: its one file is C++17.
# Its ArrayMap constructs default (uninitialised) arcs: GCC's -Wmaybe-uninitialized fires in
# the inlined LEMON headers under the sanitizers, not in our code.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/reference/lemon_tsp.cpp
                            PROPERTIES COMPILE_OPTIONS "-std=c++17;-Wno-maybe-uninitialized")
exsim_module(experiment DEPS exsim::sim exsim::reference Threads::Threads PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)

# The core library: everything a user needs to simulate, no GUI and no file-format headers.
add_library(exsim_core INTERFACE)
add_library(exsim::core ALIAS exsim_core)
target_link_libraries(exsim_core INTERFACE exsim::experiment)
set_target_properties(exsim_core PROPERTIES EXPORT_NAME core)
install(TARGETS exsim_core EXPORT exsimTargets)

exsim_module(render DEPS exsim::core PRIVATE_DEPS PkgConfig::CAIRO PNG::PNG)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(exsim ${cli_sources})
target_link_libraries(exsim PRIVATE exsim::core exsim::render CLI11::CLI11 nlohmann_json::nlohmann_json
                                    yaml-cpp exsim_warnings)
target_compile_definitions(exsim PRIVATE EXSIM_VERSION="${PROJECT_VERSION}")
install(TARGETS exsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(EXSIM_BUILD_VIEWER)
  pkg_check_modules(SDL2 IMPORTED_TARGET sdl2)
  if(SDL2_FOUND AND EXISTS /usr/include/imgui/imgui.h AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/CMakeLists.txt)
    add_subdirectory(viewer)
    if(TARGET exsim_viewer)
      target_link_libraries(exsim PRIVATE exsim_viewer)
      target_compile_definitions(exsim PRIVATE EXSIM_HAS_VIEWER=1)
    endif()
  else()
    message(STATUS "exsim: SDL2 or Dear ImGui not found, the viewer is skipped")
  endif()
endif()

# CTest driver (cmake -P): installs the build tree BUILD_DIR into a fresh prefix under
# WORK_DIR, configures and builds tests/install/consumer against it with the same compiler,
# and runs it. Fails on any step.
foreach(v BUILD_DIR WORK_DIR SOURCE_DIR CXX BUILD_TYPE)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_test.cmake: -D${v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "install test: ${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/exsim include/exsim/sim/simulation.h include/exsim/grid/cell.h
          lib/cmake/exsim/exsimConfig.cmake lib/cmake/exsim/exsimTargets.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "install test: ${prefix}/${f} was not installed")
  endif()
endforeach()
step("configure the consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer
     -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX}
     -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
step("build the consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j 2)
step("run the consumer" ${WORK_DIR}/build/exsim_consumer)
message(STATUS "${step_output}")
if(NOT step_output MATCHES "consumer: map simple, [0-9]+ strategies, status ")
  message(FATAL_ERROR "install test: unexpected consumer output: ${step_output}")
endif()
file(REMOVE_RECURSE ${WORK_DIR})

# The Python package: exsim._exsim (pybind11) plus the pure-Python exsim package, laid out
# in the build tree as ${CMAKE_BINARY_DIR}/python/exsim so that PYTHONPATH=build/<preset>/python
# imports it. Built against Debian's interpreter (/usr/bin/python3) unless Python_EXECUTABLE
# says otherwise.
if(NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "exsim: ${Python_EXECUTABLE} with its headers or pybind11 not found, the Python "
                 "module is skipped (scripts/install-deps.sh installs them)")
  return()
endif()

set(EXSIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/exsim)

pybind11_add_module(exsim_python MODULE
  src/module.cpp src/py_context.cpp src/py_selector.cpp)
set_target_properties(exsim_python PROPERTIES
  OUTPUT_NAME _exsim
  LIBRARY_OUTPUT_DIRECTORY ${EXSIM_PYTHON_DIR})
target_link_libraries(exsim_python PRIVATE exsim::core exsim::render exsim_warnings)
target_compile_definitions(exsim_python PRIVATE EXSIM_VERSION="${PROJECT_VERSION}")

# The pure-Python files, copied next to the module at build time.
file(GLOB exsim_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exsim/*.py)
set(copied)
foreach(f ${exsim_python_sources})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${EXSIM_PYTHON_DIR}/${n}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${EXSIM_PYTHON_DIR}/${n}
                     DEPENDS ${f} VERBATIM)
  list(APPEND copied ${EXSIM_PYTHON_DIR}/${n})
endforeach()
add_custom_target(exsim_python_files ALL DEPENDS ${copied})
add_dependencies(exsim_python exsim_python_files)

# cmake --install puts the package where the interpreter looks for it: on Debian
# <prefix>/lib/python3.X/dist-packages (/usr/local by default, on /usr/bin/python3's path),
# elsewhere .../site-packages; -DEXSIM_PYTHON_INSTALL_DIR=... (relative to the prefix, or
# absolute) overrides it.
if(NOT DEFINED EXSIM_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('purelib'))"
                  OUTPUT_VARIABLE purelib OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(purelib MATCHES "dist-packages")
    set(site dist-packages)
  else()
    set(site site-packages)
  endif()
  set(EXSIM_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${site})
endif()
install(TARGETS exsim_python LIBRARY DESTINATION ${EXSIM_PYTHON_INSTALL_DIR}/exsim)
install(FILES ${exsim_python_sources} DESTINATION ${EXSIM_PYTHON_INSTALL_DIR}/exsim)

if(EXSIM_BUILD_TESTS)
  set(py_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "EXSIM_CLI=${CMAKE_BINARY_DIR}/bin/exsim"
             "PYTHONDONTWRITEBYTECODE=1")
  if(EXSIM_SANITIZE)
    # The interpreter is not built with ASan: the runtime must be loaded first. Leaks of
    # the interpreter itself are not ours to report.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                    OUTPUT_VARIABLE libubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND py_env "LD_PRELOAD=${libasan}:${libubsan}"
                "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  add_test(NAME python_tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${py_env}" TIMEOUT 600)
endif()

# Finds LEMON (Debian liblemon-dev) through its lemonConfig.cmake, which sets variables only:
# defines the imported target LEMON::LEMON.
find_package(lemon CONFIG QUIET)
find_path(LEMON_INCLUDE_DIR lemon/christofides_tsp.h HINTS ${LEMON_INCLUDE_DIRS})
find_library(LEMON_LIBRARY NAMES emon lemon HINTS ${LEMON_LIBRARIES})
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LEMON REQUIRED_VARS LEMON_LIBRARY LEMON_INCLUDE_DIR)
if(LEMON_FOUND AND NOT TARGET LEMON::LEMON)
  add_library(LEMON::LEMON UNKNOWN IMPORTED)
  set_target_properties(LEMON::LEMON PROPERTIES IMPORTED_LOCATION "${LEMON_LIBRARY}"
                                                INTERFACE_INCLUDE_DIRECTORIES "${LEMON_INCLUDE_DIR}")
endif()
mark_as_advanced(LEMON_INCLUDE_DIR LEMON_LIBRARY)

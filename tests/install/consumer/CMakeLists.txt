# A project outside exsim that uses an installed exsim, as a user's would.
cmake_minimum_required(VERSION 3.22)
project(exsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(exsim CONFIG REQUIRED)

# Every installed header of exsim::core, each included in one file that fails to compile if
# yaml-cpp, libpng, Cairo or SDL got in (include/exsim/render is exsim::render, not core).
get_target_property(includes exsim::grid INTERFACE_INCLUDE_DIRECTORIES)
list(GET includes 0 include_root)
set(all_headers "")
foreach(module grid sensor mapping planning robot strategy sim experiment)
  file(GLOB headers RELATIVE ${include_root} ${include_root}/exsim/${module}/*.h)
  list(SORT headers)
  foreach(h ${headers})
    string(APPEND all_headers "#include <${h}>\n")
  endforeach()
endforeach()
if(all_headers STREQUAL "")
  message(FATAL_ERROR "no exsim headers found under ${include_root}/exsim")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/all_core_headers.cpp
     "${all_headers}"
     "#if defined(YAML_H_62B23520_7C8E_11DE_8A39_0800200C9A66) || defined(YAML_CPP_API)\n"
     "#error an exsim::core header includes yaml-cpp\n#endif\n"
     "#if defined(PNG_H) || defined(PNG_LIBPNG_VER)\n#error an exsim::core header includes png.h\n#endif\n"
     "#if defined(CAIRO_H) || defined(CAIRO_VERSION_MAJOR)\n#error an exsim::core header includes Cairo\n#endif\n"
     "#if defined(SDL_h_) || defined(SDL_MAJOR_VERSION)\n#error an exsim::core header includes SDL\n#endif\n"
     "int exsimConsumerHeaderCount() { return 1; }\n")

add_executable(exsim_consumer main.cpp ${CMAKE_CURRENT_BINARY_DIR}/all_core_headers.cpp)
target_link_libraries(exsim_consumer PRIVATE exsim::core)

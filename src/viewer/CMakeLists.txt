# The live viewer: SDL2 window, SDL_Renderer drawing, Dear ImGui panel. Optional: without
# Dear ImGui's SDL back ends no exsim_viewer target is made and exsim builds without `view`.
#
# Debian's libimgui-dev ships the library (pkg-config imgui) and the back-end headers, but the
# back-end sources only as examples; they are compiled here, from the same package (1.86), so
# headers, sources and library always match.
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
set(EXSIM_IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Folder with Dear ImGui's imgui_impl_sdl.cpp and imgui_impl_sdlrenderer.cpp")
find_path(EXSIM_IMGUI_BACKEND_HEADERS imgui_impl_sdlrenderer.h
          PATHS /usr/include/imgui/backends ${EXSIM_IMGUI_BACKENDS_DIR} NO_DEFAULT_PATH)
if(NOT IMGUI_FOUND OR NOT EXSIM_IMGUI_BACKEND_HEADERS
   OR NOT EXISTS ${EXSIM_IMGUI_BACKENDS_DIR}/imgui_impl_sdl.cpp
   OR NOT EXISTS ${EXSIM_IMGUI_BACKENDS_DIR}/imgui_impl_sdlrenderer.cpp)
  message(STATUS "exsim: Dear ImGui (pkg-config imgui) or its SDL back ends not found, the viewer is skipped")
  return()
endif()
if(SDL2_VERSION VERSION_LESS 2.0.18)
  message(STATUS "exsim: SDL ${SDL2_VERSION} < 2.0.18 (no SDL_RenderGeometry), the viewer is skipped")
  return()
endif()
message(STATUS "exsim: viewer with SDL ${SDL2_VERSION} and Dear ImGui ${IMGUI_VERSION}")

# Third-party code: built as is, without exsim's warning flags.
add_library(exsim_imgui_sdl STATIC ${EXSIM_IMGUI_BACKENDS_DIR}/imgui_impl_sdl.cpp
                                   ${EXSIM_IMGUI_BACKENDS_DIR}/imgui_impl_sdlrenderer.cpp)
target_include_directories(exsim_imgui_sdl PUBLIC ${EXSIM_IMGUI_BACKEND_HEADERS})
target_link_libraries(exsim_imgui_sdl PUBLIC PkgConfig::IMGUI PkgConfig::SDL2)
target_compile_options(exsim_imgui_sdl PRIVATE -w)
set_target_properties(exsim_imgui_sdl PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(exsim_viewer STATIC ${viewer_sources})
add_library(exsim::viewer ALIAS exsim_viewer)
target_include_directories(exsim_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(exsim_viewer PUBLIC exsim::core exsim::render PkgConfig::SDL2
                                   PRIVATE exsim_imgui_sdl PkgConfig::IMGUI exsim_warnings)
set_target_properties(exsim_viewer PROPERTIES POSITION_INDEPENDENT_CODE ON)

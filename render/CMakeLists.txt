# gdch_render: draws core's data. ImGui draw lists on OpenGL (studio and off-screen through
# EGL) and SVG. Depends on core, ImGui and OpenGL/EGL; never on GLFW.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_library(IMGUI_LIBRARY imgui REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends CACHE INTERNAL "")

add_library(gdch_render STATIC
  scene.cpp
  palette.cpp
  view_transform.cpp
  canvas.cpp
  svg_canvas.cpp
  imgui_canvas.cpp
  scene_builder.cpp
  scene_overlay.cpp
  publication.cpp
  plot.cpp
  utility_view.cpp
  belief_view.cpp
  tree_view.cpp
  population_view.cpp
  offscreen_renderer.cpp
  figure.cpp
  assets.cpp
  ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
)
# the backend is the package's code: its warnings are not ours, and its bundled GL loader
# indexes past a function-pointer array (reported by UBSan in imgui_impl_opengl3_loader.h), so
# it is built without the sanitizers (docs/reliability.md)
set_source_files_properties(${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp PROPERTIES COMPILE_OPTIONS "-w;-fno-sanitize=all")
target_include_directories(gdch_render PUBLIC ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gdch>)
target_link_libraries(gdch_render PUBLIC gdch_core ${IMGUI_LIBRARY} stb OpenGL::OpenGL OpenGL::EGL ${CMAKE_DL_LIBS})
# the assets folder (render/assets.h): $GDCH_ASSETS_DIR, else the source tree's, else
# the installed copy
target_compile_definitions(gdch_render PRIVATE GDCH_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
                           GDCH_INSTALLED_ASSETS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/gdch/assets")

set_target_properties(gdch_render PROPERTIES EXPORT_NAME render)
install(TARGETS gdch_render EXPORT gdchTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gdch/render
        FILES_MATCHING PATTERN "*.h")

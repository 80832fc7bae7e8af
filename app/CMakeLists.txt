# gdch: the command-line tool.
add_library(gdch_cli STATIC
  cli/arguments.cpp
  cli/scenario_loading.cpp
  cli/verb_new.cpp
  cli/verb_validate.cpp
  cli/verb_tree.cpp
  cli/verb_solve.cpp
  cli/verb_simulate.cpp
  cli/verb_export.cpp
  cli/verb_import.cpp
  cli/verb_sweep.cpp
  cli/verb_render.cpp
  cli/interrupt.cpp
  cli/data_arguments.cpp
  cli/output_folder.cpp
  cli/verb_extract.cpp
  cli/verb_match.cpp
  cli/verb_estimate.cpp
  cli/verb_synth.cpp
)
target_link_libraries(gdch_cli PUBLIC gdch_core gdch_render)

add_executable(gdch cli/main.cpp)
target_link_libraries(gdch PRIVATE gdch_cli)

# gdch-studio: the editing model (no window: unit-tested), the panels (ImGui draw lists
# only: benchmarked headless) and the window layer (GLFW + the ImGui backends).
add_library(gdch_studio_core STATIC
  studio/undo_stack.cpp
  studio/solve_job.cpp
  studio/app_state.cpp
  studio/studio_script.cpp
  studio/sweep_job.cpp
  studio/document_guard.cpp
  studio/document_exchange.cpp
  studio/layout.cpp
  studio/user_messages.cpp
)
target_link_libraries(gdch_studio_core PUBLIC gdch_core)
target_include_directories(gdch_studio_core PUBLIC ${PROJECT_SOURCE_DIR})

find_package(glfw3 3.3 REQUIRED)
add_library(gdch_studio_ui STATIC
  studio/studio_ui.cpp
  studio/menu_bar.cpp
  studio/canvas_panel.cpp
  studio/inspector_panel.cpp
  studio/game_panel.cpp
  studio/tree_panel.cpp
  studio/beliefs_panel.cpp
  studio/history_panel.cpp
  studio/utilities_panel.cpp
  studio/sweep_panel.cpp
  studio/population_panel.cpp
  studio/road_panel.cpp
)
# GLFW's header is read for key codes only (io.KeysDown is indexed by GLFW key in 1.86)
target_link_libraries(gdch_studio_ui PUBLIC gdch_studio_core gdch_render)
target_include_directories(gdch_studio_ui PRIVATE $<TARGET_PROPERTY:glfw,INTERFACE_INCLUDE_DIRECTORIES>)

add_executable(gdch-studio studio/main.cpp ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp)
set_source_files_properties(${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp PROPERTIES COMPILE_OPTIONS "-w;-fno-sanitize=all")
target_link_libraries(gdch-studio PRIVATE gdch_studio_ui glfw)
target_compile_definitions(gdch-studio PRIVATE GDCH_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios"
                                               GDCH_INSTALLED_SCENARIOS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/gdch/scenarios")
install(TARGETS gdch gdch-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

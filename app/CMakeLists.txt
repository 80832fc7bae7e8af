# gdch: the command-line tool.
add_library(gdch_cli STATIC
  cli/arguments.cpp
  cli/scenario_loading.cpp
  cli/verb_new.cpp
  cli/verb_validate.cpp
  cli/verb_tree.cpp
  cli/verb_solve.cpp
  cli/verb_simulate.cpp
  cli/verb_sweep.cpp
  cli/verb_render.cpp
  cli/interrupt.cpp
  cli/data_arguments.cpp
  cli/verb_extract.cpp
  cli/verb_match.cpp
  cli/verb_synth.cpp
)
target_link_libraries(gdch_cli PUBLIC gdch_core gdch_render)

add_executable(gdch cli/main.cpp)
target_link_libraries(gdch PRIVATE gdch_cli)

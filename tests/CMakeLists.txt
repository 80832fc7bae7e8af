find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

# [SECTION] core
add_executable(gdch_core_tests
  core/test_main.cpp
  core/base/huge_page_allocator_test.cpp
  core/base/parallel_for_test.cpp
  core/base/index_arena_test.cpp
  core/base/printable_text_test.cpp
  core/base/bootstrap_test.cpp
  core/geom/polyline_test.cpp
  core/geom/path_test.cpp
  core/geom/footprint_test.cpp
  core/geom/plan_curve_test.cpp
  core/road/lane_graph_test.cpp
  core/traj/speed_profile_test.cpp
  core/traj/trajectory_generator_test.cpp
  core/traj/trajectory_name_test.cpp
  core/utility/safety_curve_test.cpp
  core/utility/combined_utility_test.cpp
  core/io/scenario_json_test.cpp
  core/io/bad_input_corpus_test.cpp
  core/io/fuzz_regressions_test.cpp
  core/io/openscenario_export_test.cpp
  core/io/opendrive_export_test.cpp
  core/scenario/scenario_templates_test.cpp
  core/scenario/scenario_fields_test.cpp
  core/tree/game_tree_test.cpp
  core/tree/sample_gap_test.cpp
  core/model/consistent_cells_test.cpp
  core/model/hand_built_games_test.cpp
  core/model/model_properties_test.cpp
  core/model/impatient_test.cpp
  core/model/model_spec_test.cpp
  core/model/shared_node_table_test.cpp
  core/model/solver_groups_test.cpp
  core/model/added_model_test.cpp
  core/model/path_value_test.cpp
  core/model/step_safety_test.cpp
  core/model/robust_beliefs_test.cpp
  core/sim/escape_path_test.cpp
  core/sim/rollout_test.cpp
  core/data/dataset_readers_test.cpp
  core/data/game_extraction_test.cpp
  core/data/row_checks_test.cpp
  core/data/match_rate_test.cpp
  core/data/population_estimate_test.cpp
  core/data/observed_play_test.cpp
  core/data/commonroad_format_test.cpp
  core/data/commonroad_import_test.cpp
)
target_link_libraries(gdch_core_tests PRIVATE gdch_core doctest::doctest pugixml::pugixml)
target_compile_definitions(gdch_core_tests PRIVATE GDCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(gdch_core_tests PROPERTIES LABELS "core")

# [SECTION] studies: every model on the shipped scenarios, sweeps (label "study": long
# under sanitizers, run in the Release pass of CI)
add_executable(gdch_study_tests
  core/test_main.cpp
  core/model/scenario_models_test.cpp
  core/sim/sweep_test.cpp
  core/data/ground_truth_test.cpp
  core/data/population_ground_truth_test.cpp
)
target_link_libraries(gdch_study_tests PRIVATE gdch_core doctest::doctest)
target_compile_definitions(gdch_study_tests PRIVATE GDCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(gdch_study_tests TEST_PREFIX "study: " PROPERTIES LABELS "study")

# [SECTION] render (off-screen OpenGL through EGL on Mesa, no display)
add_executable(gdch_render_tests core/test_main.cpp render/render_test.cpp render/scene_overlay_test.cpp
               render/palette_test.cpp render/population_view_test.cpp)
target_link_libraries(gdch_render_tests PRIVATE gdch_render doctest::doctest)
target_compile_definitions(gdch_render_tests PRIVATE GDCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Mesa's llvmpipe keeps JIT state (allocated from LLVM-generated code, so no suppression can
# name it) until exit: leak detection is off for the GL tests, every other sanitizer check stays
doctest_discover_tests(gdch_render_tests TEST_PREFIX "render: " PROPERTIES LABELS "render" ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")

# [SECTION] studio: the editing model without a window, and end to end under Xvfb
add_executable(gdch_studio_tests core/test_main.cpp studio/app_state_test.cpp studio/document_guard_test.cpp
               studio/layout_test.cpp studio/user_messages_test.cpp studio/document_exchange_test.cpp)
target_link_libraries(gdch_studio_tests PRIVATE gdch_studio_core doctest::doctest pugixml::pugixml)
target_compile_definitions(gdch_studio_tests PRIVATE GDCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(gdch_studio_tests TEST_PREFIX "studio: " PROPERTIES LABELS "studio")
add_test(NAME studio.end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/studio/end_to_end_test.sh $<TARGET_FILE:gdch-studio> ${PROJECT_SOURCE_DIR})
set_tests_properties(studio.end_to_end PROPERTIES LABELS "studio;long")
# the installed package and an outside project built against it (long: it builds a project)
add_test(NAME install.package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.package PROPERTIES LABELS "long")
# keys and clicks from xdotool into a real window: serial, so no other window races them
add_test(NAME studio.window
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/studio/window_test.sh $<TARGET_FILE:gdch-studio> ${PROJECT_SOURCE_DIR})
set_tests_properties(studio.window PROPERTIES LABELS "studio;long;window" RUN_SERIAL TRUE)

# [SECTION] command line
add_test(NAME cli.bad_input_corpus
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_corpus.sh $<TARGET_FILE:gdch> ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)
add_test(NAME cli.verbs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/verbs_test.sh $<TARGET_FILE:gdch> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_test.sh $<TARGET_FILE:gdch> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.bad_recordings_corpus
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_recordings_corpus.sh $<TARGET_FILE:gdch>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/bad-recordings)
set_tests_properties(cli.bad_input_corpus cli.bad_recordings_corpus PROPERTIES LABELS "cli")
add_test(NAME cli.data_verbs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/data_verbs_test.sh $<TARGET_FILE:gdch> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.verbs cli.sweep cli.data_verbs PROPERTIES LABELS "cli;long")

# [SECTION] scripts: the paper's evidence in its small mode (the full study is scripts/reproduce.sh)
add_test(NAME scripts.reproduce_small
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/reproduce_test.sh $<TARGET_FILE:gdch> ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.reproduce_small PROPERTIES LABELS "study")

# [SECTION] architecture: every #include against the module graph core/CMakeLists.txt
# declares (and the check itself rejects planted violations)
add_test(NAME architecture.includes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/include_check_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/core_modules.txt)
set_tests_properties(architecture.includes PROPERTIES LABELS "architecture")

# [SECTION] a guard: doctest_discover_tests splits test names at ';' (a CMake list), and the
# halves then match no test and pass without running anything
add_test(NAME tests.no_semicolon_in_names
         COMMAND bash -c "! grep -rn 'TEST_CASE(\"[^\"]*;' ${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(tests.no_semicolon_in_names PROPERTIES LABELS "core")

# [SECTION] benchmarks: CI only checks that they run (scripts/bench.sh measures)
if(TARGET gdch_bench)
  add_test(NAME bench.runs COMMAND gdch_bench --benchmark_filter=Kernel|Exact|TreeBuild/lt --benchmark_min_time=0.01)
  set_tests_properties(bench.runs PROPERTIES LABELS "bench")
endif()

# [SECTION] python: the module's pytest suite and its examples, against the CLI (not built
# with the sanitizers; label python)
if(TARGET gdch_python)
  set(python_env "PYTHONPATH=${GDCH_PYTHON_PACKAGE_PARENT}" "GDCH_CLI=$<TARGET_FILE:gdch>"
      "GDCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME python.pytest
           COMMAND ${GDCH_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES LABELS "python;long" ENVIRONMENT "${python_env}")
  if(TARGET gdch_bench)  # the Python-against-C++ benchmark runs (scripts/bench.sh measures)
    add_test(NAME python.bench_runs
             COMMAND ${GDCH_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/python_solve.py $<TARGET_FILE:gdch_bench> --rounds 1)
    set_tests_properties(python.bench_runs PROPERTIES LABELS "python;bench" ENVIRONMENT "${python_env}")
  endif()
endif()

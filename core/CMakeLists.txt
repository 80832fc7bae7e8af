# The engine: one static library per module, pure C++17 with Eigen (nlohmann-json only in
# io/). Each module links exactly the modules below it that it uses; that graph is the
# architecture (docs/architecture.md) and scripts/check_includes.py, run by the tests, fails
# on any #include that climbs it. gdch::core is the umbrella over all of them.

# gdch_add_module(NAME SOURCES... [DEPENDS modules...] [PRIVATE_LIBS libs...])
# Adds the target gdch_NAME over the module's sources and records NAME and its
# dependencies in the module graph written to the build tree for the include check.
function(gdch_add_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS;PRIVATE_LIBS")
  set(target gdch_${name})
  if(arg_SOURCES)
    add_library(${target} STATIC ${arg_SOURCES})
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  foreach(dep IN LISTS arg_DEPENDS)
    target_link_libraries(${target} ${scope} gdch_${dep})
  endforeach()
  if(arg_PRIVATE_LIBS)
    target_link_libraries(${target} PRIVATE ${arg_PRIVATE_LIBS})
  endif()
  set_property(GLOBAL APPEND PROPERTY GDCH_MODULES ${name})
  set_property(GLOBAL PROPERTY GDCH_MODULE_DEPS_${name} "${arg_DEPENDS}")
endfunction()

# [SECTION] modules, lowest first
gdch_add_module(base
  SOURCES base/atomic_file.cpp base/bootstrap.cpp base/printable_text.cpp)
# headers by their path from the project root ("core/base/..."), also when installed; the
# generated version header beside them in the build tree
configure_file(base/version.h.in ${PROJECT_BINARY_DIR}/include/core/base/version.h @ONLY)
target_include_directories(gdch_base PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                            $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/gdch>)
target_link_libraries(gdch_base PUBLIC Eigen3::Eigen Threads::Threads)

gdch_add_module(geom
  SOURCES geom/polyline.cpp geom/path.cpp geom/footprint.cpp geom/plan_curve.cpp
  DEPENDS base)

gdch_add_module(road
  SOURCES road/road.cpp road/road_templates.cpp road/lane_graph.cpp
  DEPENDS geom)

gdch_add_module(scenario
  SOURCES scenario/scenario.cpp scenario/scenario_fields.cpp scenario/scenario_templates.cpp
          scenario/world.cpp
  DEPENDS road)

gdch_add_module(traj
  SOURCES traj/speed_profile.cpp traj/trajectory_generator.cpp traj/trajectory_name.cpp
  DEPENDS scenario)

gdch_add_module(utility
  SOURCES utility/safety_curve.cpp utility/combined_utility.cpp
  DEPENDS scenario)

gdch_add_module(tree
  SOURCES tree/vehicle_lattice.cpp tree/tree_budget.cpp tree/game_tree.cpp
          tree/packed_samples.cpp tree/sample_gap.cpp tree/tree_summary.cpp
  DEPENDS traj utility)

gdch_add_module(model
  SOURCES model/node_view.cpp model/path_value.cpp model/model_options.cpp
          model/solution.cpp model/model_registry.cpp model/model_spec.cpp model/solve_session.cpp
          model/automaton.cpp model/consistent_cells.cpp model/one_step_response.cpp
          model/subgame_perfect.cpp model/satisficing.cpp model/level_k_beliefs.cpp
          model/level_k.cpp model/robust_beliefs.cpp model/robust.cpp
          model/maxmax_model.cpp model/maxmin_model.cpp model/ac_model.cpp
          model/nac_model.cpp model/impatient.cpp model/impatient_model.cpp
          model/level_k_model.cpp model/qlk_level0.cpp
          model/qlk_solver.cpp model/qlk_ahead.cpp model/qlk_model.cpp
          model/spne_model.cpp model/sspe_model.cpp model/mspe_model.cpp
          model/robust_model.cpp model/solve_play.cpp
  DEPENDS tree)

gdch_add_module(check
  SOURCES check/scenario_check.cpp
  DEPENDS model)

gdch_add_module(sim
  SOURCES sim/escape_path.cpp sim/outcome_evaluations.cpp sim/rollout.cpp sim/step_crash.cpp sim/success_predicate.cpp sim/sweep.cpp
  DEPENDS check)

gdch_add_module(data
  SOURCES data/csv_stream.cpp data/text_table.cpp data/recording.cpp data/row_checks.cpp
          data/track_geometry.cpp
          data/ind_format.cpp data/interaction_format.cpp data/ngsim_format.cpp
          data/dataset_format.cpp data/observed_play.cpp data/game_extraction.cpp
          data/match_rate.cpp data/observation_likelihood.cpp data/population_estimate.cpp
          data/synthetic_traffic.cpp data/xml_place.cpp data/commonroad_elements.cpp data/commonroad_format.cpp data/commonroad_import.cpp
  DEPENDS sim
  PRIVATE_LIBS pugixml::pugixml)

gdch_add_module(io
  SOURCES io/json_reader.cpp io/scenario_json.cpp io/sweep_files.cpp io/simulation_json.cpp
          io/tree_summary_json.cpp io/solve_json.cpp io/tree_dump.cpp io/match_files.cpp
          io/extraction_files.cpp io/json_duplicate_keys.cpp io/trajectories_csv.cpp
          io/xml_text.cpp io/openscenario_export.cpp io/opendrive_export.cpp io/commonroad_export.cpp
          io/exchange_files.cpp io/estimate_files.cpp
  DEPENDS data
  PRIVATE_LIBS nlohmann_json::nlohmann_json)

# the public API (core/api/gdch.h): the whole path in a few calls, over every module
gdch_add_module(api
  SOURCES api/gdch.cpp
  DEPENDS io)

# [SECTION] the umbrella
add_library(gdch_core INTERFACE)
target_link_libraries(gdch_core INTERFACE gdch_api)
add_library(gdch::core ALIAS gdch_core)

# [SECTION] install: every module (exported as gdch::NAME, the umbrella as gdch::core) and
# every header, by its path from the project root, under include/gdch/
get_property(modules GLOBAL PROPERTY GDCH_MODULES)
set(installed gdch_core)
foreach(m IN LISTS modules)
  set_target_properties(gdch_${m} PROPERTIES EXPORT_NAME ${m})
  list(APPEND installed gdch_${m})
endforeach()
set_target_properties(gdch_core PROPERTIES EXPORT_NAME core)
install(TARGETS ${installed} EXPORT gdchTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gdch/core
        FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/core/base/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gdch/core/base)

# [SECTION] the graph, for scripts/check_includes.py (one line per module: NAME: DEPS...)
get_property(modules GLOBAL PROPERTY GDCH_MODULES)
set(graph "")
foreach(m IN LISTS modules)
  get_property(deps GLOBAL PROPERTY GDCH_MODULE_DEPS_${m})
  string(REPLACE ";" " " deps "${deps}")
  string(APPEND graph "${m}: ${deps}\n")
endforeach()
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/core_modules.txt CONTENT "${graph}")

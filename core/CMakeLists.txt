# gdch_core: the engine. Pure C++17 with Eigen; nlohmann-json only inside io/.
add_library(gdch_core STATIC
  geom/polyline.cpp
  geom/path.cpp
  geom/footprint.cpp
  road/road.cpp
  road/road_templates.cpp
  scenario/scenario_templates.cpp
  scenario/scenario.cpp
  scenario/scenario_check.cpp
  scenario/scenario_fields.cpp
  scenario/world.cpp
  io/atomic_file.cpp
  io/json_reader.cpp
  io/scenario_json.cpp
  traj/speed_profile.cpp
  traj/trajectory_generator.cpp
  utility/safety_curve.cpp
  utility/combined_utility.cpp
  tree/vehicle_lattice.cpp
  tree/tree_budget.cpp
  tree/game_tree.cpp
  tree/tree_summary.cpp
  io/tree_summary_json.cpp
)
target_include_directories(gdch_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gdch_core PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)

# libFuzzer targets (scripts/fuzz.sh); configured only with -DGDCH_FUZZ=ON and clang.
add_executable(scenario_fuzz scenario_fuzz.cpp)
target_link_libraries(scenario_fuzz PRIVATE gdch_core)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)

set(formats ind interaction ngsim commonroad)
foreach(index RANGE 3)
  list(GET formats ${index} format)
  add_executable(${format}_fuzz dataset_fuzz.cpp)
  target_compile_definitions(${format}_fuzz PRIVATE GDCH_FUZZ_FORMAT=${index})
  target_link_libraries(${format}_fuzz PRIVATE gdch_core)
  target_link_options(${format}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(commonroad_import_fuzz commonroad_import_fuzz.cpp)
target_link_libraries(commonroad_import_fuzz PRIVATE gdch_core)
target_link_options(commonroad_import_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(estimate_fuzz estimate_fuzz.cpp)
target_link_libraries(estimate_fuzz PRIVATE gdch_core)
target_link_options(estimate_fuzz PRIVATE -fsanitize=fuzzer)

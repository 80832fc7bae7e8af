# libFuzzer targets (scripts/fuzz.sh); configured only with -DGDCH_FUZZ=ON and clang.
add_executable(scenario_fuzz scenario_fuzz.cpp)
target_link_libraries(scenario_fuzz PRIVATE gdch_core)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)

# Google Benchmark suites (scripts/bench.sh). CI only checks that they run.
find_package(benchmark REQUIRED)
add_executable(gdch_bench engine_bench.cpp studio_bench.cpp)
target_link_libraries(gdch_bench PRIVATE gdch_core gdch_studio_ui benchmark::benchmark)
target_compile_definitions(gdch_bench PRIVATE GDCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# the scaling study (docs/performance.md): not a benchmark loop, one measured pass per point
add_executable(gdch_scaling scaling.cpp)
target_link_libraries(gdch_scaling PRIVATE gdch_core gdch_render)
target_compile_definitions(gdch_scaling PRIVATE GDCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# a digest of every tree table and every model's result at every node of the shipped
# scenarios, compared before and after a change to the engine (docs/performance.md)
add_executable(gdch_result_digest result_digest.cpp)
target_link_libraries(gdch_result_digest PRIVATE gdch_core)

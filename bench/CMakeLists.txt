# Google Benchmark suites (scripts/bench.sh). CI only checks that they run.
find_package(benchmark REQUIRED)
add_executable(gdch_bench engine_bench.cpp studio_bench.cpp)
target_link_libraries(gdch_bench PRIVATE gdch_core gdch_studio_ui benchmark::benchmark)
target_compile_definitions(gdch_bench PRIVATE GDCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# the scaling study (docs/performance.md): not a benchmark loop, one measured pass per point
add_executable(gdch_scaling scaling.cpp)
target_link_libraries(gdch_scaling PRIVATE gdch_core gdch_render)
target_compile_definitions(gdch_scaling PRIVATE GDCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

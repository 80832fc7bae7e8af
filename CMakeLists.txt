cmake_minimum_required(VERSION 3.18)
project(gdch VERSION 0.1.0 LANGUAGES CXX)

# [SECTION] options
option(GDCH_BUILD_TESTS "Build the doctest suites and register them with ctest" ON)
option(GDCH_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(GDCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GDCH_FUZZ "Build the libFuzzer targets (clang only; implies the sanitizers)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_compile_options(-Wall -Wextra)
if(GDCH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(GDCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# [SECTION] dependencies (Debian packages only, see scripts/deps.sh)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# [SECTION] layers: app -> render -> core
add_subdirectory(core)
if(NOT GDCH_FUZZ)
  add_subdirectory(app)
endif()
if(GDCH_BUILD_BENCHMARKS AND NOT GDCH_FUZZ)
  add_subdirectory(bench)
endif()

# [SECTION] tests
if(GDCH_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(GDCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

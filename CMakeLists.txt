cmake_minimum_required(VERSION 3.18)
project(gdch VERSION 0.1.0 LANGUAGES CXX)

# [SECTION] options (tests and benchmarks only when gdch is the top-level project)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(gdch_top_level ON)
else()
  set(gdch_top_level OFF)
endif()
option(GDCH_BUILD_TESTS "Build the doctest suites and register them with ctest" ${gdch_top_level})
option(GDCH_BUILD_BENCHMARKS "Build the Google Benchmark suites" ${gdch_top_level})
option(GDCH_BUILD_RENDER "Build the renderer (ImGui, OpenGL/EGL); off: the engine alone" ON)
option(GDCH_BUILD_APPS "Build the gdch CLI and the studio (needs the renderer and GLFW)" ON)
option(GDCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GDCH_FUZZ "Build the libFuzzer targets (clang only; implies the sanitizers)" OFF)
# the Python module (pybind11): AUTO builds it when pybind11 and Python's headers are found
set(GDCH_BUILD_PYTHON AUTO CACHE STRING "Build the Python module: ON, OFF or AUTO")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# position-independent everywhere: the libraries link into the Python module (a shared
# object) as they are, and the CLI runs the same code
if(NOT DEFINED CMAKE_POSITION_INDEPENDENT_CODE)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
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

if(NOT GDCH_BUILD_RENDER)
  set(GDCH_BUILD_APPS OFF)
endif()
include(GNUInstallDirs)

# [SECTION] layers: app -> render -> core
add_subdirectory(core)
if(GDCH_BUILD_RENDER AND NOT GDCH_FUZZ)
  add_subdirectory(render)
endif()
if(GDCH_BUILD_APPS AND NOT GDCH_FUZZ)
  add_subdirectory(app)
endif()
if(GDCH_BUILD_BENCHMARKS AND GDCH_BUILD_APPS AND NOT GDCH_FUZZ)
  add_subdirectory(bench)
endif()

# (not with the sanitizers: an ASan-built extension does not load into an uninstrumented python)
if(NOT GDCH_BUILD_PYTHON STREQUAL "OFF" AND GDCH_BUILD_RENDER AND NOT GDCH_SANITIZE AND NOT GDCH_FUZZ)
  add_subdirectory(python)
endif()

# [SECTION] tests (they cover the whole product, so they need every layer)
if(GDCH_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(GDCH_BUILD_TESTS AND GDCH_BUILD_APPS)
  enable_testing()
  add_subdirectory(tests)
endif()

# [SECTION] install: the programs, the libraries and headers, the assets and shipped
# scenarios, and a CMake package (find_package(gdch): gdch::core, gdch::render)
if(NOT GDCH_FUZZ)
  include(CMakePackageConfigHelpers)
  install(EXPORT gdchTargets NAMESPACE gdch:: FILE gdchTargets.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gdch)
  configure_package_config_file(cmake/gdchConfig.cmake.in ${PROJECT_BINARY_DIR}/gdchConfig.cmake
                                INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gdch)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/gdchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/gdchConfig.cmake ${PROJECT_BINARY_DIR}/gdchConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gdch)
  install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gdch/assets)
  install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gdch/scenarios)
endif()

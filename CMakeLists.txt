cmake_minimum_required(VERSION 3.22)
project(tcap VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the benchmarks and the Shelf replay are meant to be fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Executables land in <build>/bin so scripts can find them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)

# libFuzzer harnesses (tests/fuzz, issue 18): clang only, in a build folder of their own
# (scripts/fuzz.sh uses build-fuzz), every library instrumented for coverage and built with
# AddressSanitizer and UndefinedBehaviorSanitizer (which aborts, so libFuzzer sees it).
option(TCAP_FUZZ "Build the libFuzzer harnesses (needs clang; see scripts/fuzz.sh)" OFF)
if(TCAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TCAP_FUZZ=ON needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(TinyGLTF REQUIRED)  # glTF export (fusion/export)
find_package(assimp REQUIRED)    # FBX export (fusion/export)

# Location of the shared data (Shelf) used by the regression tests and the README's main job.
set(TCAP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Path to the shared/ folder")

enable_testing()

# The folders are the map of the system (README "Layout"): each library folder has its
# CMakeLists with explicit sources; dependencies point down this list.
add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(edge)
add_subdirectory(fusion)
add_subdirectory(calibration)
add_subdirectory(synthetic)
add_subdirectory(eval)
add_subdirectory(tools)
add_subdirectory(orchestration)

option(TCAP_BUILD_TESTS "Build the tests" ON)
if(TCAP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TCAP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

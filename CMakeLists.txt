cmake_minimum_required(VERSION 3.24)
project(rotorcraft VERSION 0.1.0 LANGUAGES CXX)

# Options ---------------------------------------------------------------------------------------
option(ROTORCRAFT_BUILD_PYTHON "Build the rotorcraft._core Python extension" OFF)
option(ROTORCRAFT_BUILD_TESTS "Build the GoogleTest suite" OFF)
option(ROTORCRAFT_BUILD_PERF "Build the Google Benchmark programs" OFF)
option(ROTORCRAFT_NATIVE "Compile hot kernels for the build machine's ISA (-march=native)" ON)
option(ROTORCRAFT_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Dependencies (Debian packages: libeigen3-dev libtbb-dev libembree-dev) ------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)

# Common compile flags: warnings everywhere; the math flags let GCC 12 vectorise sqrt and masked
# divides in the kernels (ARCHITECTURE.md, "Hot kernels").
add_library(rotorcraft_flags INTERFACE)
# -Wno-maybe-uninitialized: GCC 12 false positives inside avx512fintrin.h for Eigen 3x3 code.
target_compile_options(rotorcraft_flags INTERFACE -Wall -Wextra -Wpedantic -Wno-maybe-uninitialized
  $<$<CONFIG:Release,RelWithDebInfo>:-O3> -fno-math-errno -fno-trapping-math)
if(ROTORCRAFT_NATIVE)
  # Eigen types cross library boundaries, so every translation unit that links the core must be
  # compiled for the same ISA (alignment): the flag travels with rotorcraft::core (see core/).
  add_library(rotorcraft_isa INTERFACE)
  target_compile_options(rotorcraft_isa INTERFACE -march=native)
endif()
if(ROTORCRAFT_SANITIZE)
  target_compile_options(rotorcraft_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(rotorcraft_flags INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(base)
add_subdirectory(wake_kernels)
add_subdirectory(core)

if(ROTORCRAFT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(ROTORCRAFT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
if(ROTORCRAFT_BUILD_PERF)
  add_subdirectory(perf)
endif()

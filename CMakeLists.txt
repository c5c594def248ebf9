cmake_minimum_required(VERSION 3.22)
project(iq_coalition VERSION 0.1.0 LANGUAGES C CXX)

# One build for the whole stack. Configure with:
#   cmake -S . -B build -G Ninja -DPYTHON_EXECUTABLE=/usr/bin/python3
# (scripts/build.sh does this). Every executable lands in build/bin/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings for the project's own code (third-party headers are included as SYSTEM).
add_library(iq_warnings INTERFACE)
target_compile_options(iq_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                             -Wno-unused-parameter)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)

enable_testing()
include(GoogleTest)

# Parts can be switched off for a quicker partial build; the default builds everything.
option(IQ_BUILD_ALLOCATION "Build auctioneer/ (task allocation)" ON)
option(IQ_BUILD_SIMULATION "Build perception/ and sim_ode/" ON)
# The libFuzzer targets of test/fuzz, and everything built with ASan + UBSan (clang-14:
# -DCMAKE_CXX_COMPILER=clang++-14; scripts/test.sh builds it in build-fuzz/).
option(IQ_FUZZ "Build the fuzz targets; compile everything with -fsanitize=address,undefined" OFF)
if(IQ_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IQ_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(common)
add_subdirectory(lcmtypes)
add_subdirectory(robot_agent)
if(IQ_BUILD_ALLOCATION)
  add_subdirectory(auctioneer)
endif()
if(IQ_BUILD_SIMULATION)
  add_subdirectory(perception)
  add_subdirectory(sim_ode)
endif()
add_subdirectory(test)
# Install rules, the iq_coalitionConfig.cmake export and the Debian packages (docs/deploy.md).
include(Install)
if(IQ_FUZZ)
  add_subdirectory(test/fuzz)
endif()

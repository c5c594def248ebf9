# A project outside the tree that uses the installed iq_coalition package: what a downstream
# user writes. test/deploy/install_downstream.sh configures it against a fresh install prefix.
cmake_minimum_required(VERSION 3.22)
project(iq_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(iq_coalition 0.1 REQUIRED COMPONENTS core alloc perception)

add_executable(iq_downstream main.cpp)
target_link_libraries(iq_downstream PRIVATE iq::core iq::alloc iq::perception)
# The installed default configuration, for the run.
target_compile_definitions(iq_downstream PRIVATE IQ_CONFIG_DIR="${iq_coalition_CONFIG_DIR}")

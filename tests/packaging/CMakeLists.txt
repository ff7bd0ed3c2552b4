# An outside project that finds an installed phipack: built by scripts/test.sh against a fresh
# install into a temporary prefix, so packaging mistakes fail CI. It uses the library and, by one
# function call, the pour of phipack::pour.
cmake_minimum_required(VERSION 3.25)
project(phipack_consumer LANGUAGES CXX)
find_package(phipack 0.12 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE phipack::phipack)
add_executable(consumer-pour pour.cpp)
target_link_libraries(consumer-pour PRIVATE phipack::pour)
add_executable(consumer-platform platform.cpp)
target_link_libraries(consumer-platform PRIVATE phipack::platform)

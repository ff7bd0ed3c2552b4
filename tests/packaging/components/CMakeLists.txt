# An outside project that asks an installed phipack for the reference algorithms' components: the
# pour by one function call, and the planner.
cmake_minimum_required(VERSION 3.25)
project(phipack_consumer_components LANGUAGES CXX)
find_package(phipack 0.15 CONFIG REQUIRED COMPONENTS pour platform)
find_package(phipack 0.15 CONFIG QUIET COMPONENTS no_such_component)
if(phipack_FOUND)
  message(FATAL_ERROR "phipack was found with a component it does not have")
endif()
add_executable(consumer-pour ../pour.cpp)
target_link_libraries(consumer-pour PRIVATE phipack::pour)
add_executable(consumer-platform ../platform.cpp)
target_link_libraries(consumer-platform PRIVATE phipack::platform)

# An outside project that finds an installed phipack's core alone: built by scripts/test.sh against
# a fresh install into a temporary prefix, with NLopt, nlohmann-json and pkg-config hidden from
# find_package, so that a core that needed any of them fails CI. components/ uses the reference
# algorithms' components.
cmake_minimum_required(VERSION 3.25)
project(phipack_consumer LANGUAGES CXX)
find_package(phipack 0.15 CONFIG REQUIRED)
get_target_property(core_links phipack::phipack INTERFACE_LINK_LIBRARIES)
foreach(library IN ITEMS nlopt ipopt clp cbc 3mf nlohmann)
  string(TOLOWER "${core_links}" links)
  if(links MATCHES "${library}")
    message(FATAL_ERROR "phipack::phipack links ${library}: ${core_links}")
  endif()
endforeach()
foreach(component IN ITEMS nlopt ipopt lp io pour platform)
  if(TARGET phipack::${component})
    message(FATAL_ERROR "phipack::${component} was defined though no component was asked for")
  endif()
endforeach()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE phipack::phipack)

cmake_minimum_required(VERSION 3.25)
project(phipack VERSION 0.1.0 LANGUAGES CXX DESCRIPTION "Header-only packing of 3D objects with phi-functions")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PHIPACK_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(PHIPACK_BUILD_TESTS "Build the tests" ${PHIPACK_TOP_LEVEL})
option(PHIPACK_BUILD_EXAMPLES "Build the examples" ${PHIPACK_TOP_LEVEL})
option(PHIPACK_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark, FCL, libccd)" ${PHIPACK_TOP_LEVEL})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Qhull REQUIRED CONFIG)

add_library(phipack INTERFACE)
add_library(phipack::phipack ALIAS phipack)
target_compile_features(phipack INTERFACE cxx_std_20)
target_include_directories(phipack INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(phipack INTERFACE Eigen3::Eigen Qhull::qhull_r)
# The NLP adapters are headers too; they need their backend's library, linked when it is found.
# The geometry headers never include them.
find_package(NLopt CONFIG QUIET)
set(PHIPACK_WITH_NLOPT ${NLopt_FOUND})
if(PHIPACK_WITH_NLOPT)
  target_link_libraries(phipack INTERFACE NLopt::nlopt)
endif()
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
set(PHIPACK_WITH_IPOPT ${IPOPT_FOUND})
if(PHIPACK_WITH_IPOPT)
  target_link_libraries(phipack INTERFACE PkgConfig::IPOPT)
endif()
message(STATUS "phipack: NLopt backend ${PHIPACK_WITH_NLOPT}, IPOPT backend ${PHIPACK_WITH_IPOPT}")

install(TARGETS phipack EXPORT phipackTargets)
install(DIRECTORY include/phipack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The two reference algorithms, each a header-only target of its own beside the library (their
# sources live with their example programs): phipack::pour (Duriagina et al., Computation 2023)
# needs NLopt and nlohmann-json; phipack::platform (Scheithauer et al., Ceramics 2023) needs
# nlohmann-json for its scene files. The library itself needs neither.
option(PHIPACK_BUILD_REFERENCE "Build and install the reference algorithms phipack::pour and phipack::platform" ON)
set(PHIPACK_WITH_POUR OFF)
set(PHIPACK_WITH_PLATFORM OFF)
if(PHIPACK_BUILD_REFERENCE)
  find_package(nlohmann_json 3 QUIET)
  find_package(Threads QUIET)
  if(nlohmann_json_FOUND)
    add_library(phipack_platform INTERFACE)
    add_library(phipack::platform ALIAS phipack_platform)
    set_target_properties(phipack_platform PROPERTIES EXPORT_NAME platform)
    target_include_directories(phipack_platform INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/examples/platform/include>
                                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(phipack_platform INTERFACE phipack nlohmann_json::nlohmann_json)
    install(TARGETS phipack_platform EXPORT phipackTargets)
    install(DIRECTORY examples/platform/include/phipack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    set(PHIPACK_WITH_PLATFORM ON)
  endif()
  if(nlohmann_json_FOUND AND PHIPACK_WITH_NLOPT AND Threads_FOUND)
    add_library(phipack_pour INTERFACE)
    add_library(phipack::pour ALIAS phipack_pour)
    set_target_properties(phipack_pour PROPERTIES EXPORT_NAME pour)
    target_include_directories(phipack_pour INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/examples/pour/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(phipack_pour INTERFACE phipack nlohmann_json::nlohmann_json Threads::Threads)
    if(PHIPACK_WITH_IPOPT)
      target_compile_definitions(phipack_pour INTERFACE PHIPACK_WITH_IPOPT=1)
    else()
      target_compile_definitions(phipack_pour INTERFACE PHIPACK_WITH_IPOPT=0)
    endif()
    install(TARGETS phipack_pour EXPORT phipackTargets)
    install(DIRECTORY examples/pour/include/phipack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    set(PHIPACK_WITH_POUR ON)
  endif()
endif()
message(STATUS "phipack: phipack::pour ${PHIPACK_WITH_POUR}, phipack::platform ${PHIPACK_WITH_PLATFORM}")
set(PHIPACK_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/phipack)
install(EXPORT phipackTargets NAMESPACE phipack:: DESTINATION ${PHIPACK_CMAKE_DIR})
configure_package_config_file(cmake/phipackConfig.cmake.in ${PROJECT_BINARY_DIR}/phipackConfig.cmake
                              INSTALL_DESTINATION ${PHIPACK_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/phipackConfigVersion.cmake COMPATIBILITY SameMinorVersion
                                 ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/phipackConfig.cmake ${PROJECT_BINARY_DIR}/phipackConfigVersion.cmake
        DESTINATION ${PHIPACK_CMAKE_DIR})

# Warnings for our own targets (not imposed on users of the INTERFACE target).
add_library(phipack_warnings INTERFACE)
target_compile_options(phipack_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(PHIPACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PHIPACK_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PHIPACK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

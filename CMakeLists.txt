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

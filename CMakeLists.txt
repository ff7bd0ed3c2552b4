cmake_minimum_required(VERSION 3.25)
project(phipack VERSION 0.15.1 LANGUAGES CXX DESCRIPTION "Header-only packing of 3D objects with phi-functions")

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
find_package(Threads REQUIRED)  # the compaction's and the pour's threads
target_link_libraries(phipack INTERFACE Eigen3::Eigen Qhull::qhull_r Threads::Threads)
set(PHIPACK_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/phipack)
install(TARGETS phipack EXPORT phipack-targets)
install(EXPORT phipack-targets NAMESPACE phipack:: DESTINATION ${PHIPACK_CMAKE_DIR})
install(DIRECTORY include/phipack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The components: each optional dependency, and each reference algorithm, is a target of its own
# (phipack::nlopt, ::ipopt, ::lp, ::io, ::pour, ::platform), so that a program links, and an
# installed phipack looks for, only the libraries the headers it includes need. The core needs
# Eigen, Qhull and threads alone.
set(PHIPACK_COMPONENTS "")
# phipack_component(NAME [LINK targets…] [DEFINE definitions…] [INCLUDE source-dir])
function(phipack_component name)
  cmake_parse_arguments(PARSE_ARGV 1 c "" "INCLUDE" "LINK;DEFINE")
  add_library(phipack_${name} INTERFACE)
  add_library(phipack::${name} ALIAS phipack_${name})
  set_target_properties(phipack_${name} PROPERTIES EXPORT_NAME ${name})
  target_link_libraries(phipack_${name} INTERFACE phipack ${c_LINK})
  if(c_DEFINE)
    target_compile_definitions(phipack_${name} INTERFACE ${c_DEFINE})
  endif()
  if(c_INCLUDE)
    target_include_directories(phipack_${name} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/${c_INCLUDE}>
                                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    install(DIRECTORY ${c_INCLUDE}/phipack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
  install(TARGETS phipack_${name} EXPORT phipack-${name}-targets)
  install(EXPORT phipack-${name}-targets NAMESPACE phipack:: DESTINATION ${PHIPACK_CMAKE_DIR})
  set(PHIPACK_COMPONENTS ${PHIPACK_COMPONENTS} ${name} PARENT_SCOPE)
endfunction()

# phipack::nlopt: nlp/nlopt_backend.hpp (NLopt).
find_package(NLopt CONFIG QUIET)
set(PHIPACK_WITH_NLOPT ${NLopt_FOUND})
if(PHIPACK_WITH_NLOPT)
  phipack_component(nlopt LINK NLopt::nlopt)
endif()
# phipack::ipopt: nlp/ipopt_backend.hpp (IPOPT, found with pkg-config).
find_package(PkgConfig QUIET)
set(IPOPT_FOUND OFF)
set(CLP_FOUND OFF)
set(CBC_FOUND OFF)
set(LIB3MF_FOUND OFF)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
  pkg_check_modules(CLP QUIET IMPORTED_TARGET clp)
  pkg_check_modules(CBC QUIET IMPORTED_TARGET cbc)
  pkg_check_modules(LIB3MF QUIET IMPORTED_TARGET lib3MF)
endif()
set(PHIPACK_WITH_IPOPT ${IPOPT_FOUND})
if(PHIPACK_WITH_IPOPT)
  phipack_component(ipopt LINK PkgConfig::IPOPT)
endif()
# phipack::lp: lp/clp_backend.hpp (COIN-OR Clp) and, when Cbc is there, lp/cbc_backend.hpp.
set(PHIPACK_WITH_CLP ${CLP_FOUND})
if(PHIPACK_WITH_CLP AND CBC_FOUND)
  set(PHIPACK_WITH_CBC ON)
else()
  set(PHIPACK_WITH_CBC OFF)
endif()
if(PHIPACK_WITH_CLP)
  set(lp_libraries PkgConfig::CLP)
  if(PHIPACK_WITH_CBC)
    list(APPEND lp_libraries PkgConfig::CBC)
  endif()
  phipack_component(lp LINK ${lp_libraries})
endif()
# phipack::io: io/json_keys.hpp and io/packing_file.hpp (nlohmann-json).
find_package(nlohmann_json 3 QUIET)
set(PHIPACK_WITH_IO ${nlohmann_json_FOUND})
if(PHIPACK_WITH_IO)
  phipack_component(io LINK nlohmann_json::nlohmann_json)
endif()
message(STATUS "phipack: components nlopt ${PHIPACK_WITH_NLOPT}, ipopt ${PHIPACK_WITH_IPOPT}, "
               "lp ${PHIPACK_WITH_CLP} (Cbc ${PHIPACK_WITH_CBC}), io ${PHIPACK_WITH_IO}")

# The two reference algorithms, header-only components beside the library (their sources live with
# their example programs): phipack::pour (Duriagina et al., Computation 2023) needs NLopt and
# nlohmann-json, and uses IPOPT and Clp when they are there; phipack::platform (Scheithauer et al.,
# Ceramics 2023) needs nlohmann-json, and uses Clp, Cbc and lib3mf when they are there.
option(PHIPACK_BUILD_REFERENCE "Build and install the reference algorithms phipack::pour and phipack::platform" ON)
set(PHIPACK_WITH_POUR OFF)
set(PHIPACK_WITH_PLATFORM OFF)
set(PHIPACK_WITH_3MF OFF)
set(PHIPACK_POUR_NEEDS "")
set(PHIPACK_PLATFORM_NEEDS "")
if(PHIPACK_BUILD_REFERENCE AND PHIPACK_WITH_IO)
  set(PHIPACK_WITH_3MF ${LIB3MF_FOUND})
  set(platform_libraries phipack::io)
  set(PHIPACK_PLATFORM_NEEDS io)
  if(PHIPACK_WITH_CLP)
    list(APPEND platform_libraries phipack::lp)
    list(APPEND PHIPACK_PLATFORM_NEEDS lp)
  endif()
  if(PHIPACK_WITH_3MF)
    list(APPEND platform_libraries PkgConfig::LIB3MF)
  endif()
  phipack_component(platform INCLUDE examples/platform/include LINK ${platform_libraries}
                    DEFINE PHIPACK_WITH_CLP=$<BOOL:${PHIPACK_WITH_CLP}> PHIPACK_WITH_CBC=$<BOOL:${PHIPACK_WITH_CBC}>
                           PHIPACK_WITH_3MF=$<BOOL:${PHIPACK_WITH_3MF}>)
  set(PHIPACK_WITH_PLATFORM ON)
  if(PHIPACK_WITH_NLOPT)
    set(pour_libraries phipack::nlopt phipack::io)
    set(PHIPACK_POUR_NEEDS nlopt io)
    if(PHIPACK_WITH_IPOPT)
      list(APPEND pour_libraries phipack::ipopt)
      list(APPEND PHIPACK_POUR_NEEDS ipopt)
    endif()
    if(PHIPACK_WITH_CLP)
      list(APPEND pour_libraries phipack::lp)
      list(APPEND PHIPACK_POUR_NEEDS lp)
    endif()
    phipack_component(pour INCLUDE examples/pour/include LINK ${pour_libraries}
                      DEFINE PHIPACK_WITH_IPOPT=$<BOOL:${PHIPACK_WITH_IPOPT}> PHIPACK_WITH_CLP=$<BOOL:${PHIPACK_WITH_CLP}>)
    set(PHIPACK_WITH_POUR ON)
  endif()
endif()
message(STATUS "phipack: phipack::pour ${PHIPACK_WITH_POUR}, phipack::platform ${PHIPACK_WITH_PLATFORM} (3MF ${PHIPACK_WITH_3MF})")
configure_package_config_file(cmake/phipackConfig.cmake.in ${PROJECT_BINARY_DIR}/phipackConfig.cmake
                              INSTALL_DESTINATION ${PHIPACK_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/phipackConfigVersion.cmake COMPATIBILITY SameMinorVersion
                                 ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/phipackConfig.cmake ${PROJECT_BINARY_DIR}/phipackConfigVersion.cmake
        DESTINATION ${PHIPACK_CMAKE_DIR})

# Warnings for our own targets (not imposed on users of the INTERFACE target).
add_library(phipack_warnings INTERFACE)
target_compile_options(phipack_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Memory and undefined-behaviour checks of our own build (tests, examples, benchmarks): any error
# ends the program. scripts/test.sh builds and runs the tests so with Clang.
option(PHIPACK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PHIPACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(PHIPACK_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (Clang)" OFF)

if(PHIPACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PHIPACK_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(PHIPACK_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PHIPACK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

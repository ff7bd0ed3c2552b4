# Benchmarks (not tests): Google Benchmark, with FCL and libccd as peers in the same binary.
find_package(benchmark QUIET)
find_package(fcl QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CCD QUIET IMPORTED_TARGET ccd)
endif()
if(NOT benchmark_FOUND OR NOT fcl_FOUND OR NOT CCD_FOUND)
  message(STATUS "phipack: benchmarks skipped (need Google Benchmark, FCL and libccd: scripts/setup.sh installs them)")
  return()
endif()

add_executable(phipack-bench
  close_pairs.cpp
  phi_functions.cpp
  separation.cpp
  signed_distance_peers.cpp
  trade_offs.cpp)
target_include_directories(phipack-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(phipack-bench PRIVATE phipack::phipack phipack_warnings benchmark::benchmark_main fcl PkgConfig::CCD)

if(PHIPACK_WITH_NLOPT)
  find_package(fmt REQUIRED)
  add_executable(phipack-nlp-trade nlp_trade.cpp)
  target_link_libraries(phipack-nlp-trade PRIVATE phipack::phipack phipack_warnings fmt::fmt)
  target_compile_definitions(phipack-nlp-trade PRIVATE PHIPACK_WITH_IPOPT=$<BOOL:${PHIPACK_WITH_IPOPT}>)
endif()

# Compaction step and sweep times against the particle count (Clp for the LP steps).
if(PHIPACK_WITH_CLP)
  add_executable(phipack-compaction-scaling compaction_scaling.cpp)
  target_link_libraries(phipack-compaction-scaling PRIVATE phipack::phipack phipack_warnings Threads::Threads)
endif()

# The signed distance's stability at contact (not a test: millions of pairs; a reduced draw runs in
# tests/distance/stability.cpp).
add_executable(phipack-stability stability.cpp)
target_include_directories(phipack-stability PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(phipack-stability PRIVATE phipack::phipack phipack_warnings)

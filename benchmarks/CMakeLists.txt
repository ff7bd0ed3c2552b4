# Benchmarks (not tests). phipack-bench needs Google Benchmark; FCL and libccd join it as peers of
# the signed distance (peers/…) when they are installed.
find_package(benchmark QUIET)
find_package(fcl QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CCD QUIET IMPORTED_TARGET ccd)
endif()
if(benchmark_FOUND)
  add_executable(phipack-bench close_pairs.cpp first_contact.cpp phi_functions.cpp separation.cpp trade_offs.cpp)
  target_include_directories(phipack-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(phipack-bench PRIVATE phipack::phipack phipack_warnings benchmark::benchmark_main)
  if(fcl_FOUND AND CCD_FOUND)
    target_sources(phipack-bench PRIVATE signed_distance_peers.cpp)
    target_link_libraries(phipack-bench PRIVATE fcl PkgConfig::CCD)
  else()
    message(STATUS "phipack: phipack-bench without its peers (FCL and libccd: scripts/setup.sh installs them)")
  endif()
else()
  message(STATUS "phipack: phipack-bench skipped (needs Google Benchmark: scripts/setup.sh installs it)")
endif()

if(PHIPACK_WITH_NLOPT)
  find_package(fmt REQUIRED)
  add_executable(phipack-nlp-trade nlp_trade.cpp)
  target_link_libraries(phipack-nlp-trade PRIVATE phipack::nlopt $<TARGET_NAME_IF_EXISTS:phipack::ipopt> phipack_warnings fmt::fmt)
  target_compile_definitions(phipack-nlp-trade PRIVATE PHIPACK_WITH_IPOPT=$<BOOL:${PHIPACK_WITH_IPOPT}>)
endif()

# Compaction step and sweep times against the particle count (Clp for the LP steps).
if(PHIPACK_WITH_CLP)
  add_executable(phipack-compaction-scaling compaction_scaling.cpp)
  target_link_libraries(phipack-compaction-scaling PRIVATE phipack::lp phipack_warnings Threads::Threads)
endif()

# Hard-particle Monte Carlo trial moves per second at high density, 1 and 2 threads.
add_executable(phipack-trial-moves trial_moves.cpp)
target_link_libraries(phipack-trial-moves PRIVATE phipack::phipack phipack_warnings Threads::Threads)
if(TARGET phipack::pour)  # Duriagina 2023's Table 1, for the fraction-3 scene
  target_link_libraries(phipack-trial-moves PRIVATE phipack::pour)
endif()
if(TARGET phipack::io)  # the scene written for HOOMD-blue (hpmc_trial_moves.py)
  target_link_libraries(phipack-trial-moves PRIVATE phipack::io)
endif()

# The NPT sampler against Carnahan & Starling's hard-sphere equation of state, and the pressure
# the scale distribution function measures.
add_executable(phipack-hard-sphere-eos hard_sphere_eos.cpp)
target_include_directories(phipack-hard-sphere-eos PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(phipack-hard-sphere-eos PRIVATE phipack::phipack phipack_warnings Threads::Threads)

# The signed distance's stability at contact (not a test: millions of pairs; a reduced draw runs in
# tests/distance/stability.cpp).
add_executable(phipack-stability stability.cpp)
target_include_directories(phipack-stability PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(phipack-stability PRIVATE phipack::phipack phipack_warnings)

# monte_carlo_compact from a loose start (docs/results/loose_start.md).
add_executable(phipack-loose-start loose_start.cpp)
target_link_libraries(phipack-loose-start PRIVATE phipack::phipack phipack_warnings Threads::Threads)

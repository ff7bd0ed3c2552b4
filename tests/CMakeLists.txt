find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One test binary: Catch2's main is compiled once (Catch2::Catch2WithMain), each file mirrors a header.
add_executable(phipack-tests
  core/rotation.cpp
  core/placement.cpp
  core/thread_crew.cpp
  shapes/convex_polyhedron.cpp
  shapes/generators.cpp
  shapes/round_shapes.cpp
  shapes/shape_union.cpp
  shapes/user_shape.cpp
  io/point_file.cpp
  io/ply.cpp
  scene/cell_grid.cpp
  scene/certificate.cpp
  scene/close_pairs.cpp
  scene/periodic_cell.cpp
  scene/pressure.cpp
  scene/detail_pressure.cpp
  scene/profile.cpp
  scene/shape_set.cpp
  scene/dilute.cpp
  phi/quasi_phi.cpp
  phi/containment.cpp
  phi/phi.cpp
  phi/union.cpp
  distance/proven_bounds.cpp
  distance/detail_proven_bounds.cpp
  distance/detail_gjk.cpp
  distance/detail_separating_gjk.cpp
  distance/detail_epa.cpp
  distance/contact_along.cpp
  distance/ray_cast.cpp
  distance/separation.cpp
  distance/stability.cpp
  distance/signed_distance.cpp
  distance/extremes.cpp
  compact/monte_carlo.cpp
  compact/npt.cpp
  compact/detail_npt.cpp
  compact/event_chain.cpp
  compact/detail_event_chain.cpp
  compact/piston.cpp
  compact/detail_stages.cpp
  compact/schedule.cpp
  compact/detail_checkerboard_sweep.cpp
  compact/detail_move_sizes.cpp
  compact/detail_neighbour_list.cpp
  compact/detail_periodic_grid.cpp)
if(PHIPACK_WITH_NLOPT)
  target_sources(phipack-tests PRIVATE nlp/nlopt_backend.cpp nlp/packing_problem.cpp)
  target_link_libraries(phipack-tests PRIVATE phipack::nlopt)
endif()
# The reference algorithms' tests link their targets, as a user's project would.
if(TARGET phipack::pour)
  target_sources(phipack-tests PRIVATE pour/pouring.cpp pour/settle.cpp pour/covered_fraction.cpp)
  target_link_libraries(phipack-tests PRIVATE phipack::pour)
endif()
if(TARGET phipack::platform AND TARGET phipack::pour)
  target_sources(phipack-tests PRIVATE io/json_keys.cpp io/packing_file.cpp)
endif()
if(TARGET phipack::platform)
  target_sources(phipack-tests PRIVATE platform/platform.cpp platform/detail_platform.cpp)
  target_link_libraries(phipack-tests PRIVATE phipack::platform)
endif()
if(PHIPACK_WITH_IPOPT)
  target_sources(phipack-tests PRIVATE nlp/ipopt_backend.cpp)
  target_link_libraries(phipack-tests PRIVATE phipack::ipopt)
endif()
if(PHIPACK_WITH_CLP)
  target_sources(phipack-tests PRIVATE lp/clp_backend.cpp compact/compaction.cpp compact/detail_lp_stages.cpp compact/cell_lp.cpp)
  target_link_libraries(phipack-tests PRIVATE phipack::lp)
endif()
if(PHIPACK_WITH_CBC)
  target_sources(phipack-tests PRIVATE lp/cbc_backend.cpp)
endif()
target_include_directories(phipack-tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(phipack-tests PRIVATE PHIPACK_WITH_IPOPT=$<BOOL:${PHIPACK_WITH_IPOPT}>)
find_package(Threads REQUIRED)
target_link_libraries(phipack-tests PRIVATE phipack::phipack phipack_warnings Catch2::Catch2WithMain Threads::Threads)
if(PHIPACK_SANITIZE)  # leaks inside a dependency, not ours: see the file
  set(sanitizer_env ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp")
endif()
catch_discover_tests(phipack-tests TEST_SPEC "~[slow]" PROPERTIES ${sanitizer_env})
catch_discover_tests(phipack-tests TEST_SPEC "[slow]" TEST_PREFIX "slow:" PROPERTIES LABELS slow ${sanitizer_env})
add_test(NAME tests.names COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_names.sh ${CMAKE_CURRENT_SOURCE_DIR})


# The users' guide's programs (docs/guide/): not in the sanitized build, which builds phipack-tests alone.
if(NOT PHIPACK_SANITIZE)
  add_subdirectory(guide)
endif()

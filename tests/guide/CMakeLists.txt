# The users' guide compiles: every ```cpp block of a page of docs/guide/, in order, is one program,
# built and run as a test (from a scratch directory, where it may write files).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# phipack_guide_page(NAME LIBS targets… [ARGS arguments…] [PAGE file]): the test "guide: NAME" of
# docs/guide/NAME.md, or the test NAME of the page PAGE
function(phipack_guide_page name)
  cmake_parse_arguments(PARSE_ARGV 1 guide "" "PAGE" "LIBS;ARGS")
  set(page ${PROJECT_SOURCE_DIR}/docs/guide/${name}.md)
  if(guide_PAGE)
    set(page ${guide_PAGE})
  endif()
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  add_custom_command(OUTPUT ${source}
                     COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/extract_code.py ${page} ${source}
                     DEPENDS ${page} ${CMAKE_CURRENT_SOURCE_DIR}/extract_code.py
                     COMMENT "Extracting the code of ${page}")
  add_executable(phipack-guide-${name} ${source})
  target_link_libraries(phipack-guide-${name} PRIVATE phipack_warnings ${guide_LIBS})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/run-${name})
  file(MAKE_DIRECTORY ${dir})
  set(test "guide: ${name}")
  if(guide_PAGE)
    set(test ${name})
  endif()
  add_test(NAME ${test} COMMAND phipack-guide-${name} ${guide_ARGS} WORKING_DIRECTORY ${dir})
endfunction()

# The README's code blocks, one program with the core alone.
phipack_guide_page(readme LIBS phipack::phipack PAGE ${PROJECT_SOURCE_DIR}/README.md)
phipack_guide_page(own_shape LIBS phipack::phipack)
phipack_guide_page(jamming LIBS phipack::phipack)
if(TARGET phipack::io)
  phipack_guide_page(mixed_scene LIBS phipack::io)
  add_test(NAME "guide: mixed_scene, checked by check_packing.py"
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/examples/tools/check_packing.py mixed.json
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/run-mixed_scene)
  set_tests_properties("guide: mixed_scene, checked by check_packing.py" PROPERTIES DEPENDS "guide: mixed_scene")
  phipack_guide_page(custom_experiment LIBS phipack::io)
  # The page's packing file, checked by the independent checker it names.
  add_test(NAME "guide: custom_experiment, checked by check_packing.py"
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/examples/tools/check_packing.py experiment.json
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/run-custom_experiment)
  set_tests_properties("guide: custom_experiment, checked by check_packing.py" PROPERTIES DEPENDS
                       "guide: custom_experiment")
endif()
if(TARGET phipack::pour AND TARGET phipack::platform)
  phipack_guide_page(reference_algorithms LIBS phipack::pour phipack::platform)
endif()
find_package(benchmark QUIET)
if(benchmark_FOUND)
  # A test of the page's code, not a measurement: each benchmark runs for a few milliseconds.
  phipack_guide_page(benchmarking LIBS phipack::phipack benchmark::benchmark ARGS --benchmark_min_time=0.01)
endif()

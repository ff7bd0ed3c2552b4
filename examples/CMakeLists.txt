find_package(fmt REQUIRED)
find_package(CLI11 CONFIG QUIET)

add_executable(phipack-tour tour.cpp)
target_link_libraries(phipack-tour PRIVATE phipack::phipack phipack_warnings fmt::fmt)

if(PHIPACK_WITH_NLOPT AND CLI11_FOUND)
  add_executable(phipack-pack-box pack_min_volume.cpp)
  target_link_libraries(phipack-pack-box PRIVATE phipack::nlopt $<TARGET_NAME_IF_EXISTS:phipack::ipopt> phipack_warnings fmt::fmt CLI11::CLI11)
  target_compile_definitions(phipack-pack-box PRIVATE PHIPACK_WITH_IPOPT=$<BOOL:${PHIPACK_WITH_IPOPT}>)
endif()

# The reference algorithms' programs: thin mains over phipack::pour and phipack::platform.
if(TARGET phipack::pour AND CLI11_FOUND)
  add_executable(phipack-pour pour/pour.cpp)
  target_link_libraries(phipack-pour PRIVATE phipack::pour phipack_warnings fmt::fmt CLI11::CLI11)
endif()
if(TARGET phipack::platform AND CLI11_FOUND)
  add_executable(phipack-platform platform/platform.cpp)
  target_link_libraries(phipack-platform PRIVATE phipack::platform phipack_warnings fmt::fmt CLI11::CLI11)
endif()
# Jamming in a periodic cell: the library's npt_compress with a thin main.
if(CLI11_FOUND AND TARGET phipack::io AND TARGET phipack::lp)
  add_executable(phipack-jam jam/jam.cpp)
  target_link_libraries(phipack-jam PRIVATE phipack::io phipack::lp phipack_warnings fmt::fmt CLI11::CLI11)
endif()
# Density against the distance from the walls of a walled packing (a pour's packing.json).
if(CLI11_FOUND AND TARGET phipack::io)
  add_executable(phipack-profile tools/profile.cpp)
  target_link_libraries(phipack-profile PRIVATE phipack::io phipack_warnings fmt::fmt CLI11::CLI11)
endif()

# Any packing file certified, pair by pair and wall by wall (phipack/io/packing_file.hpp).
if(CLI11_FOUND AND TARGET phipack::io)
  add_executable(phipack-certify tools/certify.cpp)
  target_link_libraries(phipack-certify PRIVATE phipack::io phipack_warnings fmt::fmt CLI11::CLI11)
  install(TARGETS phipack-certify)
endif()

# The example programs end to end, beside the unit tests.
find_package(Python3 COMPONENTS Interpreter)
if(PHIPACK_BUILD_TESTS AND TARGET phipack-pour AND Python3_FOUND)
  add_test(NAME examples.pour_cli
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/pour_cli.sh $<TARGET_FILE:phipack-pour>
                   ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_packing.py)
endif()
if(PHIPACK_BUILD_TESTS AND TARGET phipack-jam AND Python3_FOUND)
  add_test(NAME examples.jam_cli
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/jam_cli.sh $<TARGET_FILE:phipack-jam>
                   ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_packing.py)
endif()
if(PHIPACK_BUILD_TESTS AND TARGET phipack-platform AND Python3_FOUND)
  add_test(NAME examples.platform_cli
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/platform_cli.sh $<TARGET_FILE:phipack-platform>)
endif()
if(PHIPACK_BUILD_TESTS AND TARGET phipack-platform AND Python3_FOUND)
  add_test(NAME examples.check_packing
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/check_packing_cli.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_packing.py $<TARGET_FILE:phipack-platform>)
endif()
if(PHIPACK_BUILD_TESTS AND TARGET phipack-certify AND TARGET phipack-pour AND TARGET phipack-jam
   AND TARGET phipack-platform AND Python3_FOUND)
  add_test(NAME examples.certify_cli
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/certify_cli.sh $<TARGET_FILE:phipack-certify>
                   $<TARGET_FILE:phipack-pour> $<TARGET_FILE:phipack-jam> $<TARGET_FILE:phipack-platform>)
endif()
# The Snakemake workflow (workflows/) on the quick configuration.
find_program(SNAKEMAKE snakemake)
if(PHIPACK_BUILD_TESTS AND TARGET phipack-pour AND TARGET phipack-jam AND SNAKEMAKE)
  add_test(NAME examples.workflow
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/workflow_cli.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE_DIR:phipack-pour>)
elseif(PHIPACK_BUILD_TESTS)
  message(STATUS "phipack: snakemake not found (scripts/setup.sh installs it): the workflow test is skipped")
endif()
# HOOMD-blue's GSD both ways, with Debian's python3-gsd (under Debian's /usr/bin/python3).
if(PHIPACK_BUILD_TESTS AND TARGET phipack-certify AND TARGET phipack-jam)
  execute_process(COMMAND /usr/bin/python3 -c "import gsd.hoomd" RESULT_VARIABLE gsd_missing OUTPUT_QUIET ERROR_QUIET)
  if(gsd_missing EQUAL 0)
    add_test(NAME examples.gsd_cli
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/examples/gsd_cli.sh $<TARGET_FILE:phipack-certify>
                     $<TARGET_FILE:phipack-jam> ${CMAKE_CURRENT_SOURCE_DIR}/tools/gsd_packing.py)
  else()
    message(STATUS "phipack: /usr/bin/python3 cannot import gsd (Debian's python3-gsd): the GSD test is skipped")
  endif()
endif()

find_package(fmt REQUIRED)
add_executable(phipack-tour tour.cpp)
target_link_libraries(phipack-tour PRIVATE phipack::phipack phipack_warnings fmt::fmt)

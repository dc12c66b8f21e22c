# rc_fdem: combined finite-discrete element simulation of reinforced concrete under impact.
cmake_minimum_required(VERSION 3.13)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} /usr/share/cmake/deal.II)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()
deal_ii_initialize_cached_variables()
project(rc_fdem VERSION 0.1.0 LANGUAGES CXX)

option(RC_FDEM_NATIVE "Tune the time-step kernels for this machine's processor (-march=native)" ON)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

# Flags for our own code; deal.II adds its own through deal_ii_setup_target.
set(RC_FDEM_OPTIMIZATION "-O3" CACHE STRING "Optimisation flag of our code (-O2 or -O3; both build warning-free)")
set(RC_FDEM_CXX_FLAGS -Wall -Wextra ${RC_FDEM_OPTIMIZATION} -fno-math-errno -ffp-contract=off
    -fno-tree-slp-vectorize)
if(RC_FDEM_NATIVE)
  list(APPEND RC_FDEM_CXX_FLAGS -march=native)
endif()
# The solver accumulates in a fixed order; value-changing optimisations stay off
# (no -ffast-math), so that results do not depend on the thread count;
# -fno-math-errno only lets sqrt and exp vectorise (errno is never read).
# -fno-tree-slp-vectorize: GCC 12's straight-line vectoriser turns a pair like
# (a b - c d, a e + c f) into one fused vfmaddsub even with -ffp-contract=off, and
# whether it does depends on the code around it, so the last bits of a result (the
# broken joints' separations) changed with unrelated edits. The time-step loops are
# vectorised by the loop vectoriser (omp simd), which this leaves on.
# tests/scripts/check_no_fused_multiply_add.sh guards the binary.

# ---------------------------------------------------------------- library
file(GLOB_RECURSE RC_FDEM_LIBRARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(FILTER RC_FDEM_LIBRARY_SOURCES EXCLUDE REGEX ".*/source/app/main\\.cc$")
add_library(rc_fdem_lib ${RC_FDEM_LIBRARY_SOURCES})
target_include_directories(rc_fdem_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(rc_fdem_lib)
target_compile_options(rc_fdem_lib PUBLIC ${RC_FDEM_CXX_FLAGS})
target_link_libraries(rc_fdem_lib OpenMP::OpenMP_CXX)
target_compile_definitions(rc_fdem_lib PUBLIC RC_FDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# `rc_fdem --version`: the version and the git commit of the tree, in a generated header
# written at configure time and again at every build (scripts/write_version.cmake; only
# source/app/version.cc includes it, and it is rewritten only when its text changes).
find_package(Git QUIET)
set(RC_FDEM_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUT=${CMAKE_BINARY_DIR}/generated/rc_fdem_version.h -DVERSION=${PROJECT_VERSION}
    -DGIT_EXECUTABLE=${GIT_EXECUTABLE})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated)
execute_process(COMMAND ${CMAKE_COMMAND} ${RC_FDEM_VERSION_ARGS} -P ${CMAKE_SOURCE_DIR}/scripts/write_version.cmake)
add_custom_target(rc_fdem_version
                  COMMAND ${CMAKE_COMMAND} ${RC_FDEM_VERSION_ARGS} -P ${CMAKE_SOURCE_DIR}/scripts/write_version.cmake
                  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/rc_fdem_version.h VERBATIM)
add_dependencies(rc_fdem_lib rc_fdem_version)
target_include_directories(rc_fdem_lib PRIVATE ${CMAKE_BINARY_DIR}/generated)

# ---------------------------------------------------------------- application
add_executable(rc_fdem source/app/main.cc)
target_link_libraries(rc_fdem rc_fdem_lib)
deal_ii_setup_target(rc_fdem)

# ---------------------------------------------------------------- tests and benchmarks
enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
  add_subdirectory(benchmarks)
endif()

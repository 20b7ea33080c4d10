# One GoogleTest executable per source layer (tests mirror the source tree). Tests whose name
# starts with "Long" are excluded from the default run (label "long"); see scripts/run-tests.sh.
find_package(GTest REQUIRED)
include(GoogleTest)

# The tests' scratch files go under the build folder (its owner can always write there): a root
# run and a user's run on one machine then never meet over a fixed name in /tmp.
set(DTF_TEST_TMPDIR ${PROJECT_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${DTF_TEST_TMPDIR})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/common/scratch_folder.cpp
  PROPERTIES COMPILE_DEFINITIONS DTF_TEST_TMPDIR="${DTF_TEST_TMPDIR}")

# dtf_add_test_suite(NAME FOLDER LIBS...): every tests/FOLDER/*.cpp into one executable.
function(dtf_add_test_suite name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DTF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DTF_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    DTF_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # The scratch folder is set by the program itself (scratch_folder.cpp): gtest_discover_tests
  # splits a PROPERTIES value at its semicolons, so ENVIRONMENT carries one variable only.
  target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common/scratch_folder.cpp)
  # Trees in the published NOCS layouts, written from the demo frames (tests/common/nocs_fixture.h).
  target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common/nocs_fixture.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  gtest_discover_tests(${name} TEST_FILTER "-Long*" DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
  gtest_discover_tests(${name} TEST_FILTER "Long*" TEST_PREFIX "long." DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS long ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()

dtf_add_test_suite(dtf_core_tests core dtf_core)
dtf_add_test_suite(dtf_nets_tests nets dtf_nets dtf_core)
dtf_add_test_suite(dtf_render_tests render dtf_render dtf_core)
dtf_add_test_suite(dtf_app_tests app dtf_render dtf_nets dtf_core)

# Command-line and window tests that run the real programs.
include(${CMAKE_CURRENT_SOURCE_DIR}/programs.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli.cmake OPTIONAL)
# Further command-line cases, one file per concern (tests/cli_*.cmake).
file(GLOB dtf_cli_case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_*.cmake)
foreach(case_file ${dtf_cli_case_files})
  include(${case_file})
endforeach()

# Benchmarks: programs that print timings, not tests (timings are not asserted anywhere).
add_executable(dtf_bench_marching_cubes ${CMAKE_CURRENT_SOURCE_DIR}/bench/marching_cubes_bench.cpp)
target_link_libraries(dtf_bench_marching_cubes PRIVATE dtf_core)
add_executable(dtf_bench_pointnet ${CMAKE_CURRENT_SOURCE_DIR}/bench/pointnet_bench.cpp)
target_link_libraries(dtf_bench_pointnet PRIVATE dtf_nets dtf_core)
target_compile_definitions(dtf_bench_pointnet PRIVATE DTF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# libFuzzer targets of the file readers (scripts/fuzz.sh): clang only, with -DDTF_FUZZ=ON.
if(DTF_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(fuzz)
endif()

# The folders' include rules (docs/ARCHITECTURE.md), checked on the sources as they are.
add_test(NAME layers.include_rules COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)

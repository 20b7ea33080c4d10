# libFuzzer targets for the file readers (clang only; configure with -DDTF_FUZZ=ON, which also
# compiles every library with -fsanitize=fuzzer-no-link for coverage; scripts/fuzz.sh builds and
# runs them). Each tests/fuzz/fuzz_<name>.cpp becomes the program dtf_fuzz_<name>; its seeds are
# tests/fuzz/corpus/<name>/.
#
# The targets link dtf_fuzz_readers, the part of dtf_core the readers are made of (common, io,
# eval, geometry and the .sdf format), rather than dtf_core: the procedural shape and scene
# generator is half of dtf_core's compile time and no reader uses it. dtf_core links the same
# files, so a reader that starts to need core/data fails to link here and is added below.
file(GLOB reader_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/common/*.cpp
  ${PROJECT_SOURCE_DIR}/core/geometry/*.cpp
  ${PROJECT_SOURCE_DIR}/core/eval/*.cpp
  ${PROJECT_SOURCE_DIR}/core/io/*.cpp
  ${PROJECT_SOURCE_DIR}/core/field/*.cpp)
add_library(dtf_fuzz_readers STATIC ${reader_sources} ${PROJECT_SOURCE_DIR}/core/data/sdf_samples.cpp)
target_include_directories(dtf_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
get_target_property(core_public_libs dtf_core INTERFACE_LINK_LIBRARIES)
target_link_libraries(dtf_fuzz_readers PUBLIC ${core_public_libs} PRIVATE OpenMeshCore TinyGLTF::TinyGLTF nanoflann::nanoflann)

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" name ${stem})
  add_executable(dtf_fuzz_${name} ${source})
  target_link_libraries(dtf_fuzz_${name} PRIVATE dtf_fuzz_readers)
  target_link_options(dtf_fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# The reader and writer unit tests against the same instrumented (ASan+UBSan) readers: a quick
# sanitizer check of tests/core/io_* without building the whole of dtf_core_tests
# (scripts/asan-tests.sh does that, with gcc). Not registered with ctest; run it directly.
file(GLOB reader_tests CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/tests/core/io_*_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/atomic_file_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/eval_file_test.cpp)
add_executable(dtf_fuzz_reader_tests ${reader_tests})
target_link_libraries(dtf_fuzz_reader_tests PRIVATE dtf_fuzz_readers GTest::gtest GTest::gtest_main)
target_compile_definitions(dtf_fuzz_reader_tests PRIVATE
  DTF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DTF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests"
  DTF_BINARY_DIR="${PROJECT_BINARY_DIR}")

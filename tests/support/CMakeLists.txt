# What many tests share (DESIGN.md, tests/support/): one library every test links, and one more
# for the tests that make a Vulkan context themselves or start lookout on the GPU.
add_library(lookout_test_support STATIC
  article_camera.cpp
  files.cpp
  gray16_read.cpp
  image_compare.cpp
  json.cpp
  point_chunks.cpp
  run_command.cpp
  scratch.cpp
  spawn_lookout.cpp)
target_include_directories(lookout_test_support PUBLIC "${PROJECT_SOURCE_DIR}/tests")
target_link_libraries(lookout_test_support PUBLIC lookout_app GTest::gtest
                      nlohmann_json::nlohmann_json lookout_warnings)
target_compile_definitions(lookout_test_support PUBLIC
  LOOKOUT_BINARY="$<TARGET_FILE:lookout>"
  LOOKOUT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  LOOKOUT_TEST_OUT="${PROJECT_BINARY_DIR}/tests")
# runCommand and spawnLookout start the binary: it is built before any test.
add_dependencies(lookout_test_support lookout)

add_library(lookout_test_gpu STATIC gpu_fixture.cpp cull_check.cpp)
target_link_libraries(lookout_test_gpu PUBLIC lookout_test_support)

# The test process pins the loader to this ICD and turns validation on itself (see
# gpu_environment.cpp), so running a test binary by hand tests the same thing as ctest. An object
# library, not an archive: nothing calls into the file, so a linker would leave it out of one.
add_library(lookout_test_gpu_environment OBJECT gpu_environment.cpp)
target_link_libraries(lookout_test_gpu_environment PUBLIC lookout_test_support)
target_compile_definitions(lookout_test_gpu_environment PUBLIC
  LOOKOUT_TEST_ICD="${LOOKOUT_TEST_ICD}" LOOKOUT_TEST_DEVICE="${LOOKOUT_TEST_DEVICE}")

find_package(GTest REQUIRED)
include(GoogleTest)

# GPU tests run on one known device: lavapipe by default, picked by its ICD file so no other
# driver on the machine can answer. Override both to run the suite on a real GPU.
file(GLOB _lvp_icds /usr/share/vulkan/icd.d/lvp_icd*.json)
list(LENGTH _lvp_icds _lvp_count)
if(_lvp_count GREATER 0)
  list(GET _lvp_icds 0 _lvp_icd)
else()
  set(_lvp_icd "")
endif()
set(LOOKOUT_TEST_ICD "${_lvp_icd}" CACHE FILEPATH "Vulkan ICD JSON the GPU tests load")
set(LOOKOUT_TEST_DEVICE "llvmpipe" CACHE STRING "Substring of the device name GPU tests expect")
if(NOT LOOKOUT_TEST_ICD OR NOT EXISTS "${LOOKOUT_TEST_ICD}")
  message(FATAL_ERROR "No lavapipe ICD under /usr/share/vulkan/icd.d (package mesa-vulkan-drivers;"
                      " run scripts/setup) and LOOKOUT_TEST_ICD not set: GPU tests cannot run.")
endif()
function(lookout_test name)
  cmake_parse_arguments(T "GPU" "" "SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE lookout_core GTest::gtest_main lookout_warnings)
  target_compile_definitions(${name} PRIVATE
    LOOKOUT_BINARY="$<TARGET_FILE:lookout>"
    LOOKOUT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    LOOKOUT_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
  if(T_GPU)
    # The test process pins the loader to this ICD and turns validation on itself (see
    # gpu_environment.cpp), so running a test binary by hand tests the same thing as ctest.
    target_sources(${name} PRIVATE gpu_environment.cpp)
    target_compile_definitions(${name} PRIVATE LOOKOUT_TEST_ICD="${LOOKOUT_TEST_ICD}"
                               LOOKOUT_TEST_DEVICE="${LOOKOUT_TEST_DEVICE}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

lookout_test(math_test SOURCES math_test.cpp)
lookout_test(cpu_test SOURCES cpu_test.cpp)
lookout_test(gpu_test GPU SOURCES gpu_test.cpp cull_check.cpp gpu_fixture.cpp)
lookout_test(work_split_test GPU SOURCES work_split_test.cpp cull_check.cpp gpu_fixture.cpp)
lookout_test(render_test GPU SOURCES render_test.cpp gpu_fixture.cpp)
lookout_test(golden_test GPU SOURCES golden_test.cpp image_compare.cpp gpu_fixture.cpp)
target_compile_definitions(golden_test PRIVATE LOOKOUT_TEST_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden")
lookout_test(cli_test GPU SOURCES cli_test.cpp)
lookout_test(cli_explain_test SOURCES cli_explain_test.cpp)
lookout_test(point_file_test SOURCES point_file_test.cpp)
lookout_test(scene_test SOURCES scene_test.cpp)
lookout_test(camera_path_test SOURCES camera_path_test.cpp)
lookout_test(png_queue_test SOURCES png_queue_test.cpp)
lookout_test(compose_test SOURCES compose_test.cpp)
lookout_test(json_out_test SOURCES json_out_test.cpp)
lookout_test(png_write_test SOURCES png_write_test.cpp ../host/app/bench_png.cpp)
lookout_test(bench_scene_test SOURCES bench_scene_test.cpp ../host/app/bench_scene.cpp)
lookout_test(objects_test GPU SOURCES objects_test.cpp gpu_fixture.cpp)
lookout_test(observer_test GPU SOURCES observer_test.cpp gpu_fixture.cpp)
lookout_test(mixed_test GPU SOURCES mixed_test.cpp gpu_fixture.cpp)
lookout_test(raster_test GPU SOURCES raster_test.cpp image_compare.cpp gpu_fixture.cpp)
# The CLI tests read the commands' JSON back with the library that wrote it.
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
target_link_libraries(cli_explain_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_test lookout)
add_dependencies(cli_explain_test lookout)

# Docs that run (docs/conventions.md, "Commands in the docs"): the extractor, its rules' tests,
# the tool scripts/figures runs, and the test that runs every documented command.
add_library(lookout_doc_commands STATIC doc_commands.cpp)
target_link_libraries(lookout_doc_commands PRIVATE lookout_warnings)
add_executable(doc_commands doc_commands_main.cpp)
target_link_libraries(doc_commands PRIVATE lookout_doc_commands lookout_warnings)
lookout_test(doc_commands_test SOURCES doc_commands_test.cpp)
target_link_libraries(doc_commands_test PRIVATE lookout_doc_commands)
lookout_test(docs_test GPU SOURCES docs_test.cpp image_compare.cpp)
target_link_libraries(docs_test PRIVATE lookout_doc_commands)
target_compile_definitions(docs_test PRIVATE LOOKOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(docs_test lookout)
lookout_test(cli_explain_steps_test SOURCES cli_explain_steps_test.cpp)
target_link_libraries(cli_explain_steps_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_explain_steps_test lookout)

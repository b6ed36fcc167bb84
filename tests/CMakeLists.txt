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
add_subdirectory(support)

# A test binary: its sources, the support library, and with GPU the Vulkan fixture and the
# environment of support/gpu_environment.cpp.
function(lookout_test name)
  cmake_parse_arguments(T "GPU" "" "SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE lookout_test_support GTest::gtest_main)
  if(T_GPU)
    target_link_libraries(${name} PRIVATE lookout_test_gpu lookout_test_gpu_environment)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

lookout_test(math_test SOURCES math_test.cpp)
lookout_test(cpu_test SOURCES cpu_test.cpp)
lookout_test(gpu_test GPU SOURCES gpu_test.cpp)
lookout_test(work_split_test GPU SOURCES work_split_test.cpp)
lookout_test(render_test GPU SOURCES render_test.cpp)
lookout_test(golden_test GPU SOURCES golden_test.cpp)
target_compile_definitions(golden_test PRIVATE LOOKOUT_TEST_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden")
lookout_test(cli_test GPU SOURCES cli_test.cpp)
lookout_test(cli_explain_test SOURCES cli_explain_test.cpp)
lookout_test(cli_errors_test GPU SOURCES cli_errors_test.cpp)
lookout_test(cli_meshes_test GPU SOURCES cli_meshes_test.cpp)
lookout_test(pcd_test GPU SOURCES pcd_test.cpp)
lookout_test(cli_newcomer_test GPU SOURCES cli_newcomer_test.cpp)
lookout_test(atomic_file_test SOURCES atomic_file_test.cpp)
lookout_test(memory_blocks_test GPU SOURCES memory_blocks_test.cpp)
lookout_test(descriptors_test GPU SOURCES descriptors_test.cpp)
lookout_test(debug_names_test GPU SOURCES debug_names_test.cpp)
lookout_test(live_objects_test GPU SOURCES live_objects_test.cpp)
lookout_test(read_input_test SOURCES read_input_test.cpp)
lookout_test(point_file_test SOURCES point_file_test.cpp)
lookout_test(scene_test SOURCES scene_test.cpp)
lookout_test(file_axes_test SOURCES file_axes_test.cpp)
lookout_test(mesh_file_test SOURCES mesh_file_test.cpp)
lookout_test(index_test SOURCES index_test.cpp)
lookout_test(index_select_test SOURCES index_select_test.cpp)
lookout_test(index_render_test GPU SOURCES index_render_test.cpp)
lookout_test(camera_path_test SOURCES camera_path_test.cpp)
lookout_test(png_queue_test SOURCES png_queue_test.cpp)
lookout_test(compose_test SOURCES compose_test.cpp)
lookout_test(json_out_test SOURCES json_out_test.cpp)
lookout_test(png_write_test SOURCES png_write_test.cpp)
lookout_test(bench_scene_test SOURCES bench_scene_test.cpp)
lookout_test(objects_test GPU SOURCES objects_test.cpp)
lookout_test(node_cull_test GPU SOURCES node_cull_test.cpp)
lookout_test(observer_test GPU SOURCES observer_test.cpp)
lookout_test(mixed_test GPU SOURCES mixed_test.cpp)
lookout_test(raster_test GPU SOURCES raster_test.cpp)
lookout_test(point_colors_test GPU SOURCES point_colors_test.cpp)
lookout_test(draw_over_last_test GPU SOURCES draw_over_last_test.cpp)
lookout_test(outputs_test GPU SOURCES outputs_test.cpp)
lookout_test(image_test SOURCES image_test.cpp)
lookout_test(las_test SOURCES las_test.cpp)
lookout_test(ply_variants_test SOURCES ply_variants_test.cpp)
lookout_test(cloud_test SOURCES cloud_test.cpp)
lookout_test(cli_clouds_test GPU SOURCES cli_clouds_test.cpp)
lookout_test(cli_axes_test GPU SOURCES cli_axes_test.cpp)
lookout_test(cli_stream_test GPU SOURCES cli_stream_test.cpp)
lookout_test(cli_outputs_test GPU SOURCES cli_outputs_test.cpp)

# Docs that run (docs/conventions.md, "Commands in the docs"): the extractor, its rules' tests,
# the tool scripts/figures runs, and the test that runs every documented command.
add_library(lookout_doc_commands STATIC doc_commands.cpp doc_prose.cpp)
target_link_libraries(lookout_doc_commands PRIVATE lookout_warnings)
# GCC 12's <regex> warns of a maybe-uninitialized std::function inside libstdc++ when built with
# the sanitizers (a false positive in the library's own code, not in lookout's).
target_compile_options(lookout_doc_commands PRIVATE -Wno-maybe-uninitialized)
add_executable(doc_commands doc_commands_main.cpp)
target_link_libraries(doc_commands PRIVATE lookout_doc_commands lookout_warnings)
lookout_test(doc_commands_test SOURCES doc_commands_test.cpp doc_prose_test.cpp)
target_link_libraries(doc_commands_test PRIVATE lookout_doc_commands)
lookout_test(docs_test GPU SOURCES docs_test.cpp)
target_link_libraries(docs_test PRIVATE lookout_doc_commands)
target_compile_definitions(docs_test PRIVATE LOOKOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LOOKOUT_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
lookout_test(docs_prose_test GPU SOURCES docs_prose_test.cpp)
target_link_libraries(docs_prose_test PRIVATE lookout_doc_commands)
# It uses <regex> too: the same GCC 12 false positive as lookout_doc_commands under the sanitizers.
target_compile_options(docs_prose_test PRIVATE -Wno-maybe-uninitialized)
target_compile_definitions(docs_prose_test PRIVATE LOOKOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lookout_test(cli_explain_steps_test SOURCES cli_explain_steps_test.cpp)
lookout_test(trace_test GPU SOURCES trace_test.cpp)
lookout_test(camera_file_test SOURCES camera_file_test.cpp)
lookout_test(cli_camera_test GPU SOURCES cli_camera_test.cpp)
lookout_test(ortho_cull_test GPU SOURCES ortho_cull_test.cpp)
lookout_test(cli_signals_test GPU SOURCES cli_signals_test.cpp)
lookout_test(figures_test SOURCES figures_test.cpp)
lookout_test(observer_legend_test GPU SOURCES observer_legend_test.cpp)
lookout_test(cli_hostile_test GPU SOURCES cli_hostile_test.cpp)

# --- lookout as a library, from outside (include/lookout/) --------------------------------------
# The GPU environment of gpu_environment.cpp, for tests that are not GoogleTest binaries.
set(LOOKOUT_TEST_GPU_ENV "VK_DRIVER_FILES=${LOOKOUT_TEST_ICD}" "VK_ICD_FILENAMES=${LOOKOUT_TEST_ICD}"
    "LOOKOUT_DEVICE=${LOOKOUT_TEST_DEVICE}" "LOOKOUT_VALIDATION=1"
    "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/cache")
# The C++ API through its public headers only, as a program links it (not lookout_core).
add_executable(api_test api_test.cpp support/gpu_environment.cpp)
target_link_libraries(api_test PRIVATE lookout_api GTest::gtest_main lookout_warnings)
target_compile_definitions(api_test PRIVATE LOOKOUT_TEST_ICD="${LOOKOUT_TEST_ICD}"
                           LOOKOUT_TEST_DEVICE="${LOOKOUT_TEST_DEVICE}"
                           LOOKOUT_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(api_test DISCOVERY_TIMEOUT 30)
add_executable(png_same png_same.cpp)
target_link_libraries(png_same PRIVATE lookout_core lookout_warnings)
# An installed prefix, a project of its own that finds it, its PNG against the CLI's.
add_test(NAME Consumer.BuildsAgainstAnInstalledPrefix
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer -DCXX=${CMAKE_CXX_COMPILER}
                 -DLOOKOUT=$<TARGET_FILE:lookout> -DPNG_SAME=$<TARGET_FILE:png_same>
                 -DPYTHON=$<$<AND:$<TARGET_EXISTS:lookout_python>,$<NOT:$<BOOL:${LOOKOUT_SANITIZE}>>>:${Python3_EXECUTABLE}>
                 -DSANITIZE=${LOOKOUT_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(Consumer.BuildsAgainstAnInstalledPrefix PROPERTIES
                     ENVIRONMENT "${LOOKOUT_TEST_GPU_ENV}")
# The Python module's pytest tests (tests/python), one ctest test per file. Not in the sanitizer
# build: a Python that is not built with ASan cannot load a module that is (the ASan runtime must
# come first); the API under the module is tested there by api_test and the consumer.
if(TARGET lookout_python AND NOT LOOKOUT_SANITIZE)
  add_dependencies(docs_test lookout_python)  # README runs docs/examples/from_python.py
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy"
                  RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(_no_pytest)
    message(FATAL_ERROR "lookout: the Python tests need python3-pytest and python3-numpy "
                        "(scripts/setup installs them); -DLOOKOUT_PYTHON=OFF builds without the module")
  else()
    foreach(file render cull errors threads attributes)
      add_test(NAME Python.${file}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                       ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${file}.py)
      set_tests_properties(Python.${file} PROPERTIES ENVIRONMENT
        "${LOOKOUT_TEST_GPU_ENV};PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_BINARY_DIR}/python;LOOKOUT_BINARY=$<TARGET_FILE:lookout>;LOOKOUT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    endforeach()
  endif()
endif()

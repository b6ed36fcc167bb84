cmake_minimum_required(VERSION 3.25)
project(lookout VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LOOKOUT_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(LOOKOUT_TESTS "Build the tests" ON)
option(LOOKOUT_FUZZ "Build the libFuzzer harnesses (clang; scripts/fuzz)" OFF)
option(LOOKOUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LOOKOUT_PYTHON "Build the Python module (pybind11, numpy) when they are installed" ON)

find_package(Vulkan REQUIRED COMPONENTS glslc)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
# libdeflate (Debian's 1.14 ships a pkg-config file, no CMake package): the PNG encoder.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# libbrotli-dev: the decoder of BROTLI-encoded Potree indexes (PotreeConverter's default).
pkg_check_modules(BROTLIDEC REQUIRED IMPORTED_TARGET libbrotlidec)
find_package(Threads REQUIRED)
find_package(assimp REQUIRED)
find_package(liblzf REQUIRED)
find_package(nlohmann_json REQUIRED)

# scripts/test's second build: the whole suite under ASan and UBSan, any report fatal.
if(LOOKOUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_definitions(LOOKOUT_SANITIZE)
endif()

# One place for the warning set; no fast-math anywhere (the cull relies on NaN comparisons).
# -Wno-missing-field-initializers: the Vulkan idiom `VkXxxCreateInfo info = {VK_STRUCTURE_TYPE_..};`
# zero-fills every other member by the language's rules, which is the intent; GCC 12 flags it
# (even with designated initializers). Every other -Wextra warning stays on.
add_library(lookout_warnings INTERFACE)
target_compile_options(lookout_warnings INTERFACE -Wall -Wextra -Wshadow
                       -Wno-missing-field-initializers $<$<BOOL:${LOOKOUT_WERROR}>:-Werror>)

# --- shaders: GLSL -> SPIR-V at build time, embedded as uint32 arrays (glslc -mfmt=num) -------
set(LOOKOUT_SHADERS
    cull_points.comp cull_points_subgroup.comp cull_points_atomic.comp cull_points_nocompact.comp
    points.vert points.frag cull_objects.comp mesh.vert mesh.frag observer_points.vert
    observer_lines.vert observer.frag observer_mesh.vert observer_mesh.frag raster_points64.comp
    raster_points32.comp raster_resolve.comp raster_index.comp node_cull.comp)
set(LOOKOUT_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
set(LOOKOUT_SPV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${LOOKOUT_SPV_DIR})
set(LOOKOUT_SPV_INCS "")
foreach(shader ${LOOKOUT_SHADERS})
  set(inc ${LOOKOUT_SPV_DIR}/${shader}.inc)
  add_custom_command(
    OUTPUT ${inc}
    COMMAND Vulkan::glslc --target-env=vulkan1.3 -O -Werror -I ${LOOKOUT_SHADER_DIR}
            -mfmt=num -o ${inc} ${LOOKOUT_SHADER_DIR}/${shader}
    # Every shader depends on the shared header, so editing it rebuilds them all.
    DEPENDS ${LOOKOUT_SHADER_DIR}/${shader} ${LOOKOUT_SHADER_DIR}/shared.h
            ${LOOKOUT_SHADER_DIR}/cull_common.glsl ${LOOKOUT_SHADER_DIR}/cull_classify.glsl
            ${LOOKOUT_SHADER_DIR}/cull_object_classify.glsl ${LOOKOUT_SHADER_DIR}/raster_common.glsl
            ${LOOKOUT_SHADER_DIR}/points_color.glsl ${LOOKOUT_SHADER_DIR}/srgb.glsl
    COMMENT "glslc ${shader}"
    VERBATIM)
  list(APPEND LOOKOUT_SPV_INCS ${inc})
endforeach()
set_source_files_properties(host/vk/embedded_shaders.cpp PROPERTIES OBJECT_DEPENDS
                            "${LOOKOUT_SPV_INCS}")

# --- the core library ------------------------------------------------------------------------
add_library(lookout_core STATIC
  host/math/rotation.cpp
  host/math/camera.cpp
  host/math/move.cpp
  host/math/view_matrix.cpp
  host/cull/cull_settings.cpp
  host/cpu/cull.cpp
  host/gpu/cull_params.cpp
  host/vk/check.cpp
  host/vk/context.cpp
  host/vk/keep_libraries.cpp
  host/vk/resources.cpp
  host/vk/barriers.cpp
  host/vk/descriptors.cpp
  host/vk/debug_utils.cpp
  host/vk/live_objects.cpp
  host/vk/memory_blocks.cpp
  host/vk/embedded_shaders.cpp
  host/gpu/layout_asserts.cpp
  host/gpu/chunks.cpp
  host/vk/vk_objects.cpp
  host/gpu/frame.cpp
  host/vk/pipeline_cache.cpp
  host/gpu/cull_pass.cpp
  host/gpu/render_target.cpp
  host/vk/graphics_pipeline.cpp
  host/gpu/view_settings.cpp
  host/gpu/camera_pass.cpp
  host/gpu/pipeline_raster.cpp
  host/gpu/compute_raster.cpp
  host/gpu/observer_view.cpp
  host/gpu/observer_pass.cpp
  host/gpu/points.cpp
  host/gpu/point_readback.cpp
  host/gpu/rasters.cpp
  host/gpu/pixel_readback.cpp
  host/gpu/renderer.cpp
  host/scene/default_scene.cpp
  host/scene/procedural.cpp
  host/scene/point_file.cpp
  host/scene/byte_source.cpp
  host/scene/point_reader.cpp
  host/scene/text_points.cpp
  host/scene/ply_header.cpp
  host/scene/ply_file.cpp
  host/scene/las_file.cpp
  host/scene/pcd_file.cpp
  host/scene/point_cloud.cpp
  host/scene/color_mode.cpp
  host/scene/fit.cpp
  host/scene/point_writer.cpp
  host/scene/meshes.cpp
  host/scene/mesh_file.cpp
  host/scene/mesh_color.cpp
  host/scene/object_scenes.cpp
  host/scene/scene_source.cpp
  host/scene/file_axes.cpp
  host/cpu/cull_objects.cpp
  host/cpu/raster.cpp
  host/gpu/objects.cpp
  host/gpu/object_cull_pass.cpp
  host/gpu/object_draw.cpp
  host/gpu/object_readback.cpp
  host/gpu/object_observer_draw.cpp
  host/gpu/nodes.cpp
  host/gpu/node_cull_pass.cpp
  host/gpu/node_readback.cpp
  host/gpu/node_tests.cpp
  host/io/png_write.cpp
  host/io/library_versions.cpp
  host/io/png_encode.cpp
  host/io/atomic_file.cpp
  host/io/read_input.cpp
  host/io/png_queue.cpp
  host/io/compose.cpp
  host/io/rgba_draw.cpp
  host/io/png_gray16.cpp
  host/image/depth_image.cpp
  host/image/eye_dome.cpp
  host/io/json_out.cpp
  host/io/camera_json.cpp
  host/index/potree_format.cpp
  host/index/quantize.cpp
  host/index/node_build.cpp
  host/index/chunk_plan.cpp
  host/index/chunk_files.cpp
  host/index/index_axes.cpp
  host/index/octree_build.cpp
  host/index/potree_write.cpp
  host/index/potree_read.cpp
  host/index/node_select.cpp
  host/index/node_cache.cpp
  host/index/index_dir.cpp
  host/scene/camera_path.cpp
  host/scene/stroke_font.cpp
  host/scene/figure_builder.cpp
  host/scene/figure_layout.cpp
  host/scene/figure_parts.cpp
  host/scene/figures.cpp
  host/scene/figures_rows.cpp
  host/scene/figures_world_up.cpp
  host/scene/figures_example.cpp
  host/scene/figures_cull.cpp
  host/scene/figures_moves.cpp
  host/scene/figures_diagram.cpp
  host/scene/observer_legend.cpp
)
target_include_directories(lookout_core PUBLIC host ${LOOKOUT_SHADER_DIR}
                           PRIVATE ${LOOKOUT_SPV_DIR})
target_compile_definitions(lookout_core PUBLIC GLM_FORCE_RADIANS GLM_FORCE_DEPTH_ZERO_TO_ONE
                           GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(lookout_core PUBLIC Vulkan::Vulkan glm::glm PNG::PNG Threads::Threads
                      nlohmann_json::nlohmann_json PRIVATE assimp::assimp liblzf::liblzf ZLIB::ZLIB
                      PkgConfig::LIBDEFLATE PkgConfig::BROTLIDEC lookout_warnings)
# Linked into liblookout.so and the Python module, both shared objects.
set_target_properties(lookout_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The CPU reference must decide keep/cull exactly as the shader does (which is `precise`): no
# FMA contraction in the code that computes d.
set_source_files_properties(host/cpu/cull.cpp host/cpu/cull_objects.cpp host/cpu/raster.cpp
                            host/index/node_select.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=off)
# GCC 12's -Wrestrict false positive (its bug 105329) on `std::string = "r"` once the sanitizers
# inline it: these files name the octree's root so.
set_source_files_properties(host/index/chunk_plan.cpp host/index/octree_build.cpp
                            host/index/potree_read.cpp PROPERTIES COMPILE_OPTIONS -Wno-restrict)

set_source_files_properties(host/app/cli/cmd_help.cpp PROPERTIES COMPILE_DEFINITIONS
                            LOOKOUT_VERSION="${PROJECT_VERSION}")

# --- the commands, as a library: main.cpp and the tests link it ----------------------------------
# A folder per command (render/, cull/, verify/, explain/, trace/, index/, bench/) and cli/ for
# what they share. CLI11 stays private: only the headers that register options include it, and
# whoever includes those (main.cpp) links CLI11 itself.
add_library(lookout_app STATIC
  host/app/cli/axes_options.cpp
  host/app/cli/camera_file.cpp
  host/app/cli/camera_options.cpp
  host/app/cli/cmd_devices.cpp
  host/app/cli/cmd_gen_points.cpp
  host/app/cli/cmd_help.cpp
  host/app/cli/cull_options.cpp
  host/app/cli/gpu_session.cpp
  host/app/cli/interrupt.cpp
  host/app/cli/progress.cpp
  host/app/cli/report.cpp
  host/app/cli/view_options.cpp
  host/app/render/cmd_render.cpp
  host/app/render/frame_files.cpp
  host/app/render/frame_outputs.cpp
  host/app/render/index_scene.cpp
  host/app/render/point_stream.cpp
  host/app/render/render_frame.cpp
  host/app/render/render_options.cpp
  host/app/render/render_path.cpp
  host/app/render/render_report.cpp
  host/app/render/render_stream.cpp
  host/app/render/scene_view.cpp
  host/app/cull/cmd_cull.cpp
  host/app/verify/cmd_verify.cpp
  host/app/verify/verify_index.cpp
  host/app/verify/verify_raster.cpp
  host/app/verify/verify_raster_scenes.cpp
  host/app/explain/cmd_explain.cpp
  host/app/explain/cmd_figure.cpp
  host/app/explain/explain_errata.cpp
  host/app/explain/explain_print.cpp
  host/app/explain/explain_right_handed.cpp
  host/app/explain/explain_sphere.cpp
  host/app/trace/trace.cpp
  host/app/trace/trace_buffers.cpp
  host/app/trace/trace_render.cpp
  host/app/index/cmd_index.cpp
  host/app/bench/bench_index.cpp
  host/app/bench/bench_lod.cpp
  host/app/bench/bench_kernels.cpp
  host/app/bench/bench_mesh.cpp
  host/app/bench/bench_png.cpp
  host/app/bench/bench_record.cpp
  host/app/bench/bench_render.cpp
  host/app/bench/bench_scene.cpp
  host/app/bench/bench_soak.cpp
  host/app/bench/bench_startup.cpp
  host/app/bench/bench_stream.cpp
  host/app/bench/cmd_bench.cpp
)
target_link_libraries(lookout_app PUBLIC lookout_core PRIVATE CLI11::CLI11 lookout_warnings)

# --- the CLI ---------------------------------------------------------------------------------
add_executable(lookout host/app/main.cpp)
target_link_libraries(lookout PRIVATE lookout_app CLI11::CLI11 lookout_warnings)

# --- the library: the public API (include/lookout/) over one layer (host/api/) ------------------
# Before any use of CMAKE_INSTALL_*: a fresh configure would export an empty include directory.
include(GNUInstallDirs)
# liblookout.so exports the API alone (hidden visibility, the static core's symbols excluded), so
# a program links it without lookout's own dependencies. Named lookout_api here: the CLI has the
# target name lookout; installed and exported as lookout::lookout.
add_library(lookout_api SHARED
  host/api/camera_api.cpp
  host/api/scene_api.cpp
  host/api/cull_api.cpp
  host/api/renderer_api.cpp
)
add_library(lookout::lookout ALIAS lookout_api)
set_target_properties(lookout_api PROPERTIES OUTPUT_NAME lookout EXPORT_NAME lookout
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(lookout_api PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(lookout_api PUBLIC cxx_std_20)
target_link_libraries(lookout_api PRIVATE lookout_core lookout_warnings)
target_link_options(lookout_api PRIVATE -Wl,--exclude-libs,ALL)

include(CMakePackageConfigHelpers)
set(LOOKOUT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/lookout)
install(TARGETS lookout RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS lookout_api EXPORT lookoutTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/lookout DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lookoutTargets NAMESPACE lookout:: DESTINATION ${LOOKOUT_CMAKE_DIR})
configure_package_config_file(cmake/lookoutConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/lookoutConfig.cmake
                              INSTALL_DESTINATION ${LOOKOUT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lookoutConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lookoutConfig.cmake
        ${CMAKE_CURRENT_BINARY_DIR}/lookoutConfigVersion.cmake DESTINATION ${LOOKOUT_CMAKE_DIR})

# --- the Python module -------------------------------------------------------------------------
# Debian's pybind11-dev and python3-numpy are Debian's Python's: use it unless told otherwise
# (a python3 first on PATH, e.g. pyenv's, cannot import them).
if(LOOKOUT_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(LOOKOUT_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
    add_subdirectory(python)
  else()
    # Loud, not a quiet skip: a build that silently lost the module would pass its tests green.
    message(FATAL_ERROR "lookout: the Python module needs pybind11-dev and python3-dev (scripts/setup "
                        "installs them); -DLOOKOUT_PYTHON=OFF builds without it")
  endif()
endif()

# --- fuzz harnesses ----------------------------------------------------------------------------
if(LOOKOUT_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- tests -----------------------------------------------------------------------------------
if(LOOKOUT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

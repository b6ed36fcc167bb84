# libFuzzer harnesses (scripts/fuzz builds and runs them): clang with
# -fsanitize=fuzzer,address,undefined, every parser of user input and only what it needs.
find_package(assimp REQUIRED)
find_package(liblzf REQUIRED)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LOOKOUT_FUZZ needs clang (scripts/fuzz uses clang++-15)")
endif()
set(_sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_library(lookout_parsers STATIC
  ${PROJECT_SOURCE_DIR}/host/scene/point_file.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/ply_file.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/byte_source.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/point_reader.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/text_points.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/ply_header.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/las_file.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/pcd_file.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/camera_path.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/mesh_file.cpp
  ${PROJECT_SOURCE_DIR}/host/io/read_input.cpp
  ${PROJECT_SOURCE_DIR}/host/math/move.cpp
  ${PROJECT_SOURCE_DIR}/host/math/rotation.cpp
  ${PROJECT_SOURCE_DIR}/host/math/camera.cpp
  ${PROJECT_SOURCE_DIR}/host/math/view_matrix.cpp
  ${PROJECT_SOURCE_DIR}/host/io/camera_json.cpp
  ${PROJECT_SOURCE_DIR}/host/io/json_out.cpp
  ${PROJECT_SOURCE_DIR}/host/io/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/host/app/cli/camera_options.cpp
  ${PROJECT_SOURCE_DIR}/host/app/cli/axes_options.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/file_axes.cpp
  ${PROJECT_SOURCE_DIR}/host/app/cli/view_options.cpp)
target_include_directories(lookout_parsers PUBLIC ${PROJECT_SOURCE_DIR}/host
                           ${PROJECT_SOURCE_DIR}/shaders)
target_compile_definitions(lookout_parsers PUBLIC GLM_FORCE_RADIANS GLM_FORCE_DEPTH_ZERO_TO_ONE
                           GLM_ENABLE_EXPERIMENTAL)
target_compile_options(lookout_parsers PUBLIC ${_sanitize} -fsanitize=fuzzer-no-link)
target_link_libraries(lookout_parsers PUBLIC glm::glm CLI11::CLI11 Vulkan::Headers
                      nlohmann_json::nlohmann_json
                      assimp::assimp liblzf::liblzf lookout_warnings)

set(LOOKOUT_FUZZ_TARGETS points ply f32 las pcd obj camera_path camera_json cli_values)
set(_fn_points points)
set(_fn_ply ply)
set(_fn_f32 f32)
set(_fn_las las)
set(_fn_pcd pcd)
set(_fn_obj obj)
set(_fn_camera_path cameraPath)
set(_fn_camera_json cameraJson)
set(_fn_cli_values cliValues)
foreach(t ${LOOKOUT_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_parsers.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE FUZZ_TARGET=${_fn_${t}})
  target_link_libraries(fuzz_${t} PRIVATE lookout_parsers)
  target_link_options(fuzz_${t} PRIVATE ${_sanitize} -fsanitize=fuzzer)
endforeach()
list(TRANSFORM LOOKOUT_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE _fuzz_exes)
add_custom_target(fuzz_harnesses DEPENDS ${_fuzz_exes})

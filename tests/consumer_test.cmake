# ctest's Consumer.BuildsAgainstInstalledPrefix: installs the build tree into a fresh prefix,
# configures and builds tests/consumer against it (find_package(lookout CONFIG REQUIRED)), runs
# it on docs/examples/cloud.ply, and compares its PNG with the CLI's of the same scene and camera
# (decoded pixels, by png_same); with PYTHON, imports the installed module from the prefix.
# -D BUILD, SOURCE, WORK, CXX, LOOKOUT, PNG_SAME [PYTHON] [SANITIZE].
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
# In the sanitizer build the library needs the ASan runtime first: the program is built with it.
set(flags "")
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined)
endif()
run(${CMAKE_COMMAND} -S ${SOURCE}/tests/consumer -B ${WORK}/build -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release ${flags})
run(${CMAKE_COMMAND} --build ${WORK}/build)
set(scene ${SOURCE}/docs/examples/cloud.ply)
run(${WORK}/build/consumer ${scene} ${WORK}/api.png)
run(${LOOKOUT} render --scene ${scene} --eye -1,0,1 --target -2,0,2 --pitch 45 --size 320x180
    --out ${WORK}/cli.png)
run(${PNG_SAME} ${WORK}/api.png ${WORK}/cli.png)
if(PYTHON)
  file(GLOB_RECURSE module ${prefix}/lib*/python3/dist-packages/lookout*.so)
  if(NOT module)
    message(FATAL_ERROR "the install put no Python module under ${prefix}")
  endif()
  get_filename_component(site ${module} DIRECTORY)
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON} -c
      "import lookout; assert lookout.Camera.article().eye == (-1, 0, 1)")
endif()

# The Python module `lookout` (pybind11 over include/lookout/). Usable from the build tree with
# PYTHONPATH=<build>/python; installed by `cmake --install` into the prefix's site-packages.
file(RELATIVE_PATH LOOKOUT_PYTHON_TO_LIB /${LOOKOUT_PYTHON_INSTALL_DIR} /${CMAKE_INSTALL_LIBDIR})
# NO_EXTRAS: no LTO (a slower link, and GCC 12 warns falsely in it about std::string)
pybind11_add_module(lookout_python MODULE NO_EXTRAS module.cpp arrays.cpp)
set_target_properties(lookout_python PROPERTIES OUTPUT_NAME lookout
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
                      INSTALL_RPATH "$ORIGIN/${LOOKOUT_PYTHON_TO_LIB}")
target_link_libraries(lookout_python PRIVATE lookout_api lookout_warnings)
install(TARGETS lookout_python LIBRARY DESTINATION ${LOOKOUT_PYTHON_INSTALL_DIR})

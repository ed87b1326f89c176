# The `wsd` Python module: one extension module linking the family libraries (built with -fPIC).
pybind11_add_module(wsd_python wsd_module.cc)
set_target_properties(wsd_python PROPERTIES OUTPUT_NAME wsd LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(wsd_python PRIVATE wsd_harness wsd_reach wsd_gmm wsd_moments wsd_kinematics wsd_core)

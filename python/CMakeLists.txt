# The `wsd` Python module: one extension module linking the family libraries (built with -fPIC),
# its type stub wsd.pyi beside it (build/python/, and installed with it: cmake/WsdInstall.cmake),
# and the same stub as the stub-only package wsd-stubs (PEP 561), which mypy finds on PYTHONPATH.
pybind11_add_module(wsd_python wsd_module.cc harness_binding.cc)
set_target_properties(wsd_python PROPERTIES OUTPUT_NAME wsd LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(wsd_python PRIVATE wsd_harness wsd_reach wsd_gmm wsd_moments wsd_kinematics wsd_core)
# The column roles of wsd.read_results: tools/gate/roles.json compiled in (re-configured when it changes).
set(roles_json ${PROJECT_SOURCE_DIR}/tools/gate/roles.json)
file(READ ${roles_json} WSD_ROLES_JSON)
configure_file(roles_json.h.in ${CMAKE_CURRENT_BINARY_DIR}/roles_json.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${roles_json})
target_include_directories(wsd_python PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
configure_file(wsd.pyi ${CMAKE_BINARY_DIR}/python/wsd.pyi COPYONLY)
configure_file(wsd.pyi ${CMAKE_BINARY_DIR}/python/wsd-stubs/__init__.pyi COPYONLY)

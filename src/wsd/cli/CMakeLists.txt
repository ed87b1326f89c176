# The command implementations are a library (wsd_cli) so that tests can link them; main.cc is the binary.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(wsd_cli STATIC ${sources})
target_include_directories(wsd_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wsd_cli PUBLIC wsd_harness)
add_executable(wsd main.cc)
target_link_libraries(wsd PRIVATE wsd_cli)
set_target_properties(wsd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

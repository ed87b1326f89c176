# One Google Benchmark executable per suite file (bench/<name>_bench.cc → wsd_<name>_bench), each
# with the calibration kernels of bench/calibration.cc (the regression gate calibrates every suite
# process by its own kernels).
file(GLOB suites CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(suite ${suites})
  get_filename_component(stem ${suite} NAME_WE)
  add_executable(wsd_${stem} ${suite} ${CMAKE_CURRENT_SOURCE_DIR}/calibration.cc)
  target_link_libraries(wsd_${stem} PRIVATE benchmark::benchmark)
  # The family libraries a suite uses are listed in bench/<name>_bench.libs (one target per line).
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${stem}.libs libraries)
  target_link_libraries(wsd_${stem} PRIVATE ${libraries})
  wsd_target_flags(wsd_${stem})
  target_compile_definitions(wsd_${stem} PRIVATE WSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # robot files of configs/
endforeach()

# The instruction-count workloads (bench/workloads.cc), counted under callgrind by scripts/bench.sh.
find_path(WSD_CALLGRIND_INCLUDE_DIR valgrind/callgrind.h)
if(NOT WSD_CALLGRIND_INCLUDE_DIR)
  message(FATAL_ERROR "valgrind/callgrind.h not found: install the Debian package valgrind (scripts/setup.sh does)")
endif()
add_executable(wsd_workloads workloads.cc)
target_include_directories(wsd_workloads PRIVATE ${WSD_CALLGRIND_INCLUDE_DIR})
target_link_libraries(wsd_workloads PRIVATE wsd_planning wsd_density wsd_moments wsd_reach)
wsd_target_flags(wsd_workloads)
# URDF robots and the FK peer: orocos-KDL's recursive solver beside wsd's batched FK (bench/peers/kdl_fk_bench.cc).
add_executable(wsd_kdl_fk_bench ${CMAKE_CURRENT_SOURCE_DIR}/peers/kdl_fk_bench.cc ${CMAKE_CURRENT_SOURCE_DIR}/calibration.cc)
target_link_libraries(wsd_kdl_fk_bench PRIVATE benchmark::benchmark wsd_moments ${orocos_kdl_LIBRARIES}
                      ${KDL_PARSER_LIBRARY} urdfdom::urdfdom_model)
wsd_target_flags(wsd_kdl_fk_bench)
target_compile_definitions(wsd_kdl_fk_bench PRIVATE WSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

include(GoogleTest)
# The timeout of each test: a net against hangs, not a timing assertion. The sanitizer build
# (scripts/asan-configure.sh) raises it, as its tests run 10-60 times slower (docs/limits.md).
set(WSD_TEST_TIMEOUT 300 CACHE STRING "ctest timeout of each test [s]")
# Every test writes its scratch files under the build tree, so that test runs of several build
# trees (worktrees, CI beside a developer) never share a folder in /tmp.
set(WSD_TEST_TMPDIR ${CMAKE_BINARY_DIR}/test-tmp)
file(MAKE_DIRECTORY ${WSD_TEST_TMPDIR})
set(WSD_TEST_ENVIRONMENT "TMPDIR=${WSD_TEST_TMPDIR};TEST_TMPDIR=${WSD_TEST_TMPDIR}")
# One test executable per family, from every .cc in tests/<family>; it links that family's library.
foreach(family kernels core kinematics moments gmm density reach planning dexterity harness cli)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${family}/*.cc)
  if(sources AND TARGET wsd_${family})
    add_executable(wsd_${family}_tests ${sources})
    target_link_libraries(wsd_${family}_tests PRIVATE wsd_${family} GTest::gtest GTest::gtest_main)
    wsd_target_flags(wsd_${family}_tests)
    target_compile_definitions(wsd_${family}_tests PRIVATE WSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(wsd_${family}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${WSD_TEST_TIMEOUT} ENVIRONMENT "${WSD_TEST_ENVIRONMENT}")
  endif()
endforeach()
# The kernel tests are compiled as the kernels are (the fused path of kernels/fast_math.h in a
# native build); with WSD_NATIVE their math tests run again compiled for baseline x86-64 (the
# unfused path, which every other translation unit of wsd would get).
if(TARGET wsd_kernels_tests)
  target_compile_options(wsd_kernels_tests PRIVATE ${WSD_KERNEL_FLAGS})
  target_link_libraries(wsd_kernels_tests PRIVATE wsd_core)
endif()
if(WSD_NATIVE)
  add_executable(wsd_portable_math_tests kernels/fast_math_test.cc kernels/fast_exp_test.cc)
  target_link_libraries(wsd_portable_math_tests PRIVATE wsd_core GTest::gtest GTest::gtest_main)
  wsd_target_flags(wsd_portable_math_tests)
  gtest_discover_tests(wsd_portable_math_tests TEST_PREFIX portable. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
# The command-line tests run the real `wsd` binary and check exit codes and messages.
if(TARGET wsd_cli_tests)
  add_dependencies(wsd_cli_tests wsd)
  target_compile_definitions(wsd_cli_tests PRIVATE WSD_BINARY="$<TARGET_FILE:wsd>")
endif()
add_subdirectory(gate)
add_subdirectory(figures)
# The fuzz targets' seed corpora and kept findings, replayed under their oracle (fuzz/).
if(TARGET wsd_harness)
  add_executable(wsd_fuzz_regression_tests fuzz/fuzz_regression_test.cc)
  target_link_libraries(wsd_fuzz_regression_tests PRIVATE wsd_harness GTest::gtest GTest::gtest_main)
  wsd_target_flags(wsd_fuzz_regression_tests)
  target_include_directories(wsd_fuzz_regression_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  target_compile_definitions(wsd_fuzz_regression_tests PRIVATE WSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(wsd_fuzz_regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${WSD_TEST_TIMEOUT} ENVIRONMENT "${WSD_TEST_ENVIRONMENT}")
endif()
# The kinematics tests check wsd's FK against orocos-KDL (an independent peer).
if(TARGET wsd_kinematics_tests)
  target_link_libraries(wsd_kinematics_tests PRIVATE ${orocos_kdl_LIBRARIES} ${KDL_PARSER_LIBRARY} urdfdom::urdfdom_model)
endif()
# The planning tests also exercise OMPL's nearest-neighbour structures directly.
if(TARGET wsd_planning_tests)
  target_include_directories(wsd_planning_tests PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(wsd_planning_tests PRIVATE ${OMPL_LIBRARIES})
endif()
# The planner benchmark's OMPL log: converted by Debian's ompl_benchmark_statistics, queried in SQLite.
add_test(NAME planner_arena.ompl_log
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/planner_arena/test_ompl_log.py $<TARGET_FILE:wsd>
                 ${WSD_TEST_TMPDIR}/planner_arena ${PROJECT_SOURCE_DIR})
set_tests_properties(planner_arena.ompl_log PROPERTIES TIMEOUT ${WSD_TEST_TIMEOUT})
# The reach map's HDF5 layout, read back with h5py (Debian python3-h5py).
add_test(NAME reach.hdf5_layout COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reach/test_capability_h5.py
                                        $<TARGET_FILE:wsd> ${WSD_TEST_TMPDIR}/reach_hdf5)
set_tests_properties(reach.hdf5_layout PROPERTIES TIMEOUT ${WSD_TEST_TIMEOUT})
# Repository structure: one definition per type name across src/ headers, no pointers outside.
add_test(NAME structure.unit COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/structure)
# -march=native only on the Eigen-free kernels (docs/architecture.md, "Build").
add_test(NAME structure.native_flags COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/structure/check_native_flags.py
                                             ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${WSD_NATIVE})
# Every C++ file matches the committed .clang-format (scripts/format.sh rewrites them).
add_test(NAME structure.format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
# The sweep scripts' argument and config checks (scripts/sweep-parallel.sh, scripts/slurm/submit.sh).
add_test(NAME scripts.arguments COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/scripts -p "test_*.py")
set_tests_properties(scripts.arguments PROPERTIES TIMEOUT ${WSD_TEST_TIMEOUT} ENVIRONMENT "WSD=$<TARGET_FILE:wsd>")
# The Python module's tests (pytest), against the `wsd` command and independent computations.
if(TARGET wsd_python)
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES TIMEOUT ${WSD_TEST_TIMEOUT} ENVIRONMENT
                       "PYTHONPATH=${CMAKE_BINARY_DIR}/python;WSD_BINARY=$<TARGET_FILE:wsd>;WSD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
# A project outside the tree builds against the installed wsd (find_package(wsd), wsd::moments).
set(consumer_python "")
if(TARGET wsd_python)
  set(consumer_python -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_DIR=${WSD_PYTHON_INSTALL_DIR})
endif()
add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -DWORK=${CMAKE_BINARY_DIR}/consumer-test ${consumer_python} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT ${WSD_TEST_TIMEOUT})

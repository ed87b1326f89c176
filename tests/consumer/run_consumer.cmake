# ctest: installs the build tree into WORK/prefix, then configures, builds and runs the consumer
# project (tests/consumer) against it with find_package(wsd), runs the installed `wsd` command and,
# when the Python module was built, imports it from the prefix, checks a closed form and runs the
# worked example of docs/python.md against the installed command (tests/python/check_worked_example.py).
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... [-DPYTHON=... -DPYTHON_DIR=...] -P run_consumer.cmake
file(REMOVE_RECURSE ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix)
# Only the installed tree: the build and source folders are not on the search path.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/build -G Ninja -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${WORK}/build/consumer)
run(${WORK}/prefix/bin/wsd moments --robot planar-2 --order 2)
if(PYTHON_DIR)
  # E[x² + y²] = 0.5 for planar-2 (tests/consumer/consumer.cc), from the installed module.
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${WORK}/prefix/${PYTHON_DIR} ${PYTHON} -c
      "import wsd, numpy as np; m = wsd.moments(wsd.robot('planar-2'), 2); \
assert wsd.__file__.startswith('${WORK}/prefix/'), wsd.__file__; \
v = dict(zip(map(tuple, m['exponents']), m['values'])); s = v[(2, 0)] + v[(0, 2)]; print(s); \
assert abs(s - 0.5) < 1e-14")
  # The type stub beside the module, and as the stub-only package mypy finds on PYTHONPATH.
  foreach(stub wsd.pyi wsd-stubs/__init__.pyi)
    if(NOT EXISTS ${WORK}/prefix/${PYTHON_DIR}/${stub})
      message(FATAL_ERROR "install: no ${PYTHON_DIR}/${stub} in the prefix")
    endif()
  endforeach()
  # The worked example of docs/python.md, with the installed module only, against the installed command.
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${WORK}/prefix/${PYTHON_DIR} MPLBACKEND=Agg ${PYTHON}
      ${SOURCE_DIR}/tests/python/check_worked_example.py ${SOURCE_DIR}/docs/python.md ${WORK}/prefix/bin/wsd
      ${WORK}/example)
endif()

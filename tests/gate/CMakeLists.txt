# The regression gate's tests (tools/gate, scripts/bench.sh, scripts/accuracy-gate.sh).
add_test(NAME gate.unit COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -t ${CMAKE_CURRENT_SOURCE_DIR})
# A fresh quick run of the accuracy reference's experiments, gated against results/accuracy.
add_test(NAME gate.accuracy_reference COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/accuracy-gate.sh)
set_tests_properties(gate.accuracy_reference PROPERTIES ENVIRONMENT "WSD_BIN=$<TARGET_FILE:wsd>" TIMEOUT 300)
# Instruction mode end to end: one workload counted twice (builds the portable build-instructions
# the first time; ccache makes later builds cheap).
add_test(NAME gate.instructions_twice COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/instructions_twice.sh)
set_tests_properties(gate.instructions_twice PROPERTIES TIMEOUT 900 RESOURCE_LOCK build-instructions)
# Attribution end to end: the 10 %-more-samples Monte Carlo build against this tree's.
add_test(NAME gate.attribution COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/attribution_monte_carlo.sh)
set_tests_properties(gate.attribution PROPERTIES TIMEOUT 900 RESOURCE_LOCK build-instructions)
# scripts/history.sh record (kill and resume, a commit that does not build) and
# scripts/gate-bisect.sh on a synthetic repository made by the test.
add_test(NAME gate.history_synthetic COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/synthetic_history.py)
set_tests_properties(gate.history_synthetic PROPERTIES TIMEOUT 300)
# The published dashboard in headless Chromium; the screenshot stays in the build tree.
add_test(NAME gate.dashboard_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dashboard_browser.py ${CMAKE_CURRENT_BINARY_DIR}/dashboard.png)
set_tests_properties(gate.dashboard_browser PROPERTIES TIMEOUT 120)
# Every column every kind writes has one role in tools/gate/roles.json (tiny runs of tests/gate/kinds).
add_test(NAME gate.column_roles COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/column_roles.py)
set_tests_properties(gate.column_roles PROPERTIES ENVIRONMENT "WSD_BIN=$<TARGET_FILE:wsd>" TIMEOUT 120)
# Every committed reference's meta.json config_hash is its experiment's committed config's.
add_test(NAME gate.reference_hashes COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference_hashes.py)
set_tests_properties(gate.reference_hashes PROPERTIES ENVIRONMENT "WSD_BIN=$<TARGET_FILE:wsd>" TIMEOUT 120)
# The history's record validator under 5000 seeded mutations of two good records: one-line refusals
# or records that keep the rules, published without an exception or markup of theirs.
add_test(NAME gate.record_fuzz COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/record_fuzz.py)
set_tests_properties(gate.record_fuzz PROPERTIES TIMEOUT 300)

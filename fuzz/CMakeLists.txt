# libFuzzer targets (WSD_BUILD_FUZZ, clang only), one per reader of fuzz_oracle.h, built from
# fuzz_target.cc with WSD_FUZZ_READER = the reader's number. Run them with scripts/fuzz.sh; their
# seed corpora are fuzz/corpus/<target>/, the findings kept as regression inputs
# fuzz/regressions/<target>/ (replayed by ctest: tests/fuzz).
function(wsd_add_fuzz_target name reader library)
  add_executable(wsd_fuzz_${name} fuzz_target.cc)
  target_link_libraries(wsd_fuzz_${name} PRIVATE ${library})
  wsd_target_flags(wsd_fuzz_${name})
  target_link_options(wsd_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(wsd_fuzz_${name} PRIVATE WSD_FUZZ_READER=${reader} WSD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(wsd_fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()
wsd_add_fuzz_target(robot_file 1 wsd_kinematics)
wsd_add_fuzz_target(experiment_config 2 wsd_harness)
wsd_add_fuzz_target(scene 3 wsd_planning)
wsd_add_fuzz_target(mixture_json 4 wsd_gmm)
wsd_add_fuzz_target(urdf 5 wsd_kinematics)
wsd_add_fuzz_target(meta_json 6 wsd_harness)
wsd_add_fuzz_target(density_file 7 wsd_density)

# The native kernels: the vectorised inner loops, compiled for this machine's CPU when WSD_NATIVE
# is on. They include no Eigen (the family does not link it, so an include fails to compile):
# only plain arrays cross into them, and the rest of wsd, like Debian's prebuilt OMPL and Ceres,
# keeps baseline x86-64 code and one Eigen memory layout (docs/architecture.md, "Build").
wsd_add_family(kernels)
target_compile_options(wsd_kernels PRIVATE ${WSD_KERNEL_FLAGS})
# No errno for sqrt (its arguments are never negative: w = √det, HEALPix's √(3(1 − |z|))), so
# these loops take vector square roots.
set_source_files_properties(pose_weights.cc rotation_cells.cc PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# Joint samples round lower + width · u as a product and a sum, bit for bit as the one-generator path.
set_source_files_properties(uniform_lanes.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

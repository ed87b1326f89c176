wsd_add_family(core DEPS Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
# `#pragma omp simd` (vectorisation hints only, no OpenMP runtime) in every family.
target_compile_options(wsd_core PUBLIC -fopenmp-simd)
add_dependencies(wsd_core wsd_git_describe)
target_include_directories(wsd_core PRIVATE ${WSD_GENERATED_DIR})
target_compile_definitions(wsd_core PRIVATE WSD_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           WSD_CXX_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")

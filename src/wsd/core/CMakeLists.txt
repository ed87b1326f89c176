wsd_add_family(core DEPS Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
target_compile_definitions(wsd_core PRIVATE WSD_GIT_COMMIT="${WSD_GIT_COMMIT}"
                           WSD_BUILD_TYPE="${CMAKE_BUILD_TYPE}" WSD_CXX_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")

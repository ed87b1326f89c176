wsd_add_family(gmm DEPS wsd_moments)
# Ceres, NLopt and the JSON library stay behind the family's seam: no gmm header includes them.
target_link_libraries(wsd_gmm PRIVATE Ceres::ceres NLopt::nlopt nlohmann_json::nlohmann_json)

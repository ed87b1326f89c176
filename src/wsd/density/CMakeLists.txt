wsd_add_family(density DEPS wsd_gmm)
# NLopt (the maxent dual's second solver) and the JSON library stay behind the family's seam.
target_link_libraries(wsd_density PRIVATE NLopt::nlopt nlohmann_json::nlohmann_json)

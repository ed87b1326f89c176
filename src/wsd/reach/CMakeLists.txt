wsd_add_family(reach DEPS wsd_density)
#HDF5(the capability map's file) stays behind reach_map_file.cc.
    target_link_libraries(wsd_reach PRIVATE HDF5::HDF5 nlohmann_json::nlohmann_json)

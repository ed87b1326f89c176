wsd_add_family(planning DEPS wsd_kinematics wsd_moments wsd_density)
# OMPL 1.5 has no imported target; it stays behind the family's seam (no planning
# header that another family includes names an OMPL type).
target_include_directories(wsd_planning PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(wsd_planning PRIVATE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)

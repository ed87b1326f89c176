wsd_add_family(moments DEPS wsd_kinematics Boost::headers)
# The CUT rule generator solves its moment equations with Ceres; Ceres stays out of every header.
target_link_libraries(wsd_moments PRIVATE Ceres::ceres)

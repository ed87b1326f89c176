wsd_add_family(moments DEPS wsd_kinematics Boost::headers)

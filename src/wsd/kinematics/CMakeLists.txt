wsd_add_family(kinematics DEPS wsd_core)

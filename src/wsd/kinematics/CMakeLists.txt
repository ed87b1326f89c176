wsd_add_family(kinematics DEPS wsd_core wsd_kernels)
# urdfdom (and its console_bridge) stay behind urdf_robot.cc.
target_link_libraries(wsd_kinematics PRIVATE urdfdom::urdfdom_model)

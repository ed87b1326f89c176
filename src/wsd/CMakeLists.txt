# One library per family, base to top; a family joins the build when its folder has a CMakeLists.txt.
foreach(family kernels core kinematics moments gmm density reach planning dexterity harness cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt)
    add_subdirectory(${family})
  endif()
endforeach()

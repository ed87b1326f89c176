wsd_add_family(harness DEPS wsd_moments nlohmann_json::nlohmann_json)
# The runners of the other families join when those families are in the build.
foreach(family gmm density reach planning dexterity)
  if(TARGET wsd_${family})
    target_link_libraries(wsd_harness PUBLIC wsd_${family})
  endif()
endforeach()

# Every figure script redraws its figures from the committed reference results folder
# (results/<experiment>/reference) into a folder under the build tree, without the wsd binary.
set(figures_out ${CMAKE_CURRENT_BINARY_DIR}/drawn)
function(figure_test name script experiment pngs)
  add_test(NAME figures.${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/draw_figure.py ${figures_out}/${name} ${pngs}
                   ${PROJECT_SOURCE_DIR}/plotting/${script}.py ${PROJECT_SOURCE_DIR}/results/${experiment}/reference
                   ${ARGN})
  set_tests_properties(figures.${name} PROPERTIES LABELS figures TIMEOUT ${WSD_TEST_TIMEOUT})
endfunction()
# Two of its 22 one-robot figures (--robot), to keep the test short.
figure_test(moment_accuracy moment_accuracy moment_accuracy
            moment_accuracy.png,moment_accuracy_ur10e_pm180.png,moment_accuracy_panda.png
            --robot ur10e_pm180 --robot panda)
figure_test(density_accuracy density_accuracy density_accuracy density_accuracy.png)
figure_test(density_fig1 density_fig1 density_accuracy fig1_components.png)
figure_test(density_fig2 density_fig2 density_fig2 fig2_planar.png)
figure_test(pass_density pass_density pass_ur10e pass_density.png)
figure_test(pass_trees pass_trees pass_ur10e pass_trees_1.png 1)
figure_test(pass_tracking pass_tracking pass_ur10e pass_tracking_1.png 1)
figure_test(dexterity_maps dexterity_maps dexterity_maps dexterity_maps.png)
figure_test(dexterity_maps_paths dexterity_maps dexterity_maps dexterity_maps.png
            ${PROJECT_SOURCE_DIR}/results/pass_ur10e/reference 1)
figure_test(dexterity_paths dexterity_paths dexterity_paths dexterity_paths.png)
figure_test(reach_maps reach_maps reach_maps reach_maps.png)
figure_test(planner_benchmark planner_benchmark planner_benchmark planner_cost.png,planner_success.png)
add_test(NAME figures.missing_files
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/missing_files.py ${figures_out}/missing_files
                 ${PROJECT_SOURCE_DIR}/plotting)
set_tests_properties(figures.missing_files PROPERTIES LABELS figures TIMEOUT ${WSD_TEST_TIMEOUT})

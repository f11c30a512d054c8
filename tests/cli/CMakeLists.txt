# The modopt command run by ctest directly or by the scripts beside this file.

# `modopt draw` output is well-formed XML, parsed by Python's XML parser.
function(modopt_draw_xml_test name)
  list(JOIN ARGN " " args)
  add_test(NAME draw_xml_${name}
    COMMAND bash -c "set -o pipefail; '$<TARGET_FILE:modopt>' draw ${args} | '${Python3_EXECUTABLE}' -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.stdin)'")
endfunction()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/draw/markup-name.json
  "{\"name\": \"<a & \\\"b\\\"> 'c' \\u00e9\", \"cells\": [[0, 0], [1, 0], [1, 1]]}")
modopt_draw_xml_test(fig9_1 --form ${PROJECT_SOURCE_DIR}/data/forms/fig9-1.json --subgroups --config 0101010101)
modopt_draw_xml_test(rect_2x5 --form rect:2x5 --config 1111100000)
modopt_draw_xml_test(square_64 --form square:64 --subgroups --cage-px 8)
modopt_draw_xml_test(markup_name --form ${CMAKE_CURRENT_BINARY_DIR}/draw/markup-name.json --subgroups --config 011)
# paper_figures/animate.py on a tiny flight, from the CSV layout of today and the newer one.
add_test(NAME animate_tiny_flight
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tiny_animation.sh ${Python3_EXECUTABLE} $<TARGET_FILE:modopt>
          ${PROJECT_SOURCE_DIR}/paper_figures/animate.py ${CMAKE_CURRENT_BINARY_DIR}/animation)
# A stamped `modopt simulate --out` file with a payload, plotted by paper_figures/flight.py.
add_test(NAME flight_plot_of_simulate_output
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulate_and_plot.sh ${Python3_EXECUTABLE} $<TARGET_FILE:modopt>
          ${PROJECT_SOURCE_DIR}/paper_figures/flight.py ${CMAKE_CURRENT_BINARY_DIR}/flight_plot)
set_tests_properties(flight_plot_of_simulate_output PROPERTIES PASS_REGULAR_EXPRESSION "flight plot ok")

# A signal that ends a run removes its half-written output file.
add_test(NAME signal_removes_temporary_files
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signal_cleanup.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/signals)
set_tests_properties(signal_removes_temporary_files PROPERTIES PASS_REGULAR_EXPRESSION "signal cleanup ok")

# Under ulimit -v every command exits, and threads it cannot start are an error naming the limit
# (not under the sanitizers, whose shadow memory does not fit in any such limit).
if(NOT MODOPT_SANITIZE)
  set(python_module_args)
  if(MODOPT_BUILD_PYTHON)
    set(python_module_args ${Python3_EXECUTABLE} ${PROJECT_BINARY_DIR}/python)
  endif()
  add_test(NAME memory_limit
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/memory_limit.sh $<TARGET_FILE:modopt>
            ${CMAKE_CURRENT_BINARY_DIR}/limits ${python_module_args})
endif()

# Exhaustive search reproduces results files of data/ground_truth/, which the engine wrote before
# it streamed (one process, 2 threads; the script is shared with the MPI tests).
set(stored ${PROJECT_SOURCE_DIR}/data/ground_truth)
foreach(case lissajous/rect-2x5:rect-2x5.txt lissajous/t-10:t-10.txt lissajous/poly-8-s1:random/poly-8-s1.txt
              lissajous/poly-9-s5:random/poly-9-s5.txt lateral-and-yaw/fig9-2:fig9-2.json)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 file)
  list(GET parts 1 form)
  set(task)
  if(file MATCHES "^lateral-and-yaw/")
    set(task --wrenches ${PROJECT_SOURCE_DIR}/data/wrenches/lateral-and-yaw.csv)
  endif()
  string(REPLACE "/" "_" name ${file})
  add_test(NAME search_ground_truth_${name}
    COMMAND bash ${MODOPT_TEST_SUPPORT}/ground_truth.sh $<TARGET_FILE:modopt> none 1 ${stored}/${file}.csv.gz
            ${CMAKE_CURRENT_BINARY_DIR}/ground_truth --form ${PROJECT_SOURCE_DIR}/data/forms/${form} ${task})
endforeach()

# Fast mode finds the optimum of a stored exact design (docs/design.md): the lateral-and-yaw wrench
# set at n = 8 (2725 forms x 256 configurations; n = 9 is stored too, 28 s of exact CPU to write).
add_test(NAME design_ground_truth_lateral_and_yaw_8
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/design_ground_truth.sh $<TARGET_FILE:modopt>
          ${stored}/design/lateral-and-yaw-8.csv.gz ${CMAKE_CURRENT_BINARY_DIR}/design_ground_truth 8
          --wrenches ${PROJECT_SOURCE_DIR}/data/wrenches/lateral-and-yaw.csv)

# The split scheme's SIMD node sweeps and the batched simulator against the scalar sweeps one
# configuration at a time, row for row, on every level this CPU runs: rect-2x5 along lissajous
# (1024 rows), rect-2x7 along its first half second (16384).
# Under the sanitizers (10-20x slower) the two longest row comparisons fly shorter: the memory
# checks need every code path, which a tenth of a second takes; the Release suite compares the rows.
set(modopt_2x7_flight lissajous:0.5)
set(modopt_dock_aware_flight lissajous)
if(MODOPT_SANITIZE)
  set(modopt_2x7_flight lissajous:0.1)
  set(modopt_dock_aware_flight lissajous:0.3)
endif()
add_test(NAME search_simd_levels_rect_2x5
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simd_levels.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/simd/2x5
          --form rect:2x5 --trajectory lissajous)
# The batched simulator under the bound of exhaustive-bound (runs stopped at a bound weaker
# than B_j, rewritten at emission), row for row against one at a time; a bad MODOPT_BATCH refused.
add_test(NAME search_batched_bound_rect_2x5
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batched_rows.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/batched/2x5
          --form rect:2x5 --trajectory lissajous --method exhaustive-bound)
# Dock loads in the batched simulator: a dock limit (823 of 1024 rows dock-overload) and
# dock-aware allocation (its dual active set warm started within a run, never across runs), row
# for row against one configuration at a time.
add_test(NAME search_batched_dock_limit_rect_2x5
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batched_rows.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/batched/docks
          --form rect:2x5 --trajectory lissajous --method exhaustive --dock-limit 0.12)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/batched/dock-aware.json "{\"simulation\": {\"allocation\": {\"dock_utilisation_max\": 0.1}}}")
add_test(NAME search_batched_dock_aware_rect_2x5
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batched_rows.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/batched/dock-aware
          --experiment ${CMAKE_CURRENT_BINARY_DIR}/batched/dock-aware.json --form rect:2x5
          --trajectory ${modopt_dock_aware_flight} --method exhaustive --dock-loads)
# SubGroup hands the batch simulator one configuration at a time (a lone lane sweeps its own
# nodes); its rows against the plain simulator's.
add_test(NAME search_batched_subgroup_rect_3x4
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batched_rows.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/batched/subgroup
          --form rect:3x4 --trajectory lissajous --method subgroup)
add_test(NAME search_simd_levels_rect_2x7
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simd_levels.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/simd/2x7
          --form rect:2x7 --trajectory ${modopt_2x7_flight})

# The README's "Your robot and your task": a waypoint task on a loaded form, --top, and the best
# configuration whose docks hold under --dock-limit (the example's numbers, recomputed).
set(modopt_readme_task --form rect:2x3 --trajectory ${PROJECT_SOURCE_DIR}/data/trajectories/waypoints-box.json
    --payload ${PROJECT_SOURCE_DIR}/data/payloads/gripper-and-camera.json --params crazyflie-modquad
    --method exhaustive --quiet)
add_test(NAME readme_your_task_top COMMAND modopt search ${modopt_readme_task} --top 3 --dock-loads)
set_tests_properties(readme_your_task_top PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1" PASS_REGULAR_EXPRESSION
  "exhaustive +rect:2x3 +001110 +4\\.55615 .*\n2 +010101 +4\\.556198909 .*\n3 +100011 +4\\.556246824")
add_test(NAME readme_your_task_dock_limit COMMAND modopt search ${modopt_readme_task} --dock-limit 0.186)
set_tests_properties(readme_your_task_dock_limit PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
  PASS_REGULAR_EXPRESSION "exhaustive +rect:2x3 +100011 +4\\.55625 ")

# The README's picture of docks coloured by load: the worst dock that `modopt loads` names, and
# every dock at 5x its 1 N utilisation with magnets of 0.2 N.
add_test(NAME readme_dock_picture
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_docks.sh $<TARGET_FILE:modopt> ${PROJECT_SOURCE_DIR}/README.md
          ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/readme-docks)
set_tests_properties(readme_dock_picture PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
  PASS_REGULAR_EXPRESSION "README docks: worst dock 10 at 0.725711")

# Boost.Test suites, one executable per layer area, all run by ctest.
set(MODOPT_TEST_ARGS --color_output=no --log_level=test_suite --report_level=short)

function(modopt_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE modopt_test_support)
  add_test(NAME ${name} COMMAND ${name} ${MODOPT_TEST_ARGS})
endfunction()

add_library(modopt_test_support INTERFACE)
target_link_libraries(modopt_test_support INTERFACE modopt::core Boost::unit_test_framework)
target_compile_definitions(modopt_test_support INTERFACE
  MODOPT_DATA_DIR="${PROJECT_SOURCE_DIR}/data" MODOPT_CLI="$<TARGET_FILE:modopt>"
  MODOPT_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
target_include_directories(modopt_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

modopt_test(test_forms)
modopt_test(test_polyomino)
modopt_test(test_design)
target_link_libraries(test_design PRIVATE modopt::design)
add_dependencies(test_design modopt)
modopt_test(test_piecewise_polynomial)
modopt_test(test_planner_tasks)
modopt_test(test_dock_loads)
add_dependencies(test_dock_loads modopt)
target_link_libraries(test_dock_loads PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_planner_tasks modopt)
modopt_test(test_structure)
modopt_test(test_static_feasibility)
modopt_test(test_subgroups)
modopt_test(test_cli)
modopt_test(test_cli_margins)
add_dependencies(test_cli_margins modopt)
target_link_libraries(test_cli_margins PRIVATE nlohmann_json::nlohmann_json)
modopt_test(test_margins)
target_link_libraries(test_margins PRIVATE modopt::search)
modopt_test(test_cli_failures)
add_dependencies(test_cli_failures modopt)
target_link_libraries(test_cli_failures PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_cli modopt)
modopt_test(test_draw)
add_dependencies(test_draw modopt)

# The figure scripts, the animation and the XML checks run on the interpreter that the top-level
# CMakeLists.txt chose (Debian's, with numpy and matplotlib).
find_package(Python3 COMPONENTS Interpreter REQUIRED)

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
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/animation/tiny_animation.sh ${Python3_EXECUTABLE} $<TARGET_FILE:modopt>
          ${PROJECT_SOURCE_DIR}/paper_figures/animate.py ${CMAKE_CURRENT_BINARY_DIR}/animation)
# A stamped `modopt simulate --out` file with a payload, plotted by paper_figures/flight.py.
add_test(NAME flight_plot_of_simulate_output
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/flight_plot/simulate_and_plot.sh ${Python3_EXECUTABLE} $<TARGET_FILE:modopt>
          ${PROJECT_SOURCE_DIR}/paper_figures/flight.py ${CMAKE_CURRENT_BINARY_DIR}/flight_plot)
set_tests_properties(flight_plot_of_simulate_output PROPERTIES PASS_REGULAR_EXPRESSION "flight plot ok")
modopt_test(test_allocation)
target_link_libraries(test_allocation PRIVATE modopt::allocation Threads::Threads)
modopt_test(test_dual_active_set)
target_link_libraries(test_dual_active_set PRIVATE modopt::allocation)
modopt_test(test_dock_allocation)
target_link_libraries(test_dock_allocation PRIVATE modopt::allocation)
modopt_test(test_simulation)
target_link_libraries(test_simulation PRIVATE modopt::simulation)
modopt_test(test_simulation_internals)
target_link_libraries(test_simulation_internals PRIVATE modopt::simulation)
target_include_directories(test_simulation_internals PRIVATE ${PROJECT_SOURCE_DIR}/simulation/src)
modopt_test(test_search)
modopt_test(test_payload)
target_link_libraries(test_payload PRIVATE modopt::search)
modopt_test(test_failure_summary)
target_link_libraries(test_failure_summary PRIVATE modopt::search)
target_link_libraries(test_search PRIVATE modopt::search)
modopt_test(test_regression)
target_link_libraries(test_regression PRIVATE modopt::search nlohmann_json::nlohmann_json)
add_dependencies(test_search modopt)
modopt_test(test_parsers)
target_link_libraries(test_parsers PRIVATE modopt::search)
add_dependencies(test_parsers modopt)

# Under ulimit -v every command exits, and threads it cannot start are an error naming the limit
# (not under the sanitizers, whose shadow memory does not fit in any such limit).
if(NOT MODOPT_SANITIZE)
  set(python_module_args)
  if(MODOPT_BUILD_PYTHON)
    set(python_module_args ${Python3_EXECUTABLE} ${PROJECT_BINARY_DIR}/python)
  endif()
  add_test(NAME memory_limit
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/limits/memory_limit.sh $<TARGET_FILE:modopt>
            ${CMAKE_CURRENT_BINARY_DIR}/limits ${python_module_args})
endif()

# Exhaustive search reproduces results files of data/ground_truth/, which the engine wrote before
# it streamed (one process, 2 threads; the script lives with the MPI tests, which use it too).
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
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/ground_truth.sh $<TARGET_FILE:modopt> none 1 ${stored}/${file}.csv.gz
            ${CMAKE_CURRENT_BINARY_DIR}/ground_truth --form ${PROJECT_SOURCE_DIR}/data/forms/${form} ${task})
endforeach()

# The split scheme's SIMD node sweeps and the batched simulator against the scalar sweeps one
# configuration at a time, row for row, on every level this CPU runs: rect-2x5 along lissajous
# (1024 rows), rect-2x7 along its first half second (16384).
add_test(NAME search_simd_levels_rect_2x5
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simd_levels.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/simd/2x5
          --form rect:2x5 --trajectory lissajous)
# The batched simulator under the bound of exhaustive-bound (runs stopped at a bound weaker
# than B_j, rewritten at emission), row for row against one at a time; a bad MODOPT_BATCH refused.
add_test(NAME search_batched_bound_rect_2x5
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batched_rows.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/batched/2x5
          --form rect:2x5 --trajectory lissajous --method exhaustive-bound)
add_test(NAME search_simd_levels_rect_2x7
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simd_levels.sh $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/simd/2x7
          --form rect:2x7 --trajectory lissajous:0.5)

# Distributed search (MPI): ranks against one process and against the stored ground truth, a
# killed job resumed on another rank count, setup errors, and the link order that keeps MUMPS'
# do-nothing MPI_Init out of the way. Short runs (n ≤ 11, lissajous:1–2 or the wrench set).
if(MODOPT_MPI)
  set(mpi ${CMAKE_CURRENT_SOURCE_DIR}/mpi)
  set(mpi_work ${CMAKE_CURRENT_BINARY_DIR}/mpi)
  set(forms ${PROJECT_SOURCE_DIR}/data/forms)
  set(run_mpi bash ${mpi}/identity.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE})
  add_test(NAME mpi_link_order COMMAND bash ${mpi}/link_order.sh $<TARGET_FILE:modopt>)
  add_test(NAME mpi_identity_2_ranks
    COMMAND ${run_mpi} 2 ${mpi_work}/two --form ${forms}/fig9-1.json --trajectory lissajous:1)
  add_test(NAME mpi_identity_3_ranks
    COMMAND ${run_mpi} 3 ${mpi_work}/three --form ${forms}/t-10.txt --wrenches ${PROJECT_SOURCE_DIR}/data/wrenches/lateral-and-yaw.csv)
  add_test(NAME mpi_ground_truth_3_ranks
    COMMAND bash ${mpi}/ground_truth.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE} 3
            ${PROJECT_SOURCE_DIR}/data/ground_truth/lissajous/t-10.csv.gz ${mpi_work}/stored --form ${forms}/t-10.txt)
  add_test(NAME mpi_kill_and_resume
    COMMAND bash ${mpi}/kill_and_resume.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/data
            ${mpi_work}/kill)
  add_test(NAME mpi_setup_errors
    COMMAND bash ${mpi}/setup_errors.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/data
            ${mpi_work}/setup)
  # Root may run Open MPI only when asked; the tests take both cores, so one at a time.
  set_tests_properties(mpi_identity_2_ranks mpi_identity_3_ranks mpi_ground_truth_3_ranks mpi_kill_and_resume
    mpi_setup_errors PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    RESOURCE_LOCK mpi_ranks TIMEOUT 300)  # a protocol deadlock fails instead of hanging ctest
endif()

# The installed package works for another CMake project (not under sanitizers: the consumer
# is built without them).
if(NOT MODOPT_SANITIZE)
  add_test(NAME install_consumer
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer)
  set_tests_properties(install_consumer PROPERTIES PASS_REGULAR_EXPRESSION "subgroups 3")
endif()

# Every study in tiny mode: documented CSV columns, then its figure script (docs/benchmarks.md).
if(MODOPT_BUILD_BENCHMARKS)
  set(suites ${PROJECT_SOURCE_DIR}/data/suites)
  set(figures ${PROJECT_SOURCE_DIR}/paper_figures)
  function(modopt_study_test name study suite script header)
    add_test(NAME study_${name}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/studies/tiny_study.sh ${Python3_EXECUTABLE} $<TARGET_FILE:${study}> ${suites}/${suite}.json
              ${CMAKE_CURRENT_BINARY_DIR}/studies ${name} ${figures}/${script}.py "${header}")
    set_tests_properties(study_${name} PROPERTIES FIXTURES_SETUP study_csv)
  endfunction()
  modopt_study_test(fig3 study_fig3 study_fig3 fig3
    "instance,n,cells,config,rank,singular,sigma1,sigma2,sigma3,sigma4,sigma5,sigma6,condition_number,rank_tol,lost_wrenches")
  modopt_study_test(fig8 study_fig8 study_fig8 fig8
    "family,instance,n,method,configurations_to_check,log2_to_check,configurations_simulated,pruned_singular,pruned_bound,best_config,wall_s")
  modopt_study_test(fig9 study_fig9 study_fig9 fig9
    "instance,n,trajectory,method,best_config,final_effort_n_s,configurations_simulated,search_wall_s,t_s,effort_n_s")
  foreach(fig fig10 fig11)
    modopt_study_test(${fig} study_flight ${fig} flight
      "instance,n,trajectory,method,search_trajectory,config,outcome,rms_position_error_m,max_attitude_error_deg,t_s,ref_x_m,ref_y_m,ref_z_m,x_m,y_m,z_m,attitude_error_deg,effort_n_s")
  endforeach()
  modopt_study_test(allocation bench_allocation bench_allocation perf_allocation
    "instance,n,config,backend,dock_limit,repeat,solves,active_share,dock_bound_share,infeasible,failed,median_us,p99_us,mean_us,mean_iterations,max_diff_vs_ipopt,max_dock_utilisation")
  modopt_study_test(simulation bench_simulation bench_simulation perf_simulation
    "run,instance,n,config,trajectory,integrator,allocator,repeat,outcome,sim_time_s,wall_s,wall_per_sim_s,allocation_share,integrator_share,control_steps,rhs_evals,jacobian_evals,effort_n_s,rms_position_error_m,max_position_error_m,max_attitude_error_deg,saturated_rotor_updates")
  modopt_study_test(search bench_search bench_search perf_search
    "run,instance,n,trajectory,method,threads,repeat,best_config,best_effort_n_s,optimum_effort_n_s,gap_percent,configurations_total,configurations_simulated,pruned_singular,pruned_bound,control_steps,wall_s")

  modopt_study_test(guided bench_guided bench_guided guided
    "run,instance,n,task,method,found,best_config,best_effort_n_s,optimum_config,optimum_effort_n_s,gap_percent,configurations_simulated,control_steps,wall_s")

  # Fig. 3's arrows are modopt draw's, module by module (the CSV of study_fig3).
  add_test(NAME study_fig3_glyphs COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/studies/check_figure_glyphs.py
           $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/studies/fig3.csv ${PROJECT_SOURCE_DIR}/data/forms/corner-3.json)
  set_tests_properties(study_fig3_glyphs PROPERTIES FIXTURES_REQUIRED study_csv ENVIRONMENT "PYTHONPATH=${figures}"
                       PASS_REGULAR_EXPRESSION "fig3 glyphs: 8 configurations")
  modopt_study_test(design bench_design bench_design design
    "task,n,mode,forms_candidate,forms_screened,forms_searched,stop_reason,configurations_simulated,best_form_index,best_cells,best_bits,best_rank,best_effort_n_s,effort_per_module_n_s,exact_effort_n_s,gap_percent,rectangle,rectangle_effort_n_s,rectangle_excess_percent,screen_wall_s,wall_s,cpu_s")

  # bench_scaling runs modopt alone and under mpiexec.
  if(MODOPT_MPI)
    add_test(NAME study_scaling COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/studies/scaling_study.sh
             $<TARGET_FILE:bench_scaling> ${CMAKE_CURRENT_BINARY_DIR}/studies)
    set_tests_properties(study_scaling PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
      RESOURCE_LOCK mpi_ranks)
  endif()

  # The README tables come from the same CSVs.
  add_test(NAME study_tables COMMAND ${Python3_EXECUTABLE} ${figures}/tables.py ${CMAKE_CURRENT_BINARY_DIR}/studies)
  set_tests_properties(study_tables PROPERTIES FIXTURES_REQUIRED study_csv PASS_REGULAR_EXPRESSION "### Search")

  # Bad suites are refused with a message naming the file and the problem.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/studies-bad/malformed.json "{\"study\": \"bench_search\", \"full\": {")
  add_test(NAME study_refuses_malformed_suite
    COMMAND bench_search --suite ${CMAKE_CURRENT_BINARY_DIR}/studies-bad/malformed.json --out ${CMAKE_CURRENT_BINARY_DIR}/studies-bad/x.csv)
  set_tests_properties(study_refuses_malformed_suite PROPERTIES WILL_FAIL ON)
  add_test(NAME study_malformed_suite_message
    COMMAND bench_search --suite ${CMAKE_CURRENT_BINARY_DIR}/studies-bad/malformed.json --out ${CMAKE_CURRENT_BINARY_DIR}/studies-bad/x.csv)
  set_tests_properties(study_malformed_suite_message PROPERTIES PASS_REGULAR_EXPRESSION "malformed.json: malformed JSON")
  add_test(NAME study_refuses_other_study_suite COMMAND bench_search --suite ${suites}/study_fig3.json --out ${CMAKE_CURRENT_BINARY_DIR}/studies-bad/y.csv)
  set_tests_properties(study_refuses_other_study_suite PROPERTIES
    PASS_REGULAR_EXPRESSION "drives the study 'study_fig3', not 'bench_search'")
endif()

# import modopt: the pytest suite of python/tests against the module in the build tree.
if(MODOPT_BUILD_PYTHON)
  add_test(NAME python_module
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MODOPT_CLI=$<TARGET_FILE:modopt>;MODOPT_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
  add_test(NAME python_readme_example
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme/python_example.sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/README.md
            ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/readme-python)
  set_tests_properties(python_readme_example PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  # The README's five-minute tour (command line, then modopt.plot) runs verbatim.
  add_test(NAME readme_tour
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme/tour.sh ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/readme-tour)
  set_tests_properties(readme_tour PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1" PASS_REGULAR_EXPRESSION "README tour: ok")
  add_test(NAME python_quickstart
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/quickstart.py
            --out ${CMAKE_CURRENT_BINARY_DIR}/python-quickstart.png)
  set_tests_properties(python_quickstart PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
                       PASS_REGULAR_EXPRESSION "SubGroup is \\+0\\.105 % from the optimum")
endif()

# `pip install .` into a fresh venv (pyproject.toml, setup.py): import, search, uninstall. Two
# build jobs; ccache, when present, reuses the main build's objects.
if(MODOPT_BUILD_PYTHON)
  add_test(NAME python_pip_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pip/pip_install.sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/pip-install)
  set_tests_properties(python_pip_install PROPERTIES ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2"
                       PASS_REGULAR_EXPRESSION "pip install: ok" TIMEOUT 2400)
endif()

# The notebooks of examples/notebooks run headless (nbclient, ipykernel) so that they cannot rot.
if(MODOPT_BUILD_PYTHON)
  add_test(NAME notebook_tour
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/notebooks/run_notebook.py
            ${PROJECT_SOURCE_DIR}/examples/notebooks/tour.ipynb ${CMAKE_CURRENT_BINARY_DIR}/notebooks 2)
  set_tests_properties(notebook_tour PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYDEVD_DISABLE_FILE_VALIDATION=1"
    PASS_REGULAR_EXPRESSION "notebook ran: tour.ipynb")
endif()

# scripts/setup.sh --minimal: a subset of the default list that holds what the build requires.
add_test(NAME setup_minimal_list COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/setup/check_lists.py ${PROJECT_SOURCE_DIR})
set_tests_properties(setup_minimal_list PROPERTIES PASS_REGULAR_EXPRESSION "setup lists: ok")

# Guided search against exhaustive, and the stored ground truth (read by the study library).
if(MODOPT_BUILD_BENCHMARKS)
  modopt_test(test_guided)
  target_link_libraries(test_guided PRIVATE modopt_study)
  add_dependencies(test_guided modopt)
endif()

# Every field of every options struct in the stamp, the readers, the checks and the docs.
modopt_test(test_fields)
target_link_libraries(test_fields PRIVATE modopt::experiment)
add_dependencies(test_fields modopt)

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

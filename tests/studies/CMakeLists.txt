# Every study in tiny mode: documented CSV columns, then its figure script (docs/benchmarks.md).
set(suites ${PROJECT_SOURCE_DIR}/data/suites)
set(figures ${PROJECT_SOURCE_DIR}/paper_figures)
# A study's default suite (its name; study_flight's is fig10) runs without --suite, so that each default exists.
function(modopt_study_test name study suite script header)
  set(suite_arg ${suites}/${suite}.json)
  if(suite STREQUAL study OR (study STREQUAL "study_flight" AND suite STREQUAL "fig10"))
    set(suite_arg default=${suite_arg})
  endif()
  add_test(NAME study_${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tiny_study.sh ${Python3_EXECUTABLE} $<TARGET_FILE:${study}> ${suite_arg}
            ${CMAKE_CURRENT_BINARY_DIR} ${name} ${figures}/${script}.py "${header}")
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
add_test(NAME study_fig3_glyphs COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_figure_glyphs.py
         $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/fig3.csv ${PROJECT_SOURCE_DIR}/data/forms/corner-3.json)
set_tests_properties(study_fig3_glyphs PROPERTIES FIXTURES_REQUIRED study_csv ENVIRONMENT "PYTHONPATH=${figures}"
                     PASS_REGULAR_EXPRESSION "fig3 glyphs: 8 configurations")
modopt_study_test(design bench_design bench_design design
  "task,n,mode,forms_candidate,forms_screened,forms_probed,local_moves,forms_searched,stop_reason,configurations_simulated,best_form_index,best_cells,best_bits,best_rank,best_effort_n_s,effort_per_module_n_s,exact_effort_n_s,gap_percent,rectangle,rectangle_effort_n_s,rectangle_excess_percent,screen_wall_s,wall_s,cpu_s")
modopt_study_test(docks study_docks study_docks docks
  "kind,trajectory,instance,n,method,allocation,magnet_pull_n,dock_limit,limit_fraction,best_config,effort_n_s,excess_percent,peak_dock_utilisation,configurations_simulated,configurations_completed,holding_share,wall_s")
# Every row of the dock study against modopt search itself (the rows of an exhaustive search,
# --dock-limit, --magnet-pull-n, dock-aware allocation from an experiment file).
add_test(NAME study_docks_rows COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docks_study.py
         $<TARGET_FILE:modopt> ${CMAKE_CURRENT_BINARY_DIR}/docks.csv ${CMAKE_CURRENT_BINARY_DIR}/docks-check)
set_tests_properties(study_docks_rows PROPERTIES FIXTURES_REQUIRED study_csv ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
                     PASS_REGULAR_EXPRESSION "docks study: [0-9]+ results agree with modopt search")

# bench_scaling runs modopt alone and under mpiexec.
if(MODOPT_MPI)
  add_test(NAME study_scaling COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scaling_study.sh
           $<TARGET_FILE:bench_scaling> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(study_scaling PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    RESOURCE_LOCK mpi_ranks)
endif()

# SIGINT and SIGTERM to bench_scaling end its search too (no MPI needed: one 1x1 layout).
add_test(NAME study_scaling_interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scaling_interrupt.sh
         $<TARGET_FILE:bench_scaling> ${CMAKE_CURRENT_BINARY_DIR}/scaling-interrupt)
set_tests_properties(study_scaling_interrupt PROPERTIES PASS_REGULAR_EXPRESSION "scaling interrupt: SIGINT and SIGTERM")

# Existing CSVs, the suite file, unknown keys and exit codes (benchmarks/study/app.hpp).
add_test(NAME study_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study_outputs.sh $<TARGET_FILE:study_fig3>
         $<TARGET_FILE:bench_guided> ${CMAKE_CURRENT_BINARY_DIR}/outputs)
set_tests_properties(study_outputs PROPERTIES PASS_REGULAR_EXPRESSION "study outputs: existing CSV kept")
# bench_allocation: each form's wrench sequence its own; nothing compared is an empty cell.
add_test(NAME study_allocation_streams COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_allocation_streams.py
         $<TARGET_FILE:bench_allocation> ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/allocation-streams)
set_tests_properties(study_allocation_streams PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
                     PASS_REGULAR_EXPRESSION "allocation streams: [0-9]+ rows of rect:2x5 equal")
# bench_search: the gap on every row whatever the order of the methods.
add_test(NAME study_search_gap_order COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/search_gap_order.sh
         $<TARGET_FILE:bench_search> ${CMAKE_CURRENT_BINARY_DIR}/search-order)
set_tests_properties(study_search_gap_order PROPERTIES PASS_REGULAR_EXPRESSION "search gap order: .*with optimum and gap")
# bench_guided's Spearman from its own point rows.
add_test(NAME study_guided_spearman COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_guided_spearman.py
         ${CMAKE_CURRENT_BINARY_DIR}/guided_surrogate.csv)
set_tests_properties(study_guided_spearman PROPERTIES FIXTURES_REQUIRED study_csv
                     PASS_REGULAR_EXPRESSION "guided spearman: [1-9][0-9]* summaries recomputed")
# guided.py's scatter: one form and one task a panel, in that task's unit.
add_test(NAME study_guided_scatter COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_guided_scatter.py
         ${CMAKE_CURRENT_BINARY_DIR}/guided.csv)
set_tests_properties(study_guided_scatter PROPERTIES FIXTURES_REQUIRED study_csv ENVIRONMENT "PYTHONPATH=${figures}"
                     PASS_REGULAR_EXPRESSION "guided scatter: 2 panels")
# fig9.py's inset against exhaustive-bound's optimum too (quick mode runs no exhaustive).
add_test(NAME study_fig9_inset COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_fig9_inset.py
         ${CMAKE_CURRENT_BINARY_DIR}/fig9.csv)
set_tests_properties(study_fig9_inset PROPERTIES FIXTURES_REQUIRED study_csv ENVIRONMENT "PYTHONPATH=${figures}"
                     PASS_REGULAR_EXPRESSION "fig9 inset: [1-9]")
# The figure scripts on data they cannot draw: one line and exit 1, no traceback.
add_test(NAME study_figure_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/figure_errors.sh ${Python3_EXECUTABLE}
         ${figures} ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/figure-errors)
set_tests_properties(study_figure_errors PROPERTIES FIXTURES_REQUIRED study_csv
                     PASS_REGULAR_EXPRESSION "figure errors: [0-9]+ cases")

# The README tables come from the same CSVs.
add_test(NAME study_tables COMMAND ${Python3_EXECUTABLE} ${figures}/tables.py ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(study_tables PROPERTIES FIXTURES_REQUIRED study_csv PASS_REGULAR_EXPRESSION "### Search")

# Bad suites are refused with a message naming the file and the problem.
set(bad ${CMAKE_CURRENT_BINARY_DIR}/bad-suites)
file(WRITE ${bad}/malformed.json "{\"study\": \"bench_search\", \"full\": {")
add_test(NAME study_refuses_malformed_suite COMMAND bench_search --suite ${bad}/malformed.json --out ${bad}/x.csv --overwrite)
set_tests_properties(study_refuses_malformed_suite PROPERTIES WILL_FAIL ON)
add_test(NAME study_malformed_suite_message COMMAND bench_search --suite ${bad}/malformed.json --out ${bad}/x.csv --overwrite)
set_tests_properties(study_malformed_suite_message PROPERTIES PASS_REGULAR_EXPRESSION "malformed.json: malformed JSON")
add_test(NAME study_refuses_other_study_suite COMMAND bench_search --suite ${suites}/study_fig3.json --out ${bad}/y.csv --overwrite)
set_tests_properties(study_refuses_other_study_suite PROPERTIES
  PASS_REGULAR_EXPRESSION "drives the study 'study_fig3', not 'bench_search'")
# bench_design with chosen rows (no local mode) keeps each row's designs file, whose best is the row's.
add_test(NAME study_design_rows COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_design_rows.py
         $<TARGET_FILE:bench_design> ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/design_rows)
# The lissajous rows must fly (2 of 4), or every row could pass by having no best design.
set_tests_properties(study_design_rows PROPERTIES PASS_REGULAR_EXPRESSION "design rows: 4 rows, .*\\(2 flew\\)")

# Distributed search (MPI): ranks against one process and against the stored ground truth,
# batched ranks against one configuration at a time, a killed job resumed on another rank count,
# setup errors, and the link order that keeps MUMPS' do-nothing MPI_Init out of the way. Short
# runs (n ≤ 11; lissajous:1–2, the wrench set, or rect:2x5's 1024 along all of lissajous).
set(mpi ${CMAKE_CURRENT_SOURCE_DIR})
set(mpi_work ${CMAKE_CURRENT_BINARY_DIR})
set(forms ${PROJECT_SOURCE_DIR}/data/forms)
set(run_mpi bash ${mpi}/identity.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE})
add_test(NAME mpi_link_order COMMAND bash ${mpi}/link_order.sh $<TARGET_FILE:modopt>)
add_test(NAME mpi_identity_2_ranks
  COMMAND ${run_mpi} 2 ${mpi_work}/two --form ${forms}/fig9-1.json --trajectory lissajous:1)
add_test(NAME mpi_identity_3_ranks
  COMMAND ${run_mpi} 3 ${mpi_work}/three --form ${forms}/t-10.txt --wrenches ${PROJECT_SOURCE_DIR}/data/wrenches/lateral-and-yaw.csv)
add_test(NAME mpi_ground_truth_3_ranks
  COMMAND bash ${MODOPT_TEST_SUPPORT}/ground_truth.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE} 3
          ${PROJECT_SOURCE_DIR}/data/ground_truth/lissajous/t-10.csv.gz ${mpi_work}/stored --form ${forms}/t-10.txt)
add_test(NAME mpi_kill_and_resume
  COMMAND bash ${mpi}/kill_and_resume.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/data
          ${mpi_work}/kill)
add_test(NAME mpi_setup_errors
  COMMAND bash ${mpi}/setup_errors.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}/data
          ${mpi_work}/setup)
# Exhaustive search's lockstep batches on the ranks: rows identical to one process batched and to
# one configuration at a time (MODOPT_BATCH=off), under exhaustive-bound's bounds and a dock limit.
add_test(NAME mpi_batched_rect_2x5
  COMMAND bash ${mpi}/batched_rows.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE} ${mpi_work}/batched
          "exhaustive exhaustive-bound" "2 3 off" --form rect:2x5 --trajectory lissajous)
add_test(NAME mpi_batched_dock_limit_rect_2x5
  COMMAND bash ${mpi}/batched_rows.sh $<TARGET_FILE:modopt> ${MPIEXEC_EXECUTABLE} ${mpi_work}/batched-docks
          exhaustive 3 --form rect:2x5 --trajectory lissajous --dock-limit 0.12)
# Root may run Open MPI only when asked; the tests take both cores, so one at a time.
set_tests_properties(mpi_identity_2_ranks mpi_identity_3_ranks mpi_ground_truth_3_ranks mpi_kill_and_resume
  mpi_setup_errors mpi_batched_rect_2x5 mpi_batched_dock_limit_rect_2x5 PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  RESOURCE_LOCK mpi_ranks TIMEOUT 300)  # a protocol deadlock fails instead of hanging ctest

# The bad-input table of the command line (docs/robustness.md): python3, standard library only.
# Wired by the top level with add_subdirectory(tests/cli) after enable_testing().
add_test(NAME cli_bad_inputs
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.py
                 $<TARGET_FILE:ewhflex> ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(cli_bad_inputs PROPERTIES TIMEOUT 600 LABELS cli)

# --arch reference and every available SIMD kernel write byte-identical CSVs.
add_test(NAME cli_arch_identical
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/arch_identical.sh $<TARGET_FILE:ewhflex>)
set_tests_properties(cli_arch_identical PROPERTIES TIMEOUT 600 LABELS cli)

# The paper case's CSV bytes are pinned (paper_case.sha256), and a small products run's
# (products_case.sha256).
add_test(NAME cli_paper_bytes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper_bytes.sh $<TARGET_FILE:ewhflex>)
set_tests_properties(cli_paper_bytes PROPERTIES TIMEOUT 900 LABELS cli)

# `cmake --install` gives a program that runs without the source and build trees.
add_test(NAME cli_installed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_installed PROPERTIES TIMEOUT 300 LABELS cli)

# The plotter waits during the simulation and draws after it; its failures fail the run.
add_test(NAME cli_figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/figures.sh $<TARGET_FILE:ewhflex>)
set_tests_properties(cli_figures PROPERTIES TIMEOUT 300 LABELS cli)

# SIGTERM, SIGINT and SIGHUP during a run or a sweep leave no lock or staging folder.
add_test(NAME cli_signals COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signals.sh $<TARGET_FILE:ewhflex>)
set_tests_properties(cli_signals PROPERTIES TIMEOUT 300 LABELS cli)

# Under ulimit -v the memory check refuses, before simulating, what cannot fit.
add_test(NAME cli_memory_limits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/memory_limits.sh $<TARGET_FILE:ewhflex>)
set_tests_properties(cli_memory_limits PROPERTIES TIMEOUT 300 LABELS cli)

# Under mpirun, any rank count writes the standalone run's bytes (docs/scale-out.md).
if(EWHFLEX_WITH_MPI)
  add_test(NAME cli_mpi_identical
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_identical.sh $<TARGET_FILE:ewhflex>
                   ${MPIEXEC_EXECUTABLE})
  set_tests_properties(cli_mpi_identical PROPERTIES TIMEOUT 900 LABELS "cli;mpi")
  # Sweeps over ranks: the standalone bytes for K = 1..3, and resume after a rank is killed.
  add_test(NAME cli_mpi_sweep
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep.sh $<TARGET_FILE:ewhflex>
                   ${MPIEXEC_EXECUTABLE})
  set_tests_properties(cli_mpi_sweep PROPERTIES TIMEOUT 600 LABELS "cli;mpi")
  # Bad input under mpirun: one message, every rank exits 2, no MPI_Abort.
  add_test(NAME cli_mpi_errors
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_errors.sh $<TARGET_FILE:ewhflex>
                   ${MPIEXEC_EXECUTABLE})
  set_tests_properties(cli_mpi_errors PROPERTIES TIMEOUT 300 LABELS "cli;mpi")
  # With cold episodes everywhere: every reduced count non-zero, every output compared.
  add_test(NAME cli_mpi_reduced
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_reduced.sh $<TARGET_FILE:ewhflex>
                   ${MPIEXEC_EXECUTABLE})
  set_tests_properties(cli_mpi_reduced PROPERTIES TIMEOUT 600 LABELS "cli;mpi")
endif()

# A tiny dispatch scenario with a product: dispatch.csv, dispatch_minutes.csv and products.csv
# in their documented order, the firm bid held and inside its interval (docs/model.md §20-§21).
add_test(NAME cli_dispatch_small
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/dispatch_small.py $<TARGET_FILE:ewhflex>
                 ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(cli_dispatch_small PROPERTIES TIMEOUT 600 LABELS cli)

# `ewhflex battery`: the VBAT year of hand-made and real run folders, and what it refuses
# (docs/battery.md).
add_test(NAME cli_battery_export
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/battery_export.py $<TARGET_FILE:ewhflex>
                 ${PROJECT_SOURCE_DIR}/data)
set_tests_properties(cli_battery_export PROPERTIES TIMEOUT 120 LABELS cli)

# engine/'s layers: HACKING.md's table, engine/CMakeLists.txt and every include agree.
add_test(NAME layers COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers.py
                             ${PROJECT_SOURCE_DIR})
set_tests_properties(layers PROPERTIES TIMEOUT 60 LABELS cli)

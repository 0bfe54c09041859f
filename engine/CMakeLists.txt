# Orchestration, data loading and outputs; baseline flags only.
add_library(ewhflex_engine STATIC
  activation.cpp
  area_months.cpp
  area_profiles.cpp
  battery.cpp
  battery_export.cpp
  battery_identification.cpp
  battery_readback.cpp
  battery_tables.cpp
  battery_tally.cpp
  condition_tally.cpp
  block_inputs.cpp
  $<IF:$<BOOL:${EWHFLEX_WITH_MPI}>,cluster_mpi.cpp,cluster_single.cpp>
  condition_list.cpp
  condition_tallies.cpp
  csv_table.cpp
  data_location.cpp
  dispatch_pass.cpp
  dispatch_run.cpp
  dispatch_spec.cpp
  dispatch_tables.cpp
  file_access.cpp
  draw_model.cpp
  event_block.cpp
  event_results.cpp
  event_tables.cpp
  flexibility.cpp
  input_error.cpp
  inputs.cpp
  interval.cpp
  model_run.cpp
  memory_estimate.cpp
  output_guard.cpp
  output_tables.cpp
  product_results.cpp
  products.cpp
  output_dir.cpp
  rank_tallies.cpp
  result_tables.cpp
  run_files.cpp
  run_simulations.cpp
  scenario.cpp
  scenario_override.cpp
  scenario_params.cpp
  set_points.cpp
  sha256.cpp
  simulation.cpp
  simulation_cache.cpp
  subaggregate_types.cpp
  run_errors.cpp
  suggest.cpp
  toml_nesting.cpp
  sweep.cpp
  sweep_schedule.cpp
  t0min.cpp
  type_fleet.cpp
  type_simulation.cpp
  work_split.cpp)
target_include_directories(ewhflex_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ewhflex_engine
  PUBLIC ewhflex_flags ewhflex_kernels Eigen3::Eigen TBB::tbb Random123 xsimd
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt Boost::headers)
if(EWHFLEX_WITH_MPI)
  target_link_libraries(ewhflex_engine PRIVATE MPI::MPI_CXX)
endif()
# The installed layout, relative to the executable's folder (the top-level CMakeLists.txt).
set_source_files_properties(data_location.cpp PROPERTIES COMPILE_DEFINITIONS
  "EWHFLEX_INSTALL_DATA_REL=\"${EWHFLEX_INSTALL_DATA_REL}\";EWHFLEX_INSTALL_LIBEXEC_REL=\"${EWHFLEX_INSTALL_LIBEXEC_REL}\"")

# The engine: one static library per folder, each linking only the folders below it, so an
# include that runs back up the layers is a compile error (HACKING.md, "Layers"; the test
# `layers` checks this file, the folders' includes and that picture against each other).
# ewhflex_engine is all of them, what the program, the Python module, tests and benchmarks link.
set(EWHFLEX_ENGINE_PRIVATE
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt Boost::headers)

# ewhflex_layer(NAME USES <folders below, or kernels> SOURCES <files in the folder>)
function(ewhflex_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 L "" "" "USES;SOURCES")
  list(TRANSFORM L_SOURCES PREPEND ${name}/)
  list(TRANSFORM L_USES PREPEND ewhflex_)
  add_library(ewhflex_${name} STATIC ${L_SOURCES})
  target_include_directories(ewhflex_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  target_link_libraries(ewhflex_${name}
    PUBLIC ewhflex_flags Eigen3::Eigen TBB::tbb Random123 xsimd ${L_USES}
    PRIVATE ${EWHFLEX_ENGINE_PRIVATE})
endfunction()

ewhflex_layer(base
  SOURCES csv_table.cpp data_location.cpp file_access.cpp input_error.cpp
    interval.cpp sha256.cpp suggest.cpp toml_nesting.cpp)
ewhflex_layer(cluster
  SOURCES cluster_$<IF:$<BOOL:${EWHFLEX_WITH_MPI}>,mpi,single>.cpp)
ewhflex_layer(scenario USES base
  SOURCES activation.cpp scenario.cpp scenario_override.cpp scenario_params.cpp
    scenario_tables.cpp)
ewhflex_layer(random USES scenario kernels
  SOURCES block_inputs.cpp draw_model.cpp)
ewhflex_layer(inputs USES random
  SOURCES inputs.cpp products.cpp)
ewhflex_layer(tallies USES cluster scenario kernels
  SOURCES battery_tally.cpp condition_tallies.cpp condition_tally.cpp rank_tallies.cpp)
ewhflex_layer(simulate USES random tallies kernels
  SOURCES event_block.cpp simulation.cpp type_fleet.cpp work_split.cpp)
ewhflex_layer(model USES cluster inputs simulate kernels
  SOURCES condition_list.cpp memory_estimate.cpp run_errors.cpp run_simulations.cpp
    set_points.cpp simulation_cache.cpp subaggregate_types.cpp t0min.cpp
    type_simulation.cpp)
ewhflex_layer(aggregate USES model
  SOURCES area_months.cpp area_profiles.cpp battery.cpp battery_identification.cpp
    event_results.cpp flexibility.cpp)
ewhflex_layer(dispatch USES aggregate
  SOURCES bid_search.cpp dispatch_assignment.cpp dispatch_codec.cpp dispatch_pass.cpp dispatch_run.cpp
    dispatch_spec.cpp product_results.cpp window_flows.cpp)
ewhflex_layer(run USES dispatch
  SOURCES model_run.cpp)
ewhflex_layer(output USES run
  SOURCES battery_export.cpp battery_readback.cpp battery_tables.cpp dispatch_tables.cpp
    event_tables.cpp output_dir.cpp output_guard.cpp output_tables.cpp
    result_tables.cpp run_files.cpp)
ewhflex_layer(sweep USES output
  SOURCES sweep.cpp sweep_schedule.cpp)
if(EWHFLEX_WITH_MPI)
  target_link_libraries(ewhflex_cluster PRIVATE MPI::MPI_CXX)
endif()
# The installed layout, relative to the executable's folder (the top-level CMakeLists.txt).
set_source_files_properties(base/data_location.cpp PROPERTIES COMPILE_DEFINITIONS
  "EWHFLEX_INSTALL_DATA_REL=\"${EWHFLEX_INSTALL_DATA_REL}\";EWHFLEX_INSTALL_LIBEXEC_REL=\"${EWHFLEX_INSTALL_LIBEXEC_REL}\"")

add_library(ewhflex_engine INTERFACE)
target_link_libraries(ewhflex_engine INTERFACE ewhflex_sweep)

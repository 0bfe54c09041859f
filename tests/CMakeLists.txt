# The GoogleTest suite: one executable, one file per topic (test_<topic>.cpp).
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(ewhflex_tests
  test_support.cpp
  test_minute_step.cpp
  test_inputs.cpp
  test_room_temperature.cpp
  test_draws.cpp
  test_t0min.cpp
  test_flexibility.cpp
  test_philox.cpp
  test_reproducibility.cpp
  test_kernel_bitwise.cpp
  test_controller_codes.cpp
  test_end_to_end.cpp
  test_scenario.cpp
  test_scenario_params.cpp
  test_scenario_override.cpp
  test_switching_timing.cpp
  test_simulation_wiring.cpp
  test_household_distributions.cpp
  test_interval.cpp
  test_energy.cpp
  test_sweep.cpp
  test_rounding.cpp
  test_text_helpers.cpp
  test_output_tables.cpp
  test_table_columns.cpp
  test_hardening.cpp
  test_battery.cpp
  test_dispatch.cpp
  test_events.cpp
  test_sweep_schedule.cpp
  test_work_split.cpp
  test_bid_search.cpp
  test_dispatch_assignment.cpp
  test_window_flows.cpp
  test_condition_list.cpp
  test_identity.cpp
  test_event_windows.cpp
  test_event_tables.cpp
  test_round_trips.cpp
  test_limits.cpp
  test_guards.cpp)
target_include_directories(ewhflex_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# ewhflex_flags brings -ffp-contract=off; the data folder is found as the program finds it
# (engine/base/data_location.hpp): BUILD/bin/../data.
target_link_libraries(ewhflex_tests PRIVATE ewhflex_flags ewhflex_engine GTest::gtest_main TBB::tbb)
# Only the tests know the source tree: they compare docs (docs/parameters.md) with the code.
target_compile_definitions(ewhflex_tests PRIVATE EWHFLEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(ewhflex_tests DISCOVERY_TIMEOUT 60)

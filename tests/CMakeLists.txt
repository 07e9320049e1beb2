include(GoogleTest)
add_executable(gnplab_tests
  sim/angles_test.cpp
  sim/ball_placement_test.cpp
  sim/calibration_test.cpp
  sim/contact_invariants_test.cpp
  sim/metrics_test.cpp
  sim/physics_guard_test.cpp
  sim/reward_test.cpp
  sim/sensors_test.cpp
  sim/trace_test.cpp
  sim/trace_deviation_test.cpp
  sim/wheel_command_test.cpp
  sim/world_conformance_test.cpp
  controllers/chase_controller_test.cpp
  controllers/fuzzy/fll_export_test.cpp
  controllers/fuzzy/fuzzy_system_test.cpp
  controllers/fuzzy/membership_test.cpp
  controllers/fuzzy_pursuit_test.cpp
  controllers/fuzzy_rl_test.cpp
  controllers/gnp/gnp_controller_test.cpp
  controllers/rl/td_learner_test.cpp
  evolution/gnp_evolution_test.cpp
  evolution/hill_climbing_test.cpp
  evolution/parallel_evaluator_test.cpp
  render/heat_map_test.cpp
  render/plot_test.cpp
  render/png_test.cpp
  render/trace_image_test.cpp
  tools/checkpoint_test.cpp
  tools/cli_test.cpp
  tools/compare_test.cpp
  tools/fuzzy_config_test.cpp
  tools/gnp_scenario_test.cpp
  tools/golden_test.cpp
  tools/input_file_test.cpp
  tools/output_paths_test.cpp
  tools/hardening_test.cpp
  tools/q_table_file_test.cpp
  tools/scenario_test.cpp
  tools/transfer_test.cpp
  tools/yaml_limits_test.cpp
)
target_link_libraries(gnplab_tests PRIVATE gnplab_experiment GTest::gtest_main PkgConfig::FUZZYLITE gnplab_warnings)
target_compile_definitions(gnplab_tests PRIVATE GNPLAB_EXE="$<TARGET_FILE:gnplab>" GNPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gnplab_tests gnplab)
# Sanitizer builds carry their own LeakSanitizer suppressions (render/offscreen_context.cpp).
gtest_discover_tests(gnplab_tests DISCOVERY_TIMEOUT 60)

# The allocation-counting test replaces global operator new, so it has an executable of its
# own (the replacement must not reach OSMesa/LLVM in the main suite). Sanitizer builds replace
# operator new themselves: there the test is not built.
if(NOT GNPLAB_SANITIZE)
  add_executable(gnplab_alloc_tests sim/inner_loop_alloc_test.cpp)
  target_link_libraries(gnplab_alloc_tests PRIVATE gnplab_experiment GTest::gtest_main gnplab_warnings)
  target_compile_definitions(gnplab_alloc_tests PRIVATE GNPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(gnplab_alloc_tests DISCOVERY_TIMEOUT 60)
endif()

if(GNPLAB_BUILD_BENCHMARKS)
  add_executable(gnplab_bench bench/gnplab_bench.cpp)
  target_link_libraries(gnplab_bench PRIVATE gnplab_experiment benchmark::benchmark PkgConfig::FUZZYLITE gnplab_warnings)
  target_compile_definitions(gnplab_bench PRIVATE GNPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The ThreadSanitizer build (GNPLAB_TSAN, tools/check_sanitizers.sh) runs the parallel
# evaluator's tests: the layers below tools/ only, so it builds in a few minutes.
if(GNPLAB_TSAN)
  add_executable(gnplab_tsan_tests evolution/gnp_evolution_test.cpp evolution/parallel_evaluator_test.cpp)
  target_link_libraries(gnplab_tsan_tests PRIVATE gnplab_evolution GTest::gtest_main gnplab_warnings)
endif()

include(GoogleTest)
add_executable(gnplab_tests
  sim/angles_test.cpp
  sim/metrics_test.cpp
  sim/sensors_test.cpp
  sim/trace_test.cpp
  sim/wheel_command_test.cpp
  sim/world_conformance_test.cpp
  controllers/chase_controller_test.cpp
  render/plot_test.cpp
  render/png_test.cpp
  render/trace_image_test.cpp
  tools/cli_test.cpp
  tools/json_writer_test.cpp
  tools/scenario_test.cpp
)
target_link_libraries(gnplab_tests PRIVATE gnplab_tools GTest::gtest_main gnplab_warnings)
target_compile_definitions(gnplab_tests PRIVATE GNPLAB_EXE="$<TARGET_FILE:gnplab>" GNPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gnplab_tests gnplab)
gtest_discover_tests(gnplab_tests DISCOVERY_TIMEOUT 60)

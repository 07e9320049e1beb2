include(GoogleTest)
# The suite, one executable per kind of test, each with its ctest label (ctest -L unit, -L cli, ...):
#   unit       one function or class, in-process, milliseconds: sim, controllers, evolution,
#              render and the scenario readers
#   behaviour  short seeded experiments in-process, checking measured outcomes (a controller
#              chases the ball, keeps off the walls, an evolution resumes to the same result)
#   cli        the gnplab command end to end: options, files, exit status, signals, crashes
#   golden     results pinned to the last bit, on the fixture scenarios under tests/golden/
# behaviour and cli are also labelled slow (seconds a test): ctest -LE slow runs the rest.
function(gnplab_test_executable name labels)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE gnplab_experiment GTest::gtest_main PkgConfig::FUZZYLITE gnplab_warnings)
  target_compile_definitions(${name} PRIVATE GNPLAB_EXE="$<TARGET_FILE:gnplab>" GNPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} gnplab)
  # Sanitizer builds carry their own LeakSanitizer suppressions (render/offscreen_context.cpp).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}")
endfunction()

gnplab_test_executable(gnplab_unit_tests unit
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
  controllers/gnp/gnp_controller_test.cpp
  controllers/rl/td_learner_test.cpp
  evolution/gnp_evolution_test.cpp
  evolution/hill_climbing_test.cpp
  evolution/evaluation_cache_test.cpp evolution/node_operators_test.cpp
  evolution/parallel_evaluator_test.cpp
  scenario/fuzzy_config_test.cpp
  scenario/input_file_test.cpp
  scenario/q_table_file_test.cpp
  scenario/scenario_docs_test.cpp
  scenario/scenario_test.cpp
  scenario/yaml_limits_test.cpp
  experiment/step_env_test.cpp
)
if(GNPLAB_WITH_RENDER)
  target_sources(gnplab_unit_tests PRIVATE render/heat_map_test.cpp render/plot_test.cpp render/png_test.cpp render/svg_test.cpp render/trace_image_test.cpp)
endif()
gnplab_test_executable(gnplab_behaviour_tests "behaviour;slow"
  controllers/fuzzy_pursuit_test.cpp
  controllers/fuzzy_rl_test.cpp
  experiment/checkpoint_test.cpp
  experiment/compare_test.cpp
  experiment/gnp_scenario_test.cpp
  experiment/run_folder_test.cpp
  experiment/transfer_test.cpp
)
gnplab_test_executable(gnplab_cli_tests "cli;slow"
  cli/cli_test.cpp
  cli/hardening_test.cpp
  cli/output_paths_test.cpp
  cli/resume_test.cpp cli/future_work_test.cpp
)
gnplab_test_executable(gnplab_golden_tests golden golden/golden_test.cpp)

# The architecture's two checks: no include goes up the layers, and another project builds and
# runs against an installed package (not in sanitizer builds: their flags are not the package's).
add_test(NAME layers COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(layers PROPERTIES LABELS unit)
# The chapter 5 fitness recomputed from the traces and node logs of an evolution without hill
# climbing (seed 3: its chosen individual spends steps in judgment cycles), by a script that
# shares no code with gnplab; every kind of step the node log names must occur.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET gnplab)
  add_test(NAME ch5_fitness_recomputed
           COMMAND ${CMAKE_COMMAND} -DGNPLAB=$<TARGET_FILE:gnplab> -DPYTHON=${Python3_EXECUTABLE}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/ch5_fitness_recomputed
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ch5_fitness.cmake)
  set_tests_properties(ch5_fitness_recomputed PROPERTIES LABELS behaviour)
endif()
# gnplab under mpirun against itself without it (tests/mpi, pytest): the same outputs on 1-4
# ranks, and the faults (a killed, a failing and a silent worker).
if(GNPLAB_WITH_MPI AND TARGET gnplab)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE GNPLAB_NO_PYTEST OUTPUT_QUIET ERROR_QUIET)
  if(NOT MPIEXEC_EXECUTABLE OR GNPLAB_NO_PYTEST)
    message(STATUS "gnplab: the MPI tests need mpirun (openmpi-bin) and pytest for ${Python3_EXECUTABLE} (python3-pytest): not added")
  else()
    foreach(name outputs faults)
      add_test(NAME mpi.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider test_mpi_${name}.py
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/mpi)
      set_tests_properties(mpi.${name} PROPERTIES LABELS "mpi;slow"
                           ENVIRONMENT "GNPLAB_EXE=$<TARGET_FILE:gnplab>;GNPLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};GNPLAB_MPIEXEC=${MPIEXEC_EXECUTABLE};PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endif()
endif()
# The replay page in a real browser (tests/replay, pytest, Debian's chromium over the DevTools
# protocol): it loads with no request and no message, plays to its end, keeps its scripting
# contract and draws the robot where the trace picture does. Where chromium is absent the test
# says so and is reported as skipped.
if(GNPLAB_WITH_RENDER AND TARGET gnplab AND Python3_Interpreter_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy, matplotlib" RESULT_VARIABLE GNPLAB_NO_REPLAY_PYTHON OUTPUT_QUIET ERROR_QUIET)
  if(GNPLAB_NO_REPLAY_PYTHON)
    message(STATUS "gnplab: the replay page's browser tests need pytest, numpy and matplotlib for ${Python3_EXECUTABLE}: not added")
  else()
    # Every picture's SVG twin parses and holds its PNG's series (tests/figures, pytest).
    add_test(NAME figures.svg COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider test_svg_figures.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/figures)
    set_tests_properties(figures.svg PROPERTIES LABELS "figures"
                         ENVIRONMENT "GNPLAB_EXE=$<TARGET_FILE:gnplab>;GNPLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
    add_test(NAME replay.browser COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider test_replay_browser.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/replay)
    set_tests_properties(replay.browser PROPERTIES LABELS "replay;slow" SKIP_REGULAR_EXPRESSION "chromium not found"
                         ENVIRONMENT "GNPLAB_EXE=$<TARGET_FILE:gnplab>;GNPLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()
if(GNPLAB_INSTALL AND NOT GNPLAB_SANITIZE AND NOT GNPLAB_FUZZ AND NOT GNPLAB_TSAN)
  add_test(NAME package.consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${CMAKE_BINARY_DIR}/package-test
                   -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.cmake)
  set_tests_properties(package.consumer PROPERTIES LABELS "package;slow")
endif()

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
  if(GNPLAB_WITH_MPI)
    add_executable(gnplab_mpi_bench bench/mpi_bench.cpp)  # mpirun -np 2 build/gnplab_mpi_bench
    target_link_libraries(gnplab_mpi_bench PRIVATE gnplab_distributed gnplab_warnings)
  endif()
endif()

# The ThreadSanitizer build (GNPLAB_TSAN, tools/check_sanitizers.sh) runs the parallel
# evaluator's tests: the layers below tools/ only, so it builds in a few minutes.
if(GNPLAB_TSAN)
  add_executable(gnplab_tsan_tests evolution/gnp_evolution_test.cpp evolution/parallel_evaluator_test.cpp)
  target_link_libraries(gnplab_tsan_tests PRIVATE gnplab_evolution GTest::gtest_main gnplab_warnings)
endif()

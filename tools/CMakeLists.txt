# tools/scenario: the scenario model and its readers (YAML → configs), the controller
# registry and the artefact files. The CLI, the tests and later bindings load scenarios here.
add_library(gnplab_scenario
  scenario/atomic_file.cpp
  scenario/checkpoint_file.cpp
  scenario/config_node.cpp
  scenario/controller_registry.cpp
  scenario/fuzzy_config.cpp
  scenario/gnp_config.cpp
  scenario/gnp_individual_file.cpp
  scenario/input_file.cpp
  scenario/methods_file.cpp
  scenario/output_folder.cpp
  scenario/q_table_file.cpp
  scenario/scenario.cpp
)
gnplab_layer(gnplab_scenario scenario)
# Without the renderer the scenario layer still reads and checks `render` (render/picture_config.hpp
# is header-only); every layer above sees GNPLAB_WITH_RENDER.
target_link_libraries(gnplab_scenario PUBLIC gnplab_evolution gnplab_controllers gnplab_sim PRIVATE yaml-cpp)
if(GNPLAB_WITH_RENDER)
  target_link_libraries(gnplab_scenario PUBLIC gnplab_render)
endif()
target_compile_definitions(gnplab_scenario PUBLIC GNPLAB_VERSION="${PROJECT_VERSION}" GNPLAB_WITH_RENDER=$<BOOL:${GNPLAB_WITH_RENDER}>)

# tools/experiment: the experiments themselves, usable without the CLI: runs, evolutions with
# choice by measurement, runs into a folder with checkpoints and resume, sweeps, transfer,
# compare, calibrate, methods and the bench loops, and the writers of their reports.
add_library(gnplab_experiment
  experiment/bench.cpp
  experiment/calibration_run.cpp
  experiment/compare.cpp
  experiment/evolution_run.cpp
  experiment/methods.cpp
  experiment/report/calibration_report.cpp
  experiment/report/compare_report.cpp
  experiment/report/evolution_report.cpp
  experiment/report/methods_report.cpp
  experiment/report/replay_report.cpp
  experiment/report/run_report.cpp
  experiment/report/sweep_report.cpp
  experiment/run.cpp
  experiment/run_folder.cpp
  experiment/step_env.cpp
  experiment/sweep.cpp
  experiment/training_checkpoint.cpp
)
gnplab_layer(gnplab_experiment experiment)
# nlohmann's JSON is header-only and stays out of the public headers: nothing of it is exported.
# The picture writers are built with the renderer; without it, writers that say so (no_pictures.cpp).
if(GNPLAB_WITH_RENDER)
  target_sources(gnplab_experiment PRIVATE
    experiment/report/calibration_pictures.cpp
    experiment/report/compare_pictures.cpp
    experiment/report/evolution_pictures.cpp
    experiment/report/methods_pictures.cpp
    experiment/report/replay_pictures.cpp
    experiment/report/run_pictures.cpp
    experiment/report/sweep_pictures.cpp)
else()
  target_sources(gnplab_experiment PRIVATE experiment/report/no_pictures.cpp)
endif()
target_link_libraries(gnplab_experiment PUBLIC gnplab_scenario PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> OpenMP::OpenMP_CXX)

# tools/gnplab: the gnplab command (CLI11): option parsing, the progress it prints, exit codes.
add_executable(gnplab
  gnplab/main.cpp
  gnplab/cmd_bench.cpp
  gnplab/cmd_calibrate.cpp
  gnplab/cmd_compare.cpp
  gnplab/cmd_compare_methods.cpp
  gnplab/cmd_export_fll.cpp
  gnplab/cmd_render.cpp
  gnplab/cmd_replay.cpp
  gnplab/cmd_run.cpp
  gnplab/cmd_sweep.cpp
  gnplab/cmd_validate.cpp
  gnplab/stop_signals.cpp
)
target_link_libraries(gnplab PRIVATE gnplab_experiment CLI11::CLI11 nlohmann_json::nlohmann_json gnplab_warnings)
# Where commands with a shipped default scenario (bench) find it when no installed copy is beside the executable.
target_compile_definitions(gnplab PRIVATE GNPLAB_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")

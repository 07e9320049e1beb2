#!/usr/bin/env bash
# Regenerates the figures under docs/ that README.md and docs/results.md show, from the shipped scenarios.
# Run after tools/setup.sh; writes its working files under out/docs/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
G=build/gnplab
W=out/docs
mkdir -p "$W" docs
# A figure into docs/: the PNG and its SVG twin (every picture is written as both).
figure() {
  cp "$1" "$2"
  if [[ -f "${1%.png}.svg" ]]; then cp "${1%.png}.svg" "${2%.png}.svg"; fi
}

$G run scenarios/chase_baseline.yaml --out "$W/default" --quiet
$G run scenarios/chase_baseline.yaml --out "$W/default_box2d" --backend box2d --quiet
figure "$W/default/trace.png" docs/default_trace.png
figure "$W/default/windows_ball_angle.png" docs/default_windows_ball_angle.png
$G render "$W/default/trace.csv" "$W/default_box2d/trace.csv" --label kinematic --label box2d \
  --caption "default: kinematic vs box2d" --out docs/default_kinematic_vs_box2d.png --format both

$G run scenarios/fig3_6_fuzzy_pursuit.yaml --out "$W/fig3_6" --quiet
$G run scenarios/fig3_6_fuzzy_pursuit.yaml --out "$W/fig3_6_box2d" --backend box2d --quiet
figure "$W/fig3_6/trace.png" docs/fig3_6_fuzzy_pursuit.png
figure "$W/fig3_6_box2d/trace.png" docs/fig3_6_fuzzy_pursuit_box2d.png

$G sweep scenarios/sec3_3_rl_fuzzified_input.yaml scenarios/sec3_3_fuzzy_rl.yaml --seeds 10 --backend both \
  --out "$W/sec3_3_sweep" --quiet
figure "$W/sec3_3_sweep/windows_ball_angle.png" docs/sec3_3_sweep_windows.png
$G run scenarios/sec3_3_rl_fuzzified_input.yaml --out "$W/sec3_3_2a" --quiet
$G run scenarios/sec3_3_fuzzy_rl.yaml --out "$W/sec3_3_2b" --quiet
$G render "$W/sec3_3_2a/trace.csv" "$W/sec3_3_2b/trace.csv" --label "2a RL with fuzzified input" \
  --label "2b Fuzzy-RL" --from 0 --to 400 --width-px 700 \
  --caption "sec3_3 | kinematic | seed 1 | steps 0-400: early learning" --out docs/sec3_3_early_learning.png --format both
$G run scenarios/sec3_3_fuzzy_rl_moving_ball.yaml --out "$W/sec3_3_moving" --quiet
figure "$W/sec3_3_moving/trace.png" docs/sec3_3_fuzzy_rl_moving_ball.png
$G run scenarios/sec3_4_gnp_rl.yaml --out "$W/sec3_4_gnp_rl" --quiet
figure "$W/sec3_4_gnp_rl/fitness.png" docs/sec3_4_gnp_rl_fitness.png
figure "$W/sec3_4_gnp_rl/individual.png" docs/sec3_4_gnp_rl_individual.png
$G run scenarios/sec3_4_gnp_rl_multi_start.yaml --out "$W/sec3_4_multi" --quiet
$G render "$W/sec3_4_multi/test_trace_random1.csv" "$W/sec3_4_multi/test_trace_random2.csv" \
  "$W/sec3_4_multi/test_trace_random4.csv" --label random1 --label random2 --label random4 --to 600 --width-px 700 \
  --caption "GNP-RL, 8 training starts: chosen, held-out, steps 0-600" \
  --out docs/sec3_4_gnp_rl_multi_start_tests.png --format both
$G sweep scenarios/ch4_fuzzy_rl_walls.yaml --seeds 10 --out "$W/ch4_sweep" --quiet
figure "$W/ch4_sweep/windows_wall_close.png" docs/ch4_windows_wall_close.png
figure "$W/ch4_sweep/windows_ball_angle.png" docs/ch4_windows_ball_angle.png
$G run scenarios/ch4_fuzzy_rl_walls_band.yaml --out "$W/ch4_band" --quiet
$G run scenarios/ch4_fuzzy_rl_walls_band.yaml --out "$W/ch4_band_box2d" --backend box2d --quiet
$G run scenarios/ch4_pursuit_only.yaml --out "$W/ch4_pursuit" --quiet
figure "$W/ch4_band/test_traces_sheet.png" docs/ch4_band_tests.png
figure "$W/ch4_band_box2d/test_traces_sheet.png" docs/ch4_band_tests_box2d.png
figure "$W/ch4_pursuit/test_traces_sheet.png" docs/ch4_pursuit_only_tests.png
figure "$W/ch4_band/q_table_visits.png" docs/ch4_band_q_table_visits.png
$G run scenarios/default.yaml --out "$W/main" --quiet
figure "$W/main/fitness.png" docs/main_fitness.png
figure "$W/main/test_traces_sheet.png" docs/main_tests_sheet.png
$G run scenarios/ch5_gnp_fuzzy_rl.yaml --out "$W/ch5" --quiet
figure "$W/ch5/fitness.png" docs/ch5_fitness.png
figure "$W/main/individual.png" docs/main_individual.png
for k in 1 2 3 4; do figure "$W/main/test_trace_near_wall$k.png" "docs/main_near_wall$k.png"; done
# The main job's replay page, as the README shows it: near Wall 3 at step 160, in headless chromium.
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1500,1300 --virtual-time-budget=3000 \
  --screenshot=docs/replay_page.png "file://$PWD/$W/main/replay.html#trace=near_wall3&step=160" 2>/dev/null
$G run scenarios/ch5_gnp_fuzzy_rl_no_hill_climbing.yaml --out "$W/ch5_nohc" --quiet
figure "$W/ch5_nohc/fitness.png" docs/ch5_no_hill_climbing_fitness.png
$G sweep scenarios/ch5_gnp_fuzzy_rl.yaml scenarios/ch5_gnp_fuzzy_rl_no_hill_climbing.yaml \
  scenarios/ch5_gnp_fuzzy_rl_wide_hill_climbing.yaml --seeds 10 --out "$W/ch5_sweep" --quiet   # 5 min
figure "$W/ch5_sweep/fitness.png" docs/ch5_sweep_fitness.png
$G calibrate --out "$W/calibration" --quiet
figure "$W/calibration/calibration_sheet.png" docs/fidelity_calibration_sheet.png
$G compare scenarios/default.yaml --out "$W/compare_main" --quiet
figure "$W/compare_main/overlay_sheet.png" docs/fidelity_main_overlay_sheet.png
figure "$W/compare_main/deviation.png" docs/fidelity_main_deviation.png
$G compare scenarios/fig3_6_fuzzy_pursuit.yaml --replay "$W/fig3_6/trace.csv" --out "$W/replay_fig3_6" --quiet
figure "$W/replay_fig3_6/overlay_trace.png" docs/fidelity_fig3_6_replay.png
$G compare-methods scenarios/suites/thesis_methods.yaml --seeds 3 --out "$W/methods" --quiet   # 13 min
figure "$W/methods/methods.png" docs/methods.png
# The thesis's future work (docs/results.md): the methods on the suite, and per-seed runs of the
# size and smoothness experiments (the two smoothness variants are future_smooth.yaml without its
# evolve_nodes and without its smoothness); tools/check_future_work.py "$W" prints the tables.
$G compare-methods scenarios/suites/future_work.yaml --seeds 5 --backend kinematic --out "$W/future" --quiet   # 1 min
$G compare-methods scenarios/suites/future_work.yaml --seeds 2 --backend box2d --out "$W/future_box2d" --quiet   # 20 min
sed '/^  evolve_nodes:/,/^    hill_climb_attributes:/d' scenarios/future_smooth.yaml > scenarios/.future_smooth_term_only.yaml
sed '/^    smoothness:/d; s/^    # .*//' scenarios/future_smooth.yaml > scenarios/.future_smooth_attributes_only.yaml
for seed in 1 2 3 4 5; do
  for s in ch5_gnp_fuzzy_rl future_variable_size future_variable_size_17 future_smooth; do
    $G run "scenarios/$s.yaml" --seed "$seed" --out "$W/future_runs/$s.$seed" --quiet
  done
  for s in term_only attributes_only; do
    $G run "scenarios/.future_smooth_$s.yaml" --seed "$seed" --out "$W/future_runs/future_smooth_$s.$seed" --quiet
  done
done
rm scenarios/.future_smooth_term_only.yaml scenarios/.future_smooth_attributes_only.yaml
figure "$W/future_runs/future_variable_size.1/front.png" docs/future_variable_size_front.png
figure "$W/future_runs/future_variable_size.1/individual.png" docs/future_variable_size_individual.png
figure "$W/future_runs/future_variable_size.1/front/individual_3.png" docs/future_variable_size_smallest.png
for k in 1 2 3 4; do
  $G render "$W/future_runs/ch5_gnp_fuzzy_rl.2/test_trace_near_wall$k.csv" "$W/future_runs/future_smooth.2/test_trace_near_wall$k.csv" \
    --label "chapter 5" --label smooth --width-px 600 --caption "held out, near Wall $k, seed 2" --out "docs/future_smooth_near_wall$k.png"
done
tools/check_future_work.py "$W"
echo "docs/ figures regenerated" >&2

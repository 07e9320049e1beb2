#!/usr/bin/env bash
# Soak: a long evolution of the main job on each backend, and chapter 4's training run, killed
# again and again at random moments (SIGKILL between checkpoints, SIGKILL inside a checkpoint
# write, SIGTERM) and resumed each time, must end exactly as the same run uninterrupted: every
# output file equal, but for the wall times. Independent of the test suite; prints what it did
# and exits 1 on a difference.
#
#   tools/soak.sh [--backend kinematic|box2d|training|all] [--generations N]
#                 [--box2d-generations N] [--seed N] [--out DIR]
#
# Defaults: all three; on the kinematic backend 200 generations (the main job, about 15 s
# uninterrupted), a checkpoint every 3 generations and kills within 4 s of each start; on Box2D
# 20 generations (about 30 s), a checkpoint every generation and kills within 12 s; the training
# run (chapter 4: 2000 episodes, 1 000 000 steps, about 3 s, 2000 trace files) with a
# checkpoint every 20 000 steps and kills within 2.5 s; out/soak. Needs build/gnplab
# (tools/setup.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT="$PWD"
GNPLAB="$ROOT/build/gnplab"

backends=(kinematic box2d training)
generations=200
box2d_generations=20
seed=1
out="$ROOT/out/soak"
while (($#)); do
  case "$1" in
    --backend) [[ $2 == both ]] && backends=(kinematic box2d training) || backends=("$2"); shift 2 ;;
    --generations) generations="$2"; shift 2 ;;
    --box2d-generations) box2d_generations="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "soak: unknown option $1 (see the head of $0)" >&2; exit 2 ;;
  esac
done
[[ -x "$GNPLAB" ]] || { echo "soak: $GNPLAB is missing: run tools/setup.sh first" >&2; exit 2; }
RANDOM="$seed"  # the kill schedule is reproducible too
mkdir -p "$out"

# An output folder's files with the wall times taken out (the last column of generations.csv;
# summary.json's execution lines: wall_time_s, generations_per_second, steps_per_second, threads).
normalized() {
  local dir="$1" f
  for f in $(ls "$dir" | sort); do
    echo "== $f"
    case "$f" in
      generations.csv) sed 's/,[^,]*$//' "$dir/$f" ;;
      summary.json) grep -vE '"(wall_time_s|generations_per_second|steps_per_second|threads)":' "$dir/$f" ;;
      *) cksum < "$dir/$f" ;;
    esac
  done
}

status=0
for backend in "${backends[@]}"; do
  scenario="$out/soak_$backend.yaml"
  if [[ $backend == training ]]; then
    every=(--checkpoint-steps 20000) max_wait_ms=2500 progress=training_episodes_done what_ran="chapter 4's training"
    cp scenarios/ch4_fuzzy_rl_walls.yaml "$scenario"
  else
    gens="$generations" every=(--checkpoint-every 3) max_wait_ms=4000 progress=generations_done
    [[ $backend == box2d ]] && gens="$box2d_generations" every=(--checkpoint-every 1) max_wait_ms=12000
    what_ran="$gens generations"
    sed -e "s|^  backend: kinematic|  backend: $backend|" -e "s|^  generations: 200|  generations: $gens|" \
        -e "s|q_table: trained/|q_table: $ROOT/scenarios/trained/|" scenarios/default.yaml > "$scenario"
  fi
  reference="$out/reference_$backend" run="$out/killed_$backend"
  rm -rf "$reference" "$run" "$run.checkpoint.yaml" "$run.checkpoint.generations.csv" "$run.checkpoint.files"
  t0=$(date +%s%N)
  "$GNPLAB" run "$scenario" --out "$reference" "${every[0]}" 0 --quiet
  ms=$((($(date +%s%N) - t0) / 1000000))
  echo "soak: $backend: $what_ran uninterrupted in $((ms / 1000)).$((ms % 1000 / 100)) s" >&2

  kills=0 terms=0 torn=0 starts=0
  while :; do
    starts=$((starts + 1))
    if [[ -f "$run.checkpoint.yaml" ]]; then args=(run --resume "$run" --quiet); else args=(run "$scenario" --out "$run" --quiet); fi
    args+=("${every[@]}")
    what=$((RANDOM % 4))  # 0, 1: SIGKILL at a random moment; 2: SIGTERM; 3: SIGKILL inside a checkpoint write
    if ((what == 3)); then
      GNPLAB_CRASH_TEST="checkpoint-write:$((1 + RANDOM % 3))" "$GNPLAB" "${args[@]}" > "$out/run.log" 2>&1 &
    else
      "$GNPLAB" "${args[@]}" > "$out/run.log" 2>&1 &
    fi
    pid=$!
    if ((what < 3)); then
      wait_ms=$((200 + RANDOM % max_wait_ms))
      sleep "$((wait_ms / 1000)).$(printf %03d $((wait_ms % 1000)))"
      kill -s "$( ((what == 2)) && echo TERM || echo KILL)" "$pid" 2>/dev/null || true
    fi
    set +e
    { wait "$pid"; } 2>/dev/null  # (no "Killed" from the shell: the kills are the point)
    rc=$?
    set -e
    case $rc in
      0) break ;;
      137) ((what == 3)) && torn=$((torn + 1)) || kills=$((kills + 1)) ;;
      143) terms=$((terms + 1)) ;;
      *) echo "soak: $backend: run $starts failed with exit status $rc:" >&2; cat "$out/run.log" >&2; exit 1 ;;
    esac
    done_now=$(grep -o "$progress: [0-9]*" "$run.checkpoint.yaml" 2>/dev/null | grep -o '[0-9]*$' || echo 0)
    echo "soak: $backend: start $starts stopped (exit $rc) with a checkpoint after ${progress%_done} $done_now" >&2
    if ((starts > 200)); then echo "soak: $backend: no end after 200 starts" >&2; exit 1; fi
  done
  if diff <(normalized "$reference") <(normalized "$run") > "$out/diff_$backend.txt"; then
    echo "soak: $backend: SAME RESULT after $((starts - 1)) interruptions ($kills SIGKILL, $torn SIGKILL inside a checkpoint write, $terms SIGTERM): every output file equal but for the wall times" >&2
  else
    echo "soak: $backend: DIFFERENT RESULT; see $out/diff_$backend.txt" >&2
    status=1
  fi
  [[ -e "$run.checkpoint.yaml" || -e "$run.checkpoint.files" ]] && { echo "soak: $backend: the completed run left its checkpoint" >&2; status=1; }
done
exit $status

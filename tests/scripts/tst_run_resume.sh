#!/usr/bin/env bash
# Single runs killed with SIGKILL resume to the files of a run never interrupted, byte for
# byte: a learn killed twice (each time between two checkpoints), a learn with slope outputs
# and segments that start from tiles, a frozen track, a track that goes on learning, the gait
# line's baseline, a track whose map is learned in rounds, a landscape (its measured points
# kept) and a study whose learn run was cut mid-way.
set -euo pipefail
hexafly=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Starts hexafly in the background, kills it once `ready DIR` holds, waits for it.
kill_when() {
  local dir=$1 ready=$2
  shift 2
  "$hexafly" --headless "$@" --quiet --out "$dir" >/dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 6000); do
    $ready "$dir" && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.005
  done
  kill -9 "$pid" 2>/dev/null || { echo "the run ended before it could be killed"; exit 1; }
  wait "$pid" 2>/dev/null || true
}
# The simulated time of a folder's newest checkpoint (0: none yet).
checkpoint_t() {
  local f
  f=$(find "$1" -name 'checkpoint_*.bin' 2>/dev/null | head -1)
  [[ -n $f ]] || { echo 0; return; }
  local t
  t=$(head -c 4000 "$f" 2>/dev/null | grep -ao '"time_s":[0-9]*' | head -1 | cut -d: -f2)
  echo "${t:-0}"
}
whole() {  # every visible file is whole: JSON parses, CSV ends in a newline
  find "$1" -name '*.json' ! -name '.*' -print0 | xargs -0 -r -n1 python3 -c "import json,sys; json.load(open(sys.argv[1]))"
  find "$1" -name '*.csv' ! -name '.*' -print0 | xargs -0 -r -n1 sh -c '[ "$(tail -c1 "$1" | od -An -c | tr -d " ")" = "\n" ]' sh
}
same_summary() {  # (a map learned in the run's own folder is named by its path there)
  strip() { python3 -c "import json,sys,os; d=json.load(open(sys.argv[1])); d.pop('timing'); m=d['settings'].get('learning.map'); d['settings']['learning.map']=os.path.relpath(m, os.path.dirname(sys.argv[1])) if m else m; print(json.dumps(d, sort_keys=True))" "$1"; }
  strip "$1" >"$tmp/a.json"
  strip "$2" >"$tmp/b.json"
  cmp "$tmp/a.json" "$tmp/b.json"
}

learn=(learn --duration 90 --seed 2 --checkpoint 5)
"$hexafly" --headless "${learn[@]}" --quiet --out "$tmp/learn1" >/dev/null
past20() { [[ $(checkpoint_t "$1") -ge 20 ]]; }
past60() { [[ $(checkpoint_t "$1") -ge 60 ]]; }
kill_when "$tmp/learn2" past20 "${learn[@]}"
echo "learn killed after its checkpoint at t = $(checkpoint_t "$tmp/learn2") s"
whole "$tmp/learn2"
[[ ! -e $tmp/learn2/learn.csv && -e $tmp/learn2/run.json ]]
# Resume, and kill the resumed run too.
"$hexafly" --headless --resume "$tmp/learn2" --quiet >/dev/null 2>&1 &
pid=$!
for _ in $(seq 6000); do past60 "$tmp/learn2" && break; sleep 0.005; done
kill -9 "$pid" 2>/dev/null || { echo "the resumed run ended before it could be killed"; exit 1; }
wait "$pid" 2>/dev/null || true
echo "resumed learn killed after its checkpoint at t = $(checkpoint_t "$tmp/learn2") s"
"$hexafly" --headless --resume "$tmp/learn2" --quiet >/dev/null
for f in learn.csv learn_map.json learn_trajectory.csv learn.hxrec; do cmp "$tmp/learn1/$f" "$tmp/learn2/$f"; done
same_summary "$tmp/learn1/summary.json" "$tmp/learn2/summary.json"
[[ -z $(find "$tmp/learn2" -name 'checkpoint_*' -o -name '.*.part' -o -name run.json) ]]

# The same for a run whose checkpoint holds more (slope outputs: the fit's sums, the last
# speed; segments that start from tiles: the segment begun last), killed after a jump.
slope=(learn --duration 60 --seed 2 --checkpoint 5 --set learning.output_slope=true --set learning.steps=signed_error
  --set learning.map_input=error,phases --set learning.input_update=never
  --set reference.speeds_bl_s=0.57,0.46,0.71 --set learning.segment_starts=tiles)
"$hexafly" --headless "${slope[@]}" --quiet --out "$tmp/slope1" >/dev/null
kill_when "$tmp/slope2" past20 "${slope[@]}"
"$hexafly" --headless --resume "$tmp/slope2" --quiet >/dev/null
for f in learn.csv learn_map.json learn_trajectory.csv; do cmp "$tmp/slope1/$f" "$tmp/slope2/$f"; done
grep -q slope_moments "$tmp/slope1/learn_map.json"

track=(track --map "$tmp/learn1/learn_map.json" --duration 60 --seed 3 --checkpoint 4)
"$hexafly" --headless "${track[@]}" --quiet --out "$tmp/track1" >/dev/null
past12() { [[ $(checkpoint_t "$1") -ge 12 ]]; }
kill_when "$tmp/track2" past12 "${track[@]}"
"$hexafly" --headless --resume "$tmp/track2" --quiet >/dev/null
for f in track.csv track_map.json track_trajectory.csv track.hxrec; do cmp "$tmp/track1/$f" "$tmp/track2/$f"; done
same_summary "$tmp/track1/summary.json" "$tmp/track2/summary.json"
# A track whose map goes on learning in the test (learning.mode=on): its checkpoint holds
# the map as it learns.
ontrack=("${track[@]}" --set learning.mode=on)
"$hexafly" --headless "${ontrack[@]}" --quiet --out "$tmp/ontrack1" >/dev/null
kill_when "$tmp/ontrack2" past12 "${ontrack[@]}"
"$hexafly" --headless --resume "$tmp/ontrack2" --quiet >/dev/null
for f in track.csv track_map.json track_trajectory.csv track.hxrec; do cmp "$tmp/ontrack1/$f" "$tmp/ontrack2/$f"; done
same_summary "$tmp/ontrack1/summary.json" "$tmp/ontrack2/summary.json"
if cmp -s "$tmp/ontrack1/track_map.json" "$tmp/learn1/learn_map.json"; then
  echo "a track with learning.mode=on left its map unchanged"
  exit 1
fi

# The gait line's baseline (learning.controller=gait_line): its checkpoint holds where on the
# line the controller is.
line=(track --duration 60 --seed 3 --checkpoint 4 --set learning.controller=gait_line)
"$hexafly" --headless "${line[@]}" --quiet --out "$tmp/line1" >/dev/null
kill_when "$tmp/line2" past12 "${line[@]}"
"$hexafly" --headless --resume "$tmp/line2" --quiet >/dev/null
for f in track.csv track_trajectory.csv track.hxrec; do cmp "$tmp/line1/$f" "$tmp/line2/$f"; done
same_summary "$tmp/line1/summary.json" "$tmp/line2/summary.json"
[[ ! -e $tmp/line1/track_map.json && ! -e $tmp/line1/learn.csv ]]

# A track whose map is learned in rounds until it passes a check (learning.prelearn_rounds),
# killed in its second round: the rounds finished are kept, the one under way resumes.
rounds=(track --duration 30 --seed 13 --checkpoint 5 --set learning.prelearn_rounds=3
  --set learning.prelearn_speeds_bl_s=0.46,0.89,0.57,0.71,0.46,0.71,0.89,0.57,0.71,0.46
  --set learning.prelearn_duration_s=60 --set learning.validation_segment_s=20)
"$hexafly" --headless "${rounds[@]}" --quiet --out "$tmp/rounds1" >/dev/null
[[ -e $tmp/rounds1/prelearn-2/learn_map.json ]] || { echo "seed 13's first map passed its check: no round 2 to kill"; exit 1; }
round2() { [[ $(checkpoint_t "$1/prelearn-2") -ge 20 ]]; }
kill_when "$tmp/rounds2" round2 "${rounds[@]}"
echo "track killed in its map's round 2 after its checkpoint at t = $(checkpoint_t "$tmp/rounds2/prelearn-2") s"
"$hexafly" --headless --resume "$tmp/rounds2" --quiet >/dev/null
for f in track.csv track_map.json prelearn-2/learn_map.json; do cmp "$tmp/rounds1/$f" "$tmp/rounds2/$f"; done
same_summary "$tmp/rounds1/summary.json" "$tmp/rounds2/summary.json"

land=(landscape --step 60 --threads 2)
"$hexafly" --headless "${land[@]}" --quiet --out "$tmp/land1" >/dev/null
points() { [[ -f $1/.landscape_points.csv.part && $(wc -l <"$1/.landscape_points.csv.part") -ge 10 ]]; }
kill_when "$tmp/land2" points "${land[@]}"
echo "landscape killed after $(wc -l <"$tmp/land2/.landscape_points.csv.part") of 36 points"
"$hexafly" --headless --resume "$tmp/land2" --threads 1 --quiet >/dev/null
cmp "$tmp/land1/landscape.csv" "$tmp/land2/landscape.csv"

study=(study learn --duration 40 --seeds 1-2 --checkpoint 5)
"$hexafly" --headless "${study[@]}" --threads 1 --quiet --out "$tmp/study1" >/dev/null
midrun() { [[ $(checkpoint_t "$1") -ge 15 ]]; }
kill_when "$tmp/study2" midrun "${study[@]}" --threads 1
"$hexafly" --headless --resume "$tmp/study2" --threads 1 --quiet >/dev/null
cmp "$tmp/study1/study.csv" "$tmp/study2/study.csv"
cmp "$tmp/study1/runs/base/seed-1/learn_trajectory.csv" "$tmp/study2/runs/base/seed-1/learn_trajectory.csv"

# A finished run has nothing to resume; a damaged checkpoint is refused with status 2.
set +e
"$hexafly" --headless --resume "$tmp/learn1" 2>"$tmp/err"
status=$?
set -e
[[ $status -eq 2 ]] && grep -q "nothing to resume" "$tmp/err"
kill_when "$tmp/bad" past20 "${learn[@]}"
printf 'x' | dd of="$tmp/bad/checkpoint_learn.bin" bs=1 seek=200 conv=notrunc status=none
set +e
"$hexafly" --headless --resume "$tmp/bad" 2>"$tmp/err"
status=$?
set -e
cat "$tmp/err"
[[ $status -eq 2 ]] && grep -q "checksum" "$tmp/err" && [[ -e $tmp/bad/checkpoint_learn.bin ]]
echo "killed runs resumed to the uninterrupted results"

#!/usr/bin/env bash
# The paper report, shortened (--set durations, a 90-degree landscape): every experiment is a
# study under every model on the same seeds; the frozen tests that take track's maps
# (--maps-from) measure what they measure when they learn their own; a report killed
# mid-way resumes to the same tables; bad options are refused with status 2.
set -euo pipefail
hexafly=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
short=(--set duration_s=30 --set learning.prelearn_duration_s=30 --set learning.validation_segment_s=10 --step 90)
"$hexafly" --headless paper --seeds 1-2 "${short[@]}" --threads 2 --quiet --out "$tmp/one" >/dev/null
for m in paper hexafly gait_line; do grep -q "<code>$m</code>" "$tmp/one/index.html"; done
grep -q "Does the Motor Map beat a controller that needs no learning" "$tmp/one/index.html"
grep -q "Where the paper is silent" "$tmp/one/index.html"
[[ $(wc -l < "$tmp/one/experiments.csv") -eq 8 ]]  # a header and the paper's 7 experiments
for s in learn_g1 learn_g2 learn_fast track generalize fig510; do
  [[ -f $tmp/one/study_$s/study.csv ]]
done
# 3 models x 2 seeds (generalize: x 2 starts), each row naming its model
[[ $(tail -n +2 "$tmp/one/study_track/study.csv" | wc -l) -eq 6 ]]
[[ $(tail -n +2 "$tmp/one/study_generalize/study.csv" | cut -d, -f1 | sort -u | tr '\n' ' ') == "gait_line hexafly paper " ]]
grep -q '"maps_from"' "$tmp/one/study_generalize/study.json"

# generalize with track's maps = generalize learning its own (the same model and seed learn the same map)
"$hexafly" --headless study generalize --seeds 1-2 --vary model=paper,hexafly,gait_line \
  --vary controller.gait=G2,G3 --set duration_s=30 --set learning.prelearn_duration_s=30 \
  --set learning.validation_segment_s=10 --threads 2 --quiet --out "$tmp/own" >/dev/null
python3 - "$tmp/one/study_generalize/study.csv" "$tmp/own/study.csv" <<'PY'
import csv, sys
a, b = ([r for r in csv.DictReader(open(f))] for f in sys.argv[1:])
assert len(a) == len(b) == 12, (len(a), len(b))
cols = [c for c in b[0] if c.startswith("segment") or c in ("final_speed_bl_s", "iterations", "falls", "status")]
for x, y in zip(a, b):
    for c in cols:
        assert x[c] == y[c], (x["model"], x["controller.gait"], x["seed"], c, x[c], y[c])
print(f"maps from track: {len(a)} generalize runs equal to those that learned their own, on {len(cols)} columns")
PY

# killed after its first study, the report resumes to the same tables
"$hexafly" --headless paper --seeds 1-2 "${short[@]}" --threads 2 --quiet --out "$tmp/two" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 6000); do
  [[ -f $tmp/two/study_learn_g2/study.json ]] && break
  sleep 0.01
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
[[ ! -f $tmp/two/index.html ]]
"$hexafly" --headless --resume "$tmp/two" --threads 2 --quiet >/dev/null
for s in learn_g1 learn_g2 learn_fast track generalize fig510; do
  cmp "$tmp/one/study_$s/study.csv" "$tmp/two/study_$s/study.csv"
done
cmp "$tmp/one/experiments.csv" "$tmp/two/experiments.csv"

# --ladder measures both ladders (one seed, one model here): a table per ladder, each rung's kind
"$hexafly" --headless paper --seeds 1 --model hexafly --ladder "${short[@]}" --threads 2 --quiet --out "$tmp/ladder" >/dev/null
for k in learn track; do
  [[ -f $tmp/ladder/study_ladder_$k/ladder.csv ]]
  grep -q ",mechanism,\"" "$tmp/ladder/study_ladder_$k/ladder.csv"
done
# ... the track ladder tests the maps its learn ladder learned (the same learning: 30 s each here)
grep -q '"maps_from": *"[^"]*study_ladder_learn"' "$tmp/ladder/study_ladder_track/study.json"
# ... and the report shows every rung's kind that the two ladder.csv files hold
rungs=$(cat "$tmp"/ladder/study_ladder_{learn,track}/ladder.csv | grep -c ',\(mechanism\|engineering\),"')
shown=$(grep -o "<td>\(mechanism\|engineering\)</td>" "$tmp/ladder/index.html" | wc -l)
[[ $rungs -ge 2 && $shown -eq $rungs ]] || { echo "the report shows $shown rung kinds of $rungs"; exit 1; }

refused() {  # status 2 and the message names the culprit
  set +e
  "$hexafly" --headless "${@:2}" --out "$tmp/bad" --quiet >/dev/null 2>"$tmp/err"
  local status=$?
  set -e
  [[ $status -eq 2 ]] && grep -q -- "$1" "$tmp/err" && [[ ! -e $tmp/bad ]] || { echo "not refused: ${*:2}"; cat "$tmp/err"; exit 1; }
}
refused "unknown model 'nope'" paper --model paper,nope
refused "named twice" paper --model paper,paper
refused "vary" paper --vary period=1,2
refused "does not apply to any part" paper --phase-sign lead
refused "maps-from" study track --seeds 1 --maps-from "$tmp/nowhere"
refused "varies model, which the study taking its maps does not" study track --seeds 1-2 --maps-from "$tmp/one/study_generalize"
refused "no run with seed 9" study generalize --seeds 9 --vary model=paper,hexafly,gait_line --maps-from "$tmp/one/study_track"
refused "map" study track --seeds 1 --maps-from "$tmp/one/study_track" --map "$tmp/x.json"
# a study plan edited to take its maps from itself is refused, not recursed into
cp -r "$tmp/one/study_fig510" "$tmp/circle"
python3 - "$tmp/circle" <<'PY'
import json, sys
f = sys.argv[1] + "/study.json"
j = json.load(open(f))
j["study"]["maps_from"] = sys.argv[1]
json.dump(j, open(f, "w"))
PY
find "$tmp/circle" -name row.json -delete
set +e
"$hexafly" --headless --resume "$tmp/circle" --quiet >/dev/null 2>"$tmp/err"
status=$?
set -e
[[ $status -eq 2 ]] && grep -q "a circle" "$tmp/err" || { echo "circular maps-from: status $status"; cat "$tmp/err"; exit 1; }
echo "the paper report runs every model on the same seeds, shares track's maps exactly, resumes, refuses bad options"

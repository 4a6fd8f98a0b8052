#!/usr/bin/env bash
# Soak measurement: runs one long headless experiment and samples, every INTERVAL seconds of
# wall time, its resident memory (VmRSS) and how far the simulation has got (from the
# progress line), into OUT/soak.csv; prints the memory growth after the first sample and the
# simulated-seconds-per-wall-second rate of the first and last quarter.
#
#   bash scripts/soak.sh OUT EXPERIMENT [hexafly options...]     e.g.
#   bash scripts/soak.sh results/soak-walk walk --duration 86400
#   bash scripts/soak.sh results/soak-learn learn --duration 21600
set -euo pipefail
out=$1
shift
hexafly=${HEXAFLY:-build/app/hexafly}
interval=${SOAK_INTERVAL:-60}
mkdir -p "$out"
"$hexafly" --headless "$@" --out "$out/run" 2>"$out/progress.txt" >"$out/stdout.txt" &
pid=$!
echo "wall_s,rss_kb,sim_s" >"$out/soak.csv"
t0=$(date +%s)
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  sim=$(tr '\r' '\n' <"$out/progress.txt" | grep -Eo '[0-9.]+ / [0-9.]+ s' | tail -1 | awk '{print $1}' || true)
  [[ -n $rss ]] && echo "$(($(date +%s) - t0)),$rss,${sim:-0}" >>"$out/soak.csv"
  for _ in $(seq "$interval"); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 1
  done
done
wait "$pid" || echo "soak: the run exited with status $?" >&2
python3 - "$out/soak.csv" <<'PY'
import csv, sys
rows = [(float(r["wall_s"]), float(r["rss_kb"]), float(r["sim_s"])) for r in csv.DictReader(open(sys.argv[1]))]
if len(rows) < 3:
    sys.exit("soak: too few samples (the run was shorter than two intervals)")
base = rows[1][1]
print(f"samples {len(rows)}; RSS after the first interval {base/1024:.1f} MB, max {max(r[1] for r in rows)/1024:.1f} MB, "
      f"last {rows[-1][1]/1024:.1f} MB (growth {(rows[-1][1]-base)/1024:+.1f} MB)")
q = max(2, len(rows) // 4)
def rate(a, b):
    return (b[2] - a[2]) / (b[0] - a[0]) if b[0] > a[0] else float("nan")
print(f"simulated s per wall s: first quarter {rate(rows[0], rows[q-1]):.1f}, last quarter {rate(rows[-q], rows[-1]):.1f}")
PY

#!/usr/bin/env bash
# hexafly_soak_figure draws both figures from a soak CSV (scripts/soak.sh's columns), and a
# malformed CSV is refused with status 2, naming the file, line and column, writing nothing.
set -euo pipefail
fig=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
printf 'wall_s,rss_kb,sim_s\n60,29000,2400\n120,29100,4900\n180,29000,7300\n' >"$d/s.csv"
"$fig" "$d/s.csv" "$d/fig" "test"
test -s "$d/fig_memory.png"
test -s "$d/fig_rate.png"
printf 'wall_s,rss_kb\n60,x\n' >"$d/bad.csv"
rc=0
"$fig" "$d/bad.csv" "$d/bad" 2>"$d/err" || rc=$?
test "$rc" -eq 2
grep -q "bad.csv:2: 'rss_kb' is not a number" "$d/err"
test ! -e "$d/bad_memory.png"
echo "soak figure: ok"

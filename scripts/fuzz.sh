#!/usr/bin/env bash
# Fuzzes hexafly's input readers with libFuzzer (clang, ASan + UBSan) in ./build-fuzz.
#
#   bash scripts/fuzz.sh [RUNS] [TARGET...]   RUNS executions per target (default 1000000);
#                                             targets: robot scenario motor_map cli recording (default all)
#
# Each target starts from its seed corpus (tests/fuzz/corpus/<target>) and grows a working
# corpus in build-fuzz/fuzz/<target> (its log: build-fuzz/fuzz/<target>.log); a crash, leak, hang (> 10 s) or sanitizer report stops it
# and leaves the input in build-fuzz/fuzz/<target>-artifacts/. Copy such an input to
# tests/fuzz/crashes/<target>/ (named after what it found): the normal suite replays it for ever.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
runs=${1:-1000000}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(robot scenario motor_map cli recording)
command -v clang++ >/dev/null || { echo "fuzz.sh: needs clang++ (apt-get install clang)" >&2; exit 2; }
CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXAFLY_FUZZ=ON \
  -DHEXAFLY_BUILD_TESTS=OFF -DHEXAFLY_BUILD_BENCH=OFF >/dev/null
ninja -C build-fuzz "${targets[@]/#/fuzz_}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
for t in "${targets[@]}"; do
  work=build-fuzz/fuzz/$t
  mkdir -p "$work" "$work-artifacts"
  echo "== fuzz_$t: $runs executions"
  build-fuzz/tests/fuzz/fuzz_$t -runs="$runs" -timeout=10 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$work-artifacts/" "$work" tests/fuzz/corpus/$t >"$work.log" 2>&1 || true
  grep -E "^(INFO: seed corpus|#[0-9]+[[:space:]]+(INITED|DONE))|^stat::|^Done|ERROR|SUMMARY" "$work.log" || true
  if compgen -G "$work-artifacts/*" >/dev/null; then
    echo "fuzz_$t: findings in $work-artifacts/" >&2
    exit 1
  fi
done

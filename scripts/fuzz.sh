#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz) with clang, ASan and UBSan in build/fuzz and runs each
# for a bounded time, printing its executions. A finding (crash, leak, undefined behaviour, timeout,
# an allocation over the memory limit) stops that harness and leaves its input in build/fuzz/findings.
#   scripts/fuzz.sh [SECONDS] [HARNESS...]   SECONDS per harness (default 60); harnesses: stl_parse,
#                                            scene_parse, checkpoint_frame, wall_mesh (default: all)
# Builds take /tmp/pfsph-build.lock, so two builds never share the machine's cores.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(stl_parse scene_parse checkpoint_frame wall_mesh)
scripts/install-deps.sh   # clang, libFuzzer and clang's OpenMP among them

build=build/fuzz
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
flock /tmp/pfsph-build.lock cmake -S . -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DPFSPH_BUILD_FUZZERS=ON -DPFSPH_BUILD_TESTS=OFF \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE >/dev/null  # Debug on purpose: CGAL and Eigen keep their assertions
flock /tmp/pfsph-build.lock cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"

# Inputs each harness starts from (read-only; new inputs go to build/fuzz/corpus/HARNESS).
seeds_of() {
  case $1 in
    stl_parse | wall_mesh | scene_parse) echo "tests/fuzz/seeds/$1 tests/reliability/corpus" ;;
    *) echo "tests/fuzz/seeds/$1" ;;
  esac
}
options_of() {
  case $1 in
    stl_parse) echo "-dict=tests/fuzz/stl.dict -max_len=4096" ;;
    wall_mesh) echo "-dict=tests/fuzz/stl.dict -max_len=2048" ;;  # CGAL repair: slow per input
    scene_parse) echo "-dict=tests/fuzz/scene.dict -max_len=4096" ;;
    checkpoint_frame) echo "-max_len=4096" ;;
  esac
}

status=0
printf '%-18s %12s %8s %10s  %s\n' harness executions seconds "exec/s" result
summary=""
for h in "${harnesses[@]}"; do
  mkdir -p "$build/corpus/$h" "$build/findings/$h"
  log="$build/fuzz_$h.log"
  # shellcheck disable=SC2046
  if ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 UBSAN_OPTIONS=print_stacktrace=1 \
     "$build/tests/fuzz/fuzz_$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
       -print_final_stats=1 -artifact_prefix="$build/findings/$h/" $(options_of "$h") \
       "$build/corpus/$h" $(seeds_of "$h") >"$log" 2>&1; then
    result=ok
  else
    result="FINDING (see $log and $build/findings/$h)"
    status=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  time=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  line=$(printf '%-18s %12s %8s %10s  %s' "$h" "${runs:-?}" "$seconds" "${time:-?}" "$result")
  echo "$line"
  summary+="$line"$'\n'
done
printf '%s' "$summary" >"$build/summary.txt"
exit $status

#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`: clang, ASan + UBSan) and runs each for a while.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]   (default 600 s, every target)
# Findings land in build/fuzz/findings/<target>/; the corpus grows in build/fuzz/corpus/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_rules fuzz_pddl fuzz_query fuzz_rdf fuzz_plan fuzz_planner fuzz_scenario)
command -v clang++ > /dev/null || apt-get install -y clang
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz --target "${targets[@]}"
for t in "${targets[@]}"; do
  mkdir -p "build/fuzz/corpus/$t" "build/fuzz/findings/$t"
  cp -n fuzz/corpus/"$t"/* "build/fuzz/corpus/$t/" 2> /dev/null || true
  echo "== $t for $seconds s"
  "build/fuzz/fuzz/$t" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="build/fuzz/findings/$t/" -print_final_stats=1 "build/fuzz/corpus/$t" \
    2>&1 | grep -E "^(#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::peak_rss|.*ERROR|.*SUMMARY|==.*==ERROR|artifact)" || true
  echo "   corpus: $(ls "build/fuzz/corpus/$t" | wc -l) inputs; findings: $(ls "build/fuzz/findings/$t" | wc -l)"
done

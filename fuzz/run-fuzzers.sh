#!/usr/bin/env bash
# `make fuzz`: every libFuzzer target of BUILD/fuzz for SECONDS each, from the
# seed corpus fuzz/make_seed_corpus.py writes (BUILD/fuzz/corpus, which keeps
# what earlier runs found), with each target's dictionary. Prints per target
# its executions per second and total executions.
#
# A finding (crash, sanitizer report, timeout, out-of-memory) stops
# libFuzzer and leaves its reproducer in BUILD/fuzz/artifacts/<target>/; its
# report is matched against fuzz/known-findings.txt: a known one (a crash
# whose fix is under way elsewhere) is listed and fuzzing goes on for the
# target's remaining time; any other fails the run, with its report.
#
#   fuzz/run-fuzzers.sh BUILD SECONDS [TARGET...]      (TARGET: e.g. gltf_importer)
# Longer runs: docs/reliability.md.
#
# With FUZZ_BUDGET=FILE (lines "target<TAB>executions", as fuzz/ci-budget.txt)
# each target instead runs that many executions with libFuzzer's -seed=1 from
# the seed corpus alone (a fresh folder, BUILD/fuzz/budget-corpus), so the run
# explores the same inputs on every machine and a failure replays anywhere;
# SECONDS is then only a cap per target. CI runs this (`make fuzz-ci`).
set -uo pipefail
build=${1:?usage: fuzz/run-fuzzers.sh BUILD SECONDS [TARGET...]}
seconds=${2:?usage: fuzz/run-fuzzers.sh BUILD SECONDS [TARGET...]}
shift 2
here="$(cd "$(dirname "$0")" && pwd)"
budget=${FUZZ_BUDGET:-}
corpus="$build/fuzz/corpus"
[ -n "$budget" ] && { corpus="$build/fuzz/budget-corpus"; rm -rf "$corpus"; }
logs="$build/fuzz/logs"
known="$here/known-findings.txt"
mkdir -p "$corpus" "$logs"
python3 "$here/make_seed_corpus.py" "$corpus" || exit 1

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for binary in "$build"/fuzz/*_fuzzer; do
    name=$(basename "$binary")
    targets+=("${name%_fuzzer}")
  done
fi

# The regular expressions of known-findings.txt for one target.
known_patterns() {
  grep -v '^#' "$known" 2>/dev/null | awk -F'\t' -v target="$1" '$1 == target && NF >= 2 { print $2 }'
}

# The line of a report that says what went wrong.
signature() {
  grep -m1 -E 'limner fuzz finding:|^SUMMARY: |ERROR: libFuzzer: (timeout|out-of-memory|deadly signal)' "$1" ||
    echo "(no report: $(head -c 200 "$1"))"
}

new_findings=0
summary=()
for target in "${targets[@]}"; do
  binary="$build/fuzz/${target}_fuzzer"
  artifacts="$build/fuzz/artifacts/$target"
  rm -rf "$artifacts" "$logs/$target".*.log
  mkdir -p "$artifacts"
  dict=()
  [ -f "$corpus/$target.dict" ] && dict=(-dict="$corpus/$target.dict")
  planned=""
  if [ -n "$budget" ]; then
    planned=$(awk -F'\t' -v t="$target" '$1 == t { print $2 }' "$budget")
    [ -n "$planned" ] || { echo "fuzzing failed: $budget gives no executions for $target"; exit 1; }
    echo "== fuzzing $target for $planned executions (seed 1, at most $seconds s)"
  else
    echo "== fuzzing $target for $seconds s"
  fi
  executions=0 known_count=0 new_count=0 round=0 began=$SECONDS
  declare -A listed=()
  while :; do
    remaining=$((seconds - (SECONDS - began)))
    [ $remaining -gt 0 ] && [ $round -lt 20 ] || break
    budget_options=()
    if [ -n "$planned" ]; then
      [ $executions -lt "$planned" ] || break
      budget_options=(-seed=$((round + 1)) -runs=$((planned - executions)))
    fi
    round=$((round + 1))
    log="$logs/$target.$round.log"
    # -timeout: an input slower than 25 s is a finding (a hang); -rss_limit_mb:
    # one that needs more than 2.5 GB is one (an allocation the checks let through).
    "$binary" "$corpus/$target" "${dict[@]}" -max_total_time="$remaining" -timeout=25 -rss_limit_mb=2560 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/" "${budget_options[@]}" >"$log" 2>&1
    status=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    [ -z "$runs" ] && runs=$(grep -E '^#[0-9]+' "$log" | tail -1 | sed -E 's/^#([0-9]+).*/\1/')
    executions=$((executions + ${runs:-0}))
    [ $status -eq 0 ] && break
    what=$(signature "$log")
    reproducer=$(grep -o "Test unit written to .*" "$log" | tail -1 | sed 's/Test unit written to //')
    matched=""
    while IFS= read -r pattern; do
      [ -n "$pattern" ] && grep -q -E -- "$pattern" "$log" && { matched="$pattern"; break; }
    done < <(known_patterns "$target")
    if [ -n "$matched" ]; then
      known_count=$((known_count + 1))
      if [ -z "${listed[$matched]:-}" ]; then
        echo "   known finding ($(grep -v '^#' "$known" | awk -F'\t' -v t="$target" -v p="$matched" '$1 == t && $2 == p { print $3 }')): ${reproducer:-?}"
      fi
      listed[$matched]=1
    else
      new_count=$((new_count + 1))
      echo "-- $target: a new finding: $what"
      echo "   reproducer: ${reproducer:-?} (replay: $binary FILE); the report ($log):"
      grep -v -E '^(INFO|MERGE|#[0-9]|  NEW_FUNC)' "$log" | head -n 80
      break
    fi
  done
  unset listed
  elapsed=$((SECONDS - began))
  per_second=$((executions / (elapsed > 0 ? elapsed : 1)))
  line=$(printf '%-20s %8s exec/s %10s executions in %4s s' "$target" "$per_second" "$executions" "$elapsed")
  [ -n "$planned" ] && [ $executions -lt "$planned" ] && [ $new_count -eq 0 ] &&
    line="$line  (stopped at the $seconds s cap, before its $planned)"
  [ $known_count -gt 0 ] && line="$line  ($known_count known findings)"
  [ $new_count -gt 0 ] && { line="$line  NEW FINDING"; new_findings=$((new_findings + new_count)); }
  echo "$line"
  summary+=("$line")
done

if [ -n "$budget" ]; then echo "== fuzzing summary (the executions of $budget, seed 1)"; else echo "== fuzzing summary ($seconds s per target)"; fi
printf '%s\n' "${summary[@]}"
if [ $new_findings -ne 0 ]; then
  echo "fuzzing failed: $new_findings new findings (reproducers in $build/fuzz/artifacts/)"
  exit 1
fi

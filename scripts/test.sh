#!/usr/bin/env bash
# Sets up, builds and runs the tests.
#   bash scripts/test.sh          the default set (everything not labelled `slow`)
#   bash scripts/test.sh --slow   the closed-loop runs (label `slow`)
#   bash scripts/test.sh --all    both
#   bash scripts/test.sh --ci     what CI runs (.ci/run): every stage in scripts/ci/ in order —
#                                 format check, Release build with -Werror, default tests, slow
#                                 tests, ASan+UBSan build and its default tests — then a table
#                                 of each stage's result and wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

if [ "${1:-}" = "--ci" ]; then
  export MCID_BUILD_DIR=build
  export MCID_JOBS="$(nproc)"
  # CPU seconds (user + system) of every finished child so far: a stage's CPU time does not depend
  # on how loaded the machine is, so CPU / cores estimates its wall time on an idle machine.
  cpu_file="$(mktemp)"
  trap 'rm -f "$cpu_file"' EXIT
  # (sets cpu_now; `times` must run in this shell, not in a $(...) subshell)
  children_cpu() {
    times >"$cpu_file"
    cpu_now=$(awk 'NR == 2 { s = 0; for (i = 1; i <= 2; ++i) { split($i, a, "m");
                   sub("s", "", a[2]); s += a[1] * 60 + a[2] } printf "%d", s }' "$cpu_file")
  }
  names=() results=() seconds=() cpus=()
  failed=0
  start_all=$SECONDS
  children_cpu
  cpu_all=$cpu_now
  for stage in scripts/ci/[0-9]*.sh; do
    name="$(basename "$stage" .sh)"
    name="${name#*-}"
    if [ -n "${MCID_CI_STAGES:-}" ] && [[ " $MCID_CI_STAGES " != *" $name "* ]]; then continue; fi
    echo "==== ci: $name ($stage)"
    start=$SECONDS
    children_cpu
    cpu=$cpu_now
    if bash "$stage"; then result=ok; else result=FAILED; failed=1; fi
    names+=("$name") results+=("$result") seconds+=($((SECONDS - start)))
    children_cpu
    cpus+=($((cpu_now - cpu)))
    echo "==== ci: $name $result in $((SECONDS - start)) s (CPU ${cpus[-1]} s)"
  done
  echo "==== ci summary ($(nproc) cores; CPU = user + system of the stage's processes)"
  printf '  %-20s %-7s %7s %7s\n' stage result "wall s" "CPU s"
  for i in "${!names[@]}"; do
    printf '  %-20s %-7s %7d %7d\n' "${names[$i]}" "${results[$i]}" "${seconds[$i]}" "${cpus[$i]}"
  done
  children_cpu
  printf '  %-20s %-7s %7d %7d\n' total "$([ $failed -eq 0 ] && echo ok || echo FAILED)" \
    $((SECONDS - start_all)) $((cpu_now - cpu_all))
  exit $failed
fi

bash scripts/build.sh
case "${1:-}" in
  --slow) sel=(-L slow) ;;
  --all)  sel=() ;;
  "")     sel=(-LE slow) ;;
  *)      echo "usage: bash scripts/test.sh [--slow|--all|--ci]" >&2; exit 2 ;;
esac
ctest --test-dir build "${sel[@]}" --output-on-failure -j"$(nproc)" --timeout 1500

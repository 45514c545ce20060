#!/usr/bin/env bash
# lint.sh clang-tidy|cppcheck BUILD_DIR — static analysis of the flight folders, zero findings.
# Suppressions are written in place (// NOLINT(check) or // cppcheck-suppress id) with a reason.
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
tool=$1 build=$2
FLIGHT_DIRS="common hal drivers estimation control modes can_protocol firmware"
# Flight sources compiled in the host build (hal/host is host-only; hal/cortexm is
# compiled by the board builds with -Werror and is included via cppcheck below).
sources=$(for d in $FLIGHT_DIRS; do find "$d" -name '*.cpp' -not -path 'hal/host/*'; done | sort)
case "$tool" in
  clang-tidy)
    [ -f "$build/compile_commands.json" ] || { echo "no $build/compile_commands.json"; exit 1; }
    files=$(for f in $sources; do grep -q "\"file\": \"$ROOT/$f\"" "$build/compile_commands.json" && echo "$f"; done)
    n=$(echo "$files" | grep -c . || true)
    echo "clang-tidy ($(clang-tidy --version | grep -o 'version [0-9.]*')) over $n flight sources"
    # shellcheck disable=SC2086
    echo "$files" | xargs -P "${ADCS_JOBS:-2}" -n 4 clang-tidy -p "$build" --quiet 2>&1 \
      | grep -vE '^[0-9]+ warnings? (and [0-9]+ errors? )?generated|^Suppressed|^Use -header-filter|^Use -system-headers' \
      | tee "$build/clang-tidy.log"
    if grep -qE 'warning:|error:' "$build/clang-tidy.log"; then
      echo "clang-tidy: findings above (fix, or suppress in place with a reason)"; exit 1
    fi
    echo "clang-tidy: 0 findings"
    ;;
  cppcheck)
    echo "$(cppcheck --version) over the flight folders"
    # shellcheck disable=SC2086
    cppcheck --std=c++17 --language=c++ --enable=warning,performance,portability \
      --inline-suppr --error-exitcode=1 --quiet -I "$ROOT" \
      --suppress=missingIncludeSystem -D__GNUC__ -DADCS_HOST=1 \
      $sources hal/cortexm/*.cpp 2>&1 | tee "$build/cppcheck.log"
    rc=${PIPESTATUS[0]}
    [ "$rc" = 0 ] && echo "cppcheck: 0 findings"
    exit "$rc"
    ;;
  *) echo "lint.sh: unknown tool $tool"; exit 2 ;;
esac

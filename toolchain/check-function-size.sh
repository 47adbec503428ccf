#!/usr/bin/env bash
# No function over 80 lines outside tests (clang-tidy's readability-function-size): every source of the
# libraries, modules and the program in BUILD_DIR's compile_commands.json (unity sources included: each
# is checked through them), headers of the tree through the sources that include them.
# Usage: toolchain/check-function-size.sh BUILD_DIR [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: $0 BUILD_DIR [JOBS]}
jobs=${2:-$(nproc)}
root=$(pwd)
[[ -f $build/compile_commands.json ]] || { echo "check-function-size: no $build/compile_commands.json"; exit 2; }
# The sources to check: every compiled file but the tests' and the fuzz targets'.
mapfile -t sources < <(grep -o '"file": *"[^"]*"' "$build/compile_commands.json" | sed 's/.*"file": *"//; s/"$//' |
  grep -vE '/tests/|CMakeFiles/(splkit_[a-z]+_tests|[A-Za-z]+Fuzz)\.dir/' | sort -u)
config='{Checks: "-*,readability-function-size", WarningsAsErrors: "*",
  CheckOptions: [{key: readability-function-size.LineThreshold, value: 80}]}'
out=$(mktemp)
trap 'rm -f "$out"' EXIT
printf '%s\n' "${sources[@]}" | xargs -P "$jobs" -n 4 clang-tidy -p "$build" --quiet --config="$config" \
  --header-filter="^$root/(framework|field|motion|perception|behaviour|teamcomm|modules)/" \
  --extra-arg=-Wno-unknown-warning-option >"$out" 2>/dev/null || true
if grep -q 'readability-function-size' "$out"; then
  grep -E 'readability-function-size|note: [0-9]+ lines including' "$out" | sort -u
  echo "check-function-size: functions over 80 lines (split them into named stages)"
  exit 1
fi
echo "check-function-size: ${#sources[@]} sources, no function over 80 lines"

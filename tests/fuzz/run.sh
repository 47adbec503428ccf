#!/usr/bin/env bash
# Runs every fuzz target for a bounded time from its seed corpus. Fails if any target finds a crash.
# Usage: tests/fuzz/run.sh BIN_DIR SECONDS
set -euo pipefail
bin=${1:?bin dir}
seconds=${2:-30}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for name in ConfigFuzz:config MethodCallFuzz:method_call GameControllerFuzz:gamecontroller TeamMessageFuzz:team_message; do
  target=${name%%:*}
  corpus=${name##*:}
  mkdir -p "$work/$corpus"
  cp "$here/corpus/$corpus"/* "$work/$corpus/" 2>/dev/null || true
  echo "fuzz: $target for ${seconds}s"
  if ! "$bin/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$work/" "$work/$corpus" > "$work/$target.log" 2>&1; then
    echo "fuzz: $target FAILED"; tail -40 "$work/$target.log"; status=1
    for a in "$work"/crash-* "$work"/leak-* "$work"/timeout-*; do [ -e "$a" ] && { echo "input:"; xxd "$a" | head -20; }; done
  else
    grep -E "stat::number_of_executed_units|Done" "$work/$target.log" | tail -2
  fi
done
exit $status

#!/usr/bin/env bash
# tests/bundle/test-bundle.sh BUNDLE.tar.gz SPLKIT_EXE
#
# The NAO V6 bundle from an empty folder (issue 20; docs/robot-bundle.md):
#   1. unpacks BUNDLE into an empty temporary folder;
#   2. every ELF file in it resolves each library it needs inside the bundle (the bundled loader's --list,
#      without /etc/ld.so.cache);
#   3. the launcher, run with an empty environment (env -i) from an empty folder, loads only the bundle's
#      libraries (LD_DEBUG=libs) and prints its version, also when LD_LIBRARY_PATH points at this machine's
#      libraries;
#   4. the bundled program, with an empty environment, drives a robot of `SPLKIT_EXE sim --serve-lola` (the
#      simulator's LoLA server, scenario stand, 5 s), and the simulator's summary.json says that robot's
#      LoLA client connected and answered.
# Prints what it checks; exits 0 when every check passes, 1 when one fails, 2 on bad arguments.
set -euo pipefail

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
usage() {
  echo "test-bundle.sh: $*" >&2
  echo "usage: tests/bundle/test-bundle.sh BUNDLE.tar.gz SPLKIT_EXE" >&2
  exit 2
}

[[ $# -eq 2 ]] || usage "two arguments expected, got $#"
bundle=$(readlink -f -- "$1" 2>/dev/null || true)
splkit=$(readlink -f -- "$2" 2>/dev/null || true)
[[ -n $bundle && -f $bundle ]] || usage "bundle '$1' does not exist (make bundle-v6 writes dist/splkit-nao-v6.tar.gz)"
[[ -n $splkit && -x $splkit ]] || usage "simulator program '$2' does not exist or is not executable"

work=$(mktemp -d "${TMPDIR:-/tmp}/splkit-bundle-test.XXXXXX")
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

mkdir "$work/unpacked" "$work/empty"
tar -xzf "$bundle" -C "$work/unpacked" || fail "cannot unpack '$bundle'"
root="$work/unpacked/splkit"
loader="$root/lib/ld-linux-x86-64.so.2"
launcher="$root/bin/splkit-robot"
for f in "$launcher" "$root/bin/splkit-robot.bin" "$loader"; do
  [[ -x $f ]] || fail "the bundle has no executable ${f#"$work/unpacked/"}"
done
for f in config/modules.yaml config/threads.yaml config/vision/ball_classifier.txt share/systemd/splkit-robot.service; do
  [[ -f $root/$f ]] || fail "the bundle has no $f"
done
echo "ok: unpacked into an empty folder: $(find "$root" -type f | wc -l) files"

is_elf() { [[ $(od -An -tx1 -N4 "$1" | tr -d ' \n') == 7f454c46 ]]; }

# 2. Each ELF file's libraries, as the bundled loader resolves them: every path must lie in the bundle.
check_closure() {
  local count=0 file listing name arrow path
  while IFS= read -r -d '' file; do
    is_elf "$file" || continue
    [[ $file == "$loader" ]] && continue # the loader needs nothing (statically linked)
    listing=$(env -i "$loader" --inhibit-cache --library-path "$root/lib" --list "$file" 2>&1) ||
      fail "the bundled loader cannot list ${file#"$root/"}: $listing"
    if grep -q 'not found' <<<"$listing"; then
      fail "${file#"$root/"} needs libraries the bundle lacks: $(grep 'not found' <<<"$listing" | tr -s '\t\n' ' ')"
    fi
    while read -r name arrow path _; do
      [[ $arrow == "=>" ]] || path=$name
      [[ $path == /* ]] || continue # linux-vdso.so.1, "statically linked"
      [[ $path == "$root/"* ]] || fail "${file#"$root/"} loads $path from outside the bundle"
    done <<<"$listing"
    count=$((count + 1))
  done < <(find "$root" -type f -print0)
  [[ $count -gt 0 ]] || fail "no ELF file found in the bundle"
  echo "ok: $count ELF files; every library they need resolves inside the bundle"
}

# The files the loader initialised for the program named $2 in LD_DEBUG=libs output $1 (one a line).
program_libraries() {
  awk -v program="$2" '
    /calling init: / { sub(/.*calling init: /, ""); loaded[$0] = 1; next }
    /initialize program: / {
      sub(/.*initialize program: /, "")
      if ($0 == program) { for (f in loaded) print f; found = 1 }
    }
    /transferring control: / { delete loaded }
    END { if (!found) exit 1 }' <<<"$1"
}

# 3. The launcher from an empty folder with an empty environment, and with the build machine's libraries
# offered through LD_LIBRARY_PATH (which the launcher must not follow).
check_launcher() {
  local out libs f
  out=$(cd "$work/empty" && env -i LD_DEBUG=libs "$launcher" --version 2>&1) ||
    fail "env -i $launcher --version failed: $out"
  libs=$(program_libraries "$out" "$launcher") || fail "LD_DEBUG shows no start of $launcher: $out"
  while IFS= read -r f; do
    [[ $f == "$root/"* ]] || fail "the launcher's program loaded $f from outside the bundle"
  done <<<"$libs"
  echo "ok: env -i bin/splkit-robot --version loads only the bundle's files: $(wc -l <<<"$libs") objects"
  out=$(cd "$work/empty" && env -i LD_DEBUG=libs LD_LIBRARY_PATH=/lib/x86_64-linux-gnu:/usr/lib/x86_64-linux-gnu \
    "$launcher" --version 2>&1) || fail "the launcher fails with LD_LIBRARY_PATH set: $out"
  libs=$(program_libraries "$out" "$launcher") || fail "LD_DEBUG shows no start of $launcher: $out"
  if grep -v "^$root/" <<<"$libs"; then fail "with LD_LIBRARY_PATH set, the program loads the files above"; fi
  echo "ok: LD_LIBRARY_PATH of this machine is ignored; version $(grep -v '^ *[0-9]*:' <<<"$out" | tail -n 1)"
}

# Waits (at most $2 s) for process $1 to end; its exit status, or 124 when it was still running.
wait_bounded() {
  local pid=$1 ticks=$(($2 * 10))
  while kill -0 "$pid" 2>/dev/null && [[ $ticks -gt 0 ]]; do
    sleep 0.1
    ticks=$((ticks - 1))
  done
  kill -0 "$pid" 2>/dev/null && return 124
  local status=0
  wait "$pid" || status=$?
  return "$status"
}

# The first socket team<T>-player1 the simulator opens in $1 (at most 60 s, while it runs).
wait_for_socket() {
  local dir=$1 sim=$2 ticks=600 sock=""
  while [[ -z $sock && $ticks -gt 0 ]]; do
    sock=$(find "$dir" -maxdepth 1 -type s -name 'team*-player1' | sort | head -n 1)
    [[ -n $sock ]] && break
    kill -0 "$sim" 2>/dev/null || fail "the simulator ended before it opened a LoLA socket: $(cat "$work/sim.log")"
    sleep 0.1
    ticks=$((ticks - 1))
  done
  [[ -n $sock ]] || fail "no socket team<T>-player1 appeared in $dir within 60 s: $(cat "$work/sim.log")"
  echo "$sock"
}

# The lola objects of summary.json ($1), printed; the status says whether one shows a LoLA client that
# connected and answered.
summary_lola() {
  if command -v jq >/dev/null; then
    jq -c '[.robots[]? | .lola?]' "$1" || return 1
    jq -e 'any(.robots[]?; (.lola | type == "object") and .lola.connected == true and (.lola.answers // 0) > 0)' \
      "$1" >/dev/null
  else
    python3 -c 'import json, sys
lola = [r.get("lola") for r in json.load(open(sys.argv[1])).get("robots", [])]
print(json.dumps(lola, separators=(",", ":")))
sys.exit(0 if any(isinstance(l, dict) and l.get("connected") is True and (l.get("answers") or 0) > 0 for l in lola) else 1)' "$1"
  fi
}

# 4. The bundled program against the simulator's LoLA server.
check_run() {
  if ! "$splkit" sim --help 2>&1 | grep -q -- '--serve-lola'; then
    fail "'$splkit sim' does not know --serve-lola: this simulator has no LoLA server yet (issue 20), so the bundled program cannot be run against it"
  fi
  local sockets="$work/lola" out="$work/sim-out" sim robot sock status=0 lola
  mkdir "$sockets"
  "$splkit" sim --serve-lola "$sockets" --scenario lola_stand --duration 5 --out "$out" >"$work/sim.log" 2>&1 &
  sim=$!
  pids+=("$sim")
  sock=$(wait_for_socket "$sockets" "$sim")
  (cd "$work/empty" && exec env -i "$launcher" --socket "$sock" --layer "$sock.yaml" --cameras none --clock body --udp-loopback) \
    >"$work/robot.log" 2>&1 &
  robot=$!
  pids+=("$robot")
  wait_bounded "$sim" 300 || status=$?
  [[ $status -ne 124 ]] || fail "the simulator did not end within 300 s: $(tail -n 20 "$work/sim.log")"
  [[ $status -eq 0 ]] || fail "the simulator exited with $status: $(tail -n 20 "$work/sim.log")"
  # The robot ends with its body (the socket closes); SIGTERM is its orderly stop otherwise.
  kill -TERM "$robot" 2>/dev/null || true
  status=0
  wait_bounded "$robot" 10 || status=$?
  echo "ok: simulator ended; the robot process ended with status $status"
  [[ -f $out/summary.json ]] || fail "the simulator wrote no $out/summary.json"
  lola=$(summary_lola "$out/summary.json") ||
    fail "summary.json shows no robot whose LoLA client connected and answered (lola: ${lola:-none}); robot log: $(tail -n 20 "$work/robot.log")"
  echo "ok: the bundled program drove ${sock##*/} over LoLA: $lola"
}

check_closure
check_launcher
check_run
echo "bundle test passed"

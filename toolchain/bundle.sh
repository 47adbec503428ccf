#!/usr/bin/env bash
# toolchain/bundle.sh BUILD_DIR OUT.tar.gz
#
# Stages the NAO V6 bundle (docs/robot-bundle.md): BUILD_DIR/bin/splkit-robot, every shared library it
# loads (the C library and its loader included), the configuration the robot reads, the systemd user unit
# and a launcher, then packs them as OUT.tar.gz with one top folder, splkit/.
#
# Why everything, glibc too: the stock NAO OS 2.8 has a 32-bit (i686) userland on a 64-bit kernel, so it
# holds no x86_64 library at all, not even a loader (docs/robot-bundle.md says where that comes from). The
# launcher runs the program through the bundled loader with the bundled library folder and without
# /etc/ld.so.cache, so nothing of the robot's system is ever picked up.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)

die() {
  echo "bundle.sh: $*" >&2
  exit 2
}

[[ $# -eq 2 ]] || die "usage: toolchain/bundle.sh BUILD_DIR OUT.tar.gz"
build_dir=$1
out=$2
program="$build_dir/bin/splkit-robot"
[[ -d $build_dir ]] || die "build folder '$build_dir' does not exist (run: cmake --preset nao-v6 && cmake --build --preset nao-v6 --target splkit-robot)"
[[ -f $program ]] || die "'$program' does not exist: build the target splkit-robot in '$build_dir' first"
[[ $out == *.tar.gz ]] || die "output '$out' must end in .tar.gz"
for tool in readelf strip tar gzip; do
  command -v "$tool" >/dev/null || die "'$tool' is not installed (binutils, tar, gzip)"
done

# The program must be a 64-bit x86 ELF executable: the NAO V6's Atom E3845 runs x86_64 code.
header=$(readelf -h "$program" 2>/dev/null) || die "'$program' is not an ELF file"
grep -q 'Class:[[:space:]]*ELF64' <<<"$header" || die "'$program' is not a 64-bit ELF file"
grep -q 'Machine:[[:space:]]*Advanced Micro Devices X86-64' <<<"$header" || die "'$program' is not an x86-64 program"

# The loader the program was linked for (PT_INTERP), which is also the one that lists its libraries.
interp=$(readelf -l "$program" | sed -n 's/.*Requesting program interpreter: \(.*\)]$/\1/p')
[[ -n $interp && -x $interp ]] || die "'$program' names no usable program interpreter ('$interp')"
loader_name=$(basename "$interp")

# The highest symbol version of family $2 (GLIBC, GLIBCXX) that ELF file $1 needs.
highest_versions() {
  readelf -V "$1" | grep -oE "\b$2_[0-9]+(\.[0-9]+)*\b" | sort -uV | tail -n 1
}

stage=$(mktemp -d "${TMPDIR:-/tmp}/splkit-bundle.XXXXXX")
trap 'rm -rf "$stage"' EXIT
root="$stage/splkit"
mkdir -p "$root/bin" "$root/lib" "$root/config" "$root/share/systemd"

# Every library the loader resolves for the program, transitively (the loader's --list, which is what ldd
# prints), from a clean environment so no LD_LIBRARY_PATH of the build can slip in. Each is copied under
# the name the program asks for, its symbolic links followed.
listing=$(env -i "$interp" --list "$program") || die "the loader could not list the libraries of '$program'"
if grep -q 'not found' <<<"$listing"; then
  die "libraries of '$program' are missing on this machine: $(grep 'not found' <<<"$listing" | tr -s '\t\n' ' ')"
fi
manifest_libs=()
while read -r name arrow path _; do
  case $name in linux-vdso.so.* | linux-gate.so.*) continue ;; esac
  if [[ $arrow != "=>" ]]; then path=$name; fi # the loader's own line: "/lib64/ld-linux-x86-64.so.2 (0x...)"
  [[ $path == /* ]] || continue
  soname=$(basename "$name")
  [[ $path == "$interp" || $soname == "$loader_name" ]] && soname=$loader_name
  cp -L "$path" "$root/lib/$soname"
  manifest_libs+=("$soname $(readlink -f "$path")")
done <<<"$listing"
[[ -f "$root/lib/$loader_name" ]] || cp -L "$interp" "$root/lib/$loader_name"

cp "$program" "$root/bin/splkit-robot.bin"
# Strip the copies only (the build's binary keeps its symbols for debugging).
strip --strip-unneeded "$root/bin/splkit-robot.bin" "$root/lib/"*
chmod 0755 "$root/bin/splkit-robot.bin" "$root/lib/$loader_name"

# The configuration the robot reads: modules, threads, robot models, fields, the ball classifier.
# Scenarios, benchmark and AHP files, and the real images' split, are the simulator's and stay out.
cp "$repo/config/modules.yaml" "$repo/config/robot.yaml" "$repo/config/"threads*.yaml "$root/config/"
cp -r "$repo/config/robots" "$repo/config/fields" "$root/config/"
mkdir -p "$root/config/vision"
cp "$repo/config/vision/ball_classifier.txt" "$root/config/vision/"
cp "$here/splkit-robot.service" "$root/share/systemd/"

# The launcher. --inhibit-cache: the robot's /etc/ld.so.cache lists its own (32-bit) libraries, which are
# never what this program wants. --library-path replaces LD_LIBRARY_PATH, so the caller's does not count.
# --argv0 (glibc 2.33 and later) keeps the program's name in its messages.
argv0_option=""
if "$root/lib/$loader_name" --help 2>/dev/null | grep -q -- '--argv0'; then
  # shellcheck disable=SC2016 # $here is the launcher's, expanded when it runs
  argv0_option='--argv0 "$here/bin/splkit-robot" '
fi
cat >"$root/bin/splkit-robot" <<EOF
#!/bin/sh
# The splkit robot program, through the bundle's own loader and libraries (docs/robot-bundle.md).
# Only shell built-ins before the exec: nothing of the robot's system is run on the way.
case \$0 in */*) self=\$0 ;; *) self=\$(command -v -- "\$0") ;; esac
here=\$(cd "\${self%/*}/.." && pwd -P) || exit 127
exec "\$here/lib/$loader_name" --inhibit-cache --library-path "\$here/lib" ${argv0_option}"\$here/bin/splkit-robot.bin" "\$@"
EOF
chmod 0755 "$root/bin/splkit-robot"

{
  echo "splkit NAO V6 bundle"
  echo "commit: $(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "program: bin/splkit-robot.bin, from $program"
  echo "C library: $(env -i "$root/lib/$loader_name" --version 2>/dev/null | head -n 1)"
  # What the program asks of the C and C++ libraries (their highest symbol versions) and the oldest
  # kernel the bundled C library runs on (its ABI note).
  echo "program needs: $(highest_versions "$program" GLIBC) $(highest_versions "$program" GLIBCXX)"
  echo "kernel: Linux $(readelf -n "$root/lib/libc.so.6" | sed -n 's/.*OS: Linux, ABI: \([0-9.]*\).*/\1/p') or later"
  echo "libraries (bundled name, copied from):"
  printf '  %s\n' "${manifest_libs[@]}"
} >"$root/MANIFEST.txt"

# A reproducible archive: sorted names, no owners, one fixed time, gzip without a timestamp.
mkdir -p "$(dirname "$out")"
epoch=${SOURCE_DATE_EPOCH:-$(git -C "$repo" log -1 --format=%ct 2>/dev/null || echo 0)}
tar --sort=name --owner=0 --group=0 --numeric-owner --mtime="@$epoch" -C "$stage" -cf - splkit |
  gzip -9n >"$out.tmp"
mv "$out.tmp" "$out"

unpacked=$(du -sk --apparent-size "$root" | cut -f1)
packed=$(($(stat -c %s "$out") / 1024))
echo "bundle.sh: wrote $out (${packed} KiB; ${unpacked} KiB unpacked, ${#manifest_libs[@]} libraries)"

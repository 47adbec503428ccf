#!/usr/bin/env bash
# The include rules of DESIGN.md ("Layers"), checked on every file git tracks: which folder may include
# which, that only the simulator includes Bullet, and that nothing the robot runs includes the simulator
# or the splkit program. Prints each breach as file:line and exits 1 if there is any.
set -euo pipefail
cd "$(dirname "$0")/.."

# folder -> the project folders its files may include (besides their own and the standard library)
declare -A allowed=(
  [framework]="framework"
  [field]="field"
  [teamcomm]="teamcomm"
  [motion]="motion"
  [perception]="perception field"
  [behaviour]="behaviour teamcomm field"
  [modules]="framework field motion perception behaviour teamcomm modules"
)
status=0
breach() {
  echo "check-layers: $1"
  status=1
}

for folder in "${!allowed[@]}"; do
  while IFS= read -r hit; do
    file=${hit%%:*}
    rest=${hit#*:}
    line=${rest%%:*}
    target=$(sed -E 's/.*#include "([^/"]+)\/.*/\1/' <<<"$rest")
    ok=0
    for a in ${allowed[$folder]}; do [[ $target == "$a" ]] && ok=1; done
    # framework/Random.h and framework/Fields.h are header-only, standard library only: the one seeded
    # generator (a seed means the same everywhere) and the one way a parameter struct declares its fields.
    [[ $rest == *'#include "framework/Random.h"'* || $rest == *'#include "framework/Fields.h"'* ]] && ok=1
    ((ok)) || breach "$file:$line: $folder/ may not include $target/ (DESIGN.md, Layers)"
  done < <(git ls-files "$folder/*.h" "$folder/*.cpp" | xargs -r grep -nE '^#include "[^/"]+/' || true)
done

# The robot's side of modules/ (all but sim/ and app/) includes neither the simulator nor the program;
# the simulator does not include the program.
while IFS= read -r hit; do
  breach "${hit%%:*}:$(cut -d: -f2 <<<"$hit"): what the robot runs may not include the simulator or the splkit program"
done < <(git ls-files 'modules/*.h' 'modules/*.cpp' | grep -vE '^modules/(sim|app)/' |
  xargs -r grep -nE '^#include "modules/(sim|app)/' || true)
while IFS= read -r hit; do
  breach "${hit%%:*}:$(cut -d: -f2 <<<"$hit"): the simulator may not include the splkit program"
done < <(git ls-files 'modules/sim/*.h' 'modules/sim/*.cpp' | xargs -r grep -nE '^#include "modules/app/' || true)

# Bullet only in the simulator (and its tests); OpenCV not in framework/, field/, motion/, behaviour/,
# teamcomm/.
while IFS= read -r hit; do
  breach "${hit%%:*}:$(cut -d: -f2 <<<"$hit"): only modules/sim may include Bullet"
done < <(git ls-files '*.h' '*.cpp' | grep -vE '^(modules/sim|tests/unit/modules/sim)/' |
  xargs -r grep -nE '^#include <(bt[A-Z]|Bullet|LinearMath/)' || true)
while IFS= read -r hit; do
  breach "${hit%%:*}:$(cut -d: -f2 <<<"$hit"): OpenCV belongs to perception and the tools"
done < <(git ls-files 'framework/*' 'field/*' 'motion/*' 'behaviour/*' 'teamcomm/*' |
  grep -E '\.(h|cpp)$' | xargs -r grep -nE '^#include <opencv' || true)

# A module's ports name their keys through the domain's declared keys (modules/*/*Keys.h), never by a
# string of their own (the benchmarks' synthetic modules in modules/app aside).
while IFS= read -r hit; do
  breach "${hit%%:*}:$(cut -d: -f2 <<<"$hit"): a port names its key by a declared key (keys::...), not a string"
done < <(git ls-files 'modules/*.h' 'modules/*.cpp' | grep -v '^modules/app/' | xargs -r grep -nE '(Input|Output)<[^;]*\{this, "' || true)

if ((status == 0)); then echo "check-layers: every include keeps to its layer"; fi
exit $status

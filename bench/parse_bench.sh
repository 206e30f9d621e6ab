#!/usr/bin/env bash
# Parse benchmarks (issue 8): a scene evaluated by `snell check` and parsed by POV-Ray 3.7, side
# by side in one run. Prints the median wall time, CPU time and peak RSS of each over RUNS runs,
# and their ratios; POV-Ray's own "Parse Time" line too.
# Usage: bench/parse_bench.sh BUILD_DIR RUNS SCENE [NAME=VALUE ...]
#   bench/parse_bench.sh build/release 3 bench/sphereflake.pov Depth=6
#   bench/parse_bench.sh build/release 3 bench/sphereflake.pov Depth=6 Textured=1
#   bench/parse_bench.sh build/release 3 bench/macros.pov Calls=100000
# Scenes may include POV-Ray's own include files (/usr/share/povray-3.7/include).
set -euo pipefail
build=${1:?build dir}
runs=${2:?runs}
scene=$(cd "$(dirname "${3:?scene}")" && pwd)/$(basename "$3")
shift 3
snell="$build/snell"
incl=/usr/share/povray-3.7/include
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sdecl=(); pdecl=()
for d in "$@"; do sdecl+=(--declare "$d"); pdecl+=("Declare=$d"); done

median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }

measure() {  # label, command...: appends "seconds kilobytes" lines to $tmp/label
    local label=$1; shift
    for _ in $(seq "$runs"); do
        /usr/bin/time -f "%e %M %U %S" -o "$tmp/t" "$@" >/dev/null 2>"$tmp/err" || {
            echo "$label failed:"; cat "$tmp/err"; exit 1; }
        cat "$tmp/t" >> "$tmp/$label"
        [ "$label" = povray ] && grep -a "Parse Time" "$tmp/err" | tail -1 >> "$tmp/povparse" || true
    done
}

measure snell "$snell" check "$scene" -L "$incl" "${sdecl[@]}"
# POV-Ray: parse plus a 1x1 render, display off; its own "Parse Time" line is recorded too.
measure povray povray "+I$scene" "${pdecl[@]}" "+L$incl" +W1 +H1 -D -GA +GS +WT2 "+O$tmp/p.png"

st=$(cut -d' ' -f1 "$tmp/snell" | median); sm=$(cut -d' ' -f2 "$tmp/snell" | median)
pt=$(cut -d' ' -f1 "$tmp/povray" | median); pm=$(cut -d' ' -f2 "$tmp/povray" | median)
# CPU seconds (user + system): steadier than wall time on a shared machine.
sc=$(awk '{print $3 + $4}' "$tmp/snell" | median); pc=$(awk '{print $3 + $4}' "$tmp/povray" | median)
echo "$(basename "$scene") $*, $runs runs each (medians)"
printf "  snell check : %8.3f s wall %8.3f s CPU %8.1f MB peak\n" "$st" "$sc" "$(echo "$sm/1024" | bc -l)"
printf "  povray      : %8.3f s wall %8.3f s CPU %8.1f MB peak (parse + 1x1 render)\n" "$pt" "$pc" "$(echo "$pm/1024" | bc -l)"
[ -s "$tmp/povparse" ] && echo "  povray's own report: $(tail -1 "$tmp/povparse" | tr -s ' ')"
printf "  ratio povray/snell: %.1fx wall, %.1fx CPU\n" "$(echo "$pt/$st" | bc -l)" "$(echo "$pc/$sc" | bc -l)"

#!/usr/bin/env bash
# Issue 2's parse benchmark: the recursive-macro sphereflake (depth 6: 597,871 spheres),
# evaluated by `snell check` and parsed by POV-Ray 3.7, side by side in one run.
# Prints the median wall time and peak RSS of each over RUNS runs, and their ratio.
# Usage: bench/parse_sphereflake.sh [BUILD_DIR] [DEPTH] [RUNS]
set -euo pipefail
build=${1:-build/release}
depth=${2:-6}
runs=${3:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
scene="$root/bench/sphereflake.pov"
snell="$build/snell"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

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

measure snell "$snell" check "$scene" --declare "Depth=$depth"
# POV-Ray: parse plus a 1x1 render, display off; its own "Parse Time" line is recorded too.
measure povray povray "+I$scene" "Declare=Depth=$depth" +W1 +H1 -D -GA +GS +WT2 "+O$tmp/p.png"

st=$(cut -d' ' -f1 "$tmp/snell" | median); sm=$(cut -d' ' -f2 "$tmp/snell" | median)
pt=$(cut -d' ' -f1 "$tmp/povray" | median); pm=$(cut -d' ' -f2 "$tmp/povray" | median)
# CPU seconds (user + system): steadier than wall time on a shared machine.
sc=$(awk '{print $3 + $4}' "$tmp/snell" | median); pc=$(awk '{print $3 + $4}' "$tmp/povray" | median)
echo "sphereflake depth $depth, $runs runs each (medians)"
printf "  snell check : %8.3f s wall %8.3f s CPU %8.1f MB peak\n" "$st" "$sc" "$(echo "$sm/1024" | bc -l)"
printf "  povray      : %8.3f s wall %8.3f s CPU %8.1f MB peak (parse + 1x1 render)\n" "$pt" "$pc" "$(echo "$pm/1024" | bc -l)"
[ -s "$tmp/povparse" ] && echo "  povray's own report: $(tail -1 "$tmp/povparse" | tr -s ' ')"
printf "  ratio povray/snell: %.1fx wall, %.1fx CPU\n" "$(echo "$pt/$st" | bc -l)" "$(echo "$pc/$sc" | bc -l)"
# Peak memory per sphere (1 + 9 + ... + 9^depth of them), process baseline included.
spheres=$(( (9 ** (depth + 1) - 1) / 8 ))
printf "  peak per sphere (%d spheres): snell %.0f B, povray %.0f B\n" "$spheres" \
    "$(echo "$sm*1024/$spheres" | bc -l)" "$(echo "$pm*1024/$spheres" | bc -l)"

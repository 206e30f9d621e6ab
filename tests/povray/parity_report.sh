#!/usr/bin/env bash
# Prints the POV-Ray parity numbers of every scene in tests/povray/scenes.txt as a Markdown
# table (the ctest suite asserts them; this is for notes and reviews).
#   tests/povray/parity_report.sh [SNELL_BINARY] [OUT_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
snell="${1:-build/ci/snell}"
out="${2:-$(mktemp -d)}"
export HOME="${out}/home"
mkdir -p "$HOME"
field() { sed -n "s/^  \"$1\": \\([^,]*\\),\\{0,1\\}$/\\1/p" <<<"$2"; }
echo "| scene | PSNR dB | within 2/255 | within 1/255 | max diff | SSIM | masked px | snell s | povray s |"
echo "|---|---|---|---|---|---|---|---|---|"
grep -v '^[[:space:]]*\(#\|$\)' "$here/scenes.txt" | while read -r line; do
    spec="${line%%|*}"
    read -r name fields <<<"$spec"
    masks=()
    for f in $fields; do
        case "$f" in mask=*) masks+=(--mask "${f#mask=}") ;; esac
    done
    if json="$("$snell" compare "$here/scenes/$name.pov" -w 160 -h 120 --aa off --threads 2 \
            -o "$out/$name" --json "${masks[@]}" 2>/dev/null)"; then
        printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$name" \
            "$(field psnr "$json")" "$(field within2 "$json")" "$(field within1 "$json")" \
            "$(field max_diff_8bit "$json")" "$(field ssim "$json")" \
            "$(field masked_pixels "$json")" "$(field snell_seconds "$json")" \
            "$(field povray_seconds "$json")"
    else
        echo "| $name | compare failed | | | | | | | |"
    fi
done

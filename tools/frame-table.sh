#!/usr/bin/env bash
# The frame-rate table of docs/frame-time.md: every screen of the talk (and the crowd of
# 10,000) timed by `kaiten shot --timing` with the GPU wait, by two builds side by side in one
# run, each screen by BEFORE then AFTER, so both see the same machine state.
#   tools/frame-table.sh BEFORE_BIN AFTER_BIN [SIZE] [FRAMES] [PRESENTER_SIZE]
# With PRESENTER_SIZE the presenter's window is open too and each frame draws both windows.
# Prints a markdown table (median ms with the GPU wait, fps, ratio). WGPU_BACKEND=gl|vulkan
# picks the software rasteriser's path.
set -euo pipefail
before="$1"; after="$2"; size="${3:-1280x720}"; frames="${4:-120}"
presenter=()
[ -n "${5:-}" ] && presenter=(--view presenter --presenter-size "$5")
# The screens in the talk's order, as the binary lists them for an unknown id.
ids=$("$after" shot --demo none --out /dev/null 2>&1 | sed -n 's/.*demos: //p' | tr -d ',' || true)
median() { # BIN ID [KEYS]: the "with the GPU wait median N ms" figure
  local keys=()
  [ -n "${3:-}" ] && keys=(--keys "$3")
  "$1" shot --demo "$2" "${keys[@]}" --frames "$frames" --timing --size "$size" "${presenter[@]}" \
    --out /tmp/frame-table.png 2>/dev/null | sed -n 's/.*with the GPU wait median \([0-9.]*\) ms.*/\1/p'
}
echo "| screen | before: ms | fps | after: ms | fps | before / after |"
echo "|---|---|---|---|---|---|"
row() { # NAME ID [KEYS]
  local b a
  b=$(median "$before" "$2" "${3:-}"); a=$(median "$after" "$2" "${3:-}")
  awk -v n="$1" -v b="$b" -v a="$a" 'BEGIN { printf "| `%s` | %.1f | %.1f | %.1f | %.1f | %.2f× |\n", n, b, 1000/b, a, 1000/a, b/a }'
}
for id in $ids; do row "$id" "$id"; done
row "fk-speed, crowd of 10,000" fk-speed C,CloseBracket

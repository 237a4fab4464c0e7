#!/usr/bin/env bash
# The window's own frame rate under a display (Xvfb): opens `kaiten` at WxH, walks the talk
# with the Right key, and after each screen has run for a while crops the status line (its
# fps figure) into one labelled image to read: OUT.png (default window-fps-WxH.png).
#   DISPLAY=:99 tools/window-fps.sh [WxH] [OUT.png]
# Needs xdotool and imagemagick; KAITEN picks the binary (default: release). Settings go to a
# temporary folder, so the run starts as a fresh install would (English, not stage mode).
set -euo pipefail
cd "$(dirname "$0")/.."
kaiten="${KAITEN:-target/release/kaiten}"
size="${1:-1280x720}"; out="${2:-window-fps-$size.png}"
w="${size%x*}"; h="${size#*x}"
tmp=$(mktemp -d)
KAITEN_CONFIG_DIR="$tmp" "$kaiten" --lang en >"$tmp/log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in $(seq 50); do
  wid=$(xdotool search --name '^kaiten' 2>/dev/null | head -1) && [ -n "$wid" ] && break
  sleep 0.2
done
xdotool windowsize "$wid" "$w" "$h"
xdotool windowfocus "$wid"
ids=$("$kaiten" shot --demo none --out /dev/null 2>&1 | sed -n 's/.*demos: //p' | tr -d ',' || true)
crops=()
for id in $ids; do
  # A demo opens with its 4 s title card; Space takes it away. Then 3 s for the fps to settle.
  sleep 0.5; xdotool key space; sleep 3
  import -window "$wid" "$tmp/full.png"
  convert "$tmp/full.png" -gravity SouthWest -crop 260x24+0+0 +repage \
    -background white -fill black label:"$id" +swap -append "$tmp/$id.png"
  crops+=("$tmp/$id.png")
  xdotool key Right
done
convert "${crops[@]}" -append "$out"
grep "first frame" "$tmp/log" || true
echo "$out"

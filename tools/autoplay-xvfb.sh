#!/usr/bin/env bash
# The window's autoplay (F5) driven under a virtual display: starts Xvfb, opens `kaiten` on a
# demo, and takes screenshots of the whole screen before F5, twice while the script plays,
# just after a click on the 3D view (or a key) hands control back, and a while later; then
# says how many pixels changed
# between each pair (ImageMagick's `compare -metric AE`, a pixel counted when it moved more
# than 2 % of full scale).
#   tools/autoplay-xvfb.sh [DEMO] [OUT_DIR]      (default: composition, autoplay-shots/)
# Needs Xvfb, xdotool and imagemagick (Debian: xvfb xdotool imagemagick). KAITEN picks the
# binary (default: release), DISPLAY_NUM the display (default :99), HAND_BACK what hands back:
# `click` (default: a left click in the middle of the 3D view) or an xdotool key name (h hides
# the panels, leaving the view alone).
# Settings go to a temporary folder, so the run starts as a fresh install would.
set -euo pipefail
cd "$(dirname "$0")/.."
kaiten="${KAITEN:-target/release/kaiten}"
demo="${1:-composition}"; out="${2:-autoplay-shots}"
display="${DISPLAY_NUM:-:99}"; hand_back="${HAND_BACK:-click}"
mkdir -p "$out"
tmp=$(mktemp -d)
Xvfb "$display" -screen 0 1280x720x24 -nolisten tcp >"$tmp/xvfb.log" 2>&1 &
xvfb=$!
pid=""
trap 'kill $pid $xvfb 2>/dev/null; rm -rf "$tmp"' EXIT
export DISPLAY="$display"
for _ in $(seq 50); do xdpyinfo >/dev/null 2>&1 && break; sleep 0.1; done
KAITEN_CONFIG_DIR="$tmp" "$kaiten" --demo "$demo" --lang en >"$tmp/log" 2>&1 &
pid=$!
wid=""
for _ in $(seq 100); do
  wid=$(xdotool search --name '^kaiten' 2>/dev/null | head -1 || true)
  [ -n "$wid" ] && break
  sleep 0.2
done
[ -n "$wid" ] || { echo "no kaiten window appeared; its log:" >&2; cat "$tmp/log" >&2; exit 1; }
xdotool windowsize "$wid" 1280 720
xdotool windowfocus "$wid"
shot() { import -window root "$out/$1.png"; echo "$out/$1.png"; }
# The demo's title card is up for its first 4 s of the frame clock (longer on a slow machine,
# whose frames each advance it at most 0.25 s); then the demo stands still until F5.
sleep 12; shot 1-before
xdotool key F5
sleep 3; shot 2-playing
sleep 2; shot 3-playing-later
if [ "$hand_back" = click ]; then
  # The middle of the 3D view: the window's middle, a little left of it (the readouts' panel
  # is on the right).
  xdotool mousemove --window "$wid" 570 400 click 1
else
  xdotool key "$hand_back"
fi
sleep 1; shot 4-handed-back
sleep 3; shot 5-handed-back-later
changed() {
  local n
  n=$(compare -metric AE -fuzz 2% "$out/$1.png" "$out/$2.png" null: 2>&1 || true)
  echo "$1 -> $2: $n pixels changed"
}
changed 1-before 2-playing
changed 2-playing 3-playing-later
changed 4-handed-back 5-handed-back-later

#!/usr/bin/env bash
# The title cards as the audience sees them: the window under Xvfb walked with the arrow keys,
# one screenshot a screen shortly after it opens (its card up), in the language given.
#   tools/card-shots.sh ja|en OUTDIR [WxH]
# Needs Xvfb, xdotool and ffmpeg (x11grab); KAITEN picks the binary (default: release).
# Settings go to a temporary home so the user's are not touched.
set -euo pipefail
lang=${1:?ja or en}; out=${2:?output folder}; size=${3:-1920x1080}
bin=${KAITEN:-target/release/kaiten}
mkdir -p "$out"
home=$(mktemp -d); display=:$((200 + RANDOM % 50))
Xvfb "$display" -screen 0 "${size}x24" >/dev/null 2>&1 & xvfb=$!
trap 'kill $app $xvfb 2>/dev/null || true; rm -rf "$home"' EXIT
sleep 1
export DISPLAY=$display
HOME=$home XDG_CONFIG_HOME=$home "$bin" --stage --lang "$lang" >/dev/null 2>&1 & app=$!
for _ in $(seq 100); do
  wid=$(xdotool search --name '^kaiten' 2>/dev/null | head -1) && [ -n "$wid" ] && break
  sleep 0.2
done
xdotool windowsize "$wid" "${size%x*}" "${size#*x}"
xdotool windowfocus "$wid"
# The claims are measured in the background when the app starts: give them time.
sleep "${KAITEN_MEASURE_SECS:-20}"
xdotool key Home
for i in $(seq -w 1 24); do
  sleep 1.2
  ffmpeg -loglevel error -y -f x11grab -video_size "$size" -i "$display" -frames:v 1 "$out/$i.png"
  xdotool key Right
done

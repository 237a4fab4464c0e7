#!/usr/bin/env bash
# Times the whole talk's backup set as README measures it: `kaiten record --all DIR --format mp4`
# at 1280x720 and 30 fps, under /usr/bin/time -v; then prints the wall and CPU time, the peak
# memory, the files made and their total size, and each file's codec and duration as ffprobe
# reads them. Builds nothing: run `cargo build --release` first, on a quiet machine.
#   tools/record-set-timing.sh [DIR]        (default: backup/; its old files are removed)
# KAITEN picks the binary (default: target/release/kaiten); SIZE the frame size (default
# 1280x720); REC_SECONDS, if set, caps every recording's length (a quick check of the script,
# not the measurement). Needs ffprobe (Debian: ffmpeg).
set -euo pipefail
cd "$(dirname "$0")/.."
kaiten="${KAITEN:-target/release/kaiten}"
dir="${1:-backup}"
size="${SIZE:-1280x720}"
[ -x "$kaiten" ] || { echo "$kaiten: not built (cargo build --release)" >&2; exit 1; }
command -v ffprobe >/dev/null || { echo "ffprobe not found (Debian: ffmpeg)" >&2; exit 1; }
mkdir -p "$dir"
rm -f "$dir"/*.mp4
extra=()
[ -n "${REC_SECONDS:-}" ] && extra=(--seconds "$REC_SECONDS")
log=$(mktemp)
trap 'rm -f "$log"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/time -v "$kaiten" record --all "$dir" --format mp4 --size "$size" --fps 30 \
    "${extra[@]}" 2>"$log" >/dev/null || { cat "$log" >&2; exit 1; }
field() { grep -F "$1" "$log" | sed 's/.*: //'; }
user=$(field "User time (seconds)")
sys=$(field "System time (seconds)")
files=("$dir"/*.mp4)
bytes=$(cat "${files[@]}" | wc -c)
echo "wall:      $(field "Elapsed (wall clock) time")"
echo "CPU:       $(echo "$user + $sys" | bc) s (user $user s, system $sys s)"
echo "peak RSS:  $(( $(field "Maximum resident set size (kbytes)") / 1024 )) MiB"
echo "files:     ${#files[@]}"
echo "size:      $bytes bytes ($(awk "BEGIN { printf \"%.1f\", $bytes / 1e6 }") MB)"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-24s %-6s %10s %12s\n' file codec duration bytes
for f in "${files[@]}"; do
    codec=$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of csv=p=0 "$f")
    secs=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$f")
    printf '%-24s %-6s %9.3f s %12d\n' "$(basename "$f")" "$codec" "$secs" "$(wc -c <"$f")"
done

#!/usr/bin/env bash
# kaiten's readers beside the bvh_anim 0.4 crate's BVH parser, in one run on the same files:
#
#   tools/readers-vs-bvh-anim.sh [RUNS]       (default 5 runs of each, medians printed)
#
# Makes in /tmp (never in the repo) a 57 MB BVH of 59,295 frames: the shared CMU dance
# (cmu_05_06_dance.bvh, 885 frames) with its frames repeated, the Frames: line made to match;
# and a tiny throwaway cargo project that reads a BVH with bvh_anim::from_reader and prints
# its frame count. Then times, with /usr/bin/time -v (CPU = user + system, and peak resident
# memory), each of:
#   bvh_anim parse           the whole process of the throwaway program
#   kaiten fk                `kaiten fk FILE > /dev/null` (read, FK of every frame, CSV out)
#   kaiten fk --frames 0:1   the read and one frame of FK: the reader's own cost
#   kaiten fk of the AMC     cmu_01_01.amc with cmu_01.asf (2,751 frames)
#   kaiten shot of the OBJ   not timed here: shot includes a GPU frame; see docs/robustness.md
# Needs a release build of kaiten (`cargo build --release`), network or a registry mirror for
# bvh_anim, /usr/bin/time. Say the load average beside the figures (printed at the end).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-5}"
data="${KAITEN_DATA_DIR:-$root/../shared/data}"
work="${TMPDIR:-/tmp}/kaiten-readers-vs-bvh-anim"
kaiten="$root/target/release/kaiten"
[ -x "$kaiten" ] || { echo "build kaiten first: cargo build --release" >&2; exit 2; }
mkdir -p "$work"

big="$work/dance-x67.bvh"
if [ ! -f "$big" ]; then
    src="$data/mocap/cmu_05_06_dance.bvh"
    awk -v copies=67 '
        /^[[:space:]]*Frames:/ { frames_line = NR; next }
        /^[[:space:]]*Frame Time:/ { time_line = $0; in_frames = 1; next }
        in_frames { frame[n++] = $0; next }
        { head[h++] = $0 }
        END {
            for (i = 0; i < h; i++) print head[i]
            print "Frames: " n * copies
            print time_line
            for (c = 0; c < copies; c++) for (i = 0; i < n; i++) print frame[i]
        }' "$src" >"$big"
fi

bench="$work/bvh-anim-bench"
if [ ! -x "$bench/target/release/bvh-anim-bench" ]; then
    mkdir -p "$bench/src"
    cat >"$bench/Cargo.toml" <<'EOF'
[package]
name = "bvh-anim-bench"
version = "0.0.0"
edition = "2021"
publish = false

[dependencies]
bvh_anim = "0.4"

[profile.release]
debug = false

[workspace]
EOF
    cat >"$bench/src/main.rs" <<'EOF'
use std::io::BufReader;
fn main() {
    let path = std::env::args().nth(1).expect("a BVH file");
    let file = std::fs::File::open(&path).expect("opens");
    let bvh = bvh_anim::from_reader(BufReader::new(file)).expect("parses");
    println!("{} frames", bvh.frames().len());
}
EOF
    (cd "$bench" && cargo build --release --quiet)
fi

# CPU seconds and peak MiB of one run of "$@", as "cpu peak".
measure() {
    local log="$work/time.log"
    /usr/bin/time -v "$@" >/dev/null 2>"$log"
    awk -F': ' '
        /User time/ { u = $2 } /System time/ { s = $2 }
        /Maximum resident/ { m = $2 }
        END { printf "%.3f %.1f\n", u + s, m / 1024 }' "$log"
}

# The median CPU and peak of RUNS runs, interleaved by the caller's loop.
median() { sort -n | awk '{ a[NR] = $0 } END { print a[int((NR + 1) / 2)] }'; }

declare -A cpu peak
names=("bvh_anim parse" "kaiten fk" "kaiten fk --frames 0:1" "kaiten fk AMC")
for ((r = 0; r < runs; r++)); do
    for name in "${names[@]}"; do
        case "$name" in
        "bvh_anim parse") set -- "$bench/target/release/bvh-anim-bench" "$big" ;;
        "kaiten fk") set -- "$kaiten" fk "$big" ;;
        "kaiten fk --frames 0:1") set -- "$kaiten" fk "$big" --frames 0:1 ;;
        "kaiten fk AMC") set -- "$kaiten" fk "$data/mocap/cmu_01_01.amc" --asf "$data/mocap/cmu_01.asf" ;;
        esac
        read -r c p < <(measure "$@")
        cpu[$name]+="$c"$'\n'
        peak[$name]+="$p"$'\n'
    done
done

size=$(stat -c %s "$big")
printf 'file %s: %.1f MB, %d runs each, medians\n' "$big" "$(echo "$size / 1000000" | bc -l)" "$runs"
base=$(printf '%s' "${cpu["bvh_anim parse"]}" | median)
for name in "${names[@]}"; do
    c=$(printf '%s' "${cpu[$name]}" | median)
    p=$(printf '%s' "${peak[$name]}" | median)
    printf '%-24s %7.3f s CPU  %7.1f MiB peak  (%.2fx bvh_anim'"'"'s time; peak %.2fx the BVH file)\n' \
        "$name" "$c" "$p" "$(echo "$base / $c" | bc -l)" "$(echo "$p * 1048576 / $size" | bc -l)"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"

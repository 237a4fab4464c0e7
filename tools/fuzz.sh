#!/usr/bin/env bash
# Builds (cargo-fuzz) and runs one coverage-guided fuzz target (libFuzzer) for SECONDS:
#
#   tools/fuzz.sh TARGET SECONDS        TARGET: bvh, asf_amc, obj, settings or kac
#
# The first run of a target seeds its corpus (fuzz/corpus/TARGET, not in git) from the shared
# CMU and bunny files ($KAITEN_DATA_DIR, default ../shared/data) cut to a few frames or
# faces, the repo's own bunny and a few hand-written files; `.kac` seeds are made by
# `kaiten codec --save` from the cut BVH files. Later runs go on from the corpus the fuzzer
# grew. Every input that made a target fail is copied to tests/fixtures/fuzz/TARGET/, where
# `cargo test --test hostile fuzz_crashes` replays it: fix the reader, keep the file.
#
# cargo-fuzz needs nightly rustc features (-Z flags); with the stable toolchain
# RUSTC_BOOTSTRAP=1 enables them. The sanitizer is none by default (kaiten's readers are safe
# Rust: a fault is a panic, an abort, a timeout or memory past the limit); FUZZ_SANITIZER=address
# builds with AddressSanitizer.
# Needs cargo-fuzz (`cargo install cargo-fuzz`) and a C++ compiler (libFuzzer is built from C++).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
target="${1:?usage: tools/fuzz.sh TARGET SECONDS}"
seconds="${2:?usage: tools/fuzz.sh TARGET SECONDS}"
case "$target" in
bvh | asf_amc | obj | settings | kac) ;;
*)
    echo "unknown target $target (bvh, asf_amc, obj, settings, kac)" >&2
    exit 2
    ;;
esac
data="${KAITEN_DATA_DIR:-$root/../shared/data}"
corpus="$root/fuzz/corpus/$target"
artifacts="$root/fuzz/artifacts/$target"
kept="$root/tests/fixtures/fuzz/$target"
export RUSTC_BOOTSTRAP=1

# A BVH cut to its hierarchy and first N frames (the Frames: line made to match).
cut_bvh() {
    awk -v n="$2" '
        done_header && kept >= n { exit }
        done_header { print; kept++; next }
        /^[[:space:]]*Frames:/ { print "Frames: " n; next }
        /^[[:space:]]*Frame Time:/ { print; done_header = 1; next }
        { print }' "$1"
}

# An AMC cut to its header and first N frames.
cut_amc() {
    awk -v n="$2" '
        /^[0-9]+[[:space:]]*$/ { frames++; if (frames > n) exit }
        { print }' "$1"
}

# An OBJ cut to its first N vertices and the triangles and polygons among them.
cut_obj() {
    awk -v n="$2" '
        $1 == "v" { v++; if (v <= n) print; next }
        $1 == "f" {
            ok = 1
            for (i = 2; i <= NF; i++) { split($i, p, "/"); if (p[1] + 0 > n || p[1] + 0 < 1) ok = 0 }
            if (ok) print
            next
        }' "$1"
}

seed() {
    mkdir -p "$corpus"
    local s="$corpus"
    case "$target" in
    bvh)
        for f in "$data"/mocap/*.bvh; do
            cut_bvh "$f" 6 >"$s/seed-$(basename "$f" .bvh).bvh"
        done
        printf 'HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\nJOINT b\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Yrotation Xrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n}\nMOTION\nFrames: 2\nFrame Time: 0.0083333\n0 0 0 10 20 30 1 2 3\n1 1 1 -10 -20 -30 4 5 6\n' >"$s/seed-hand.bvh"
        ;;
    asf_amc)
        for asf in "$data"/mocap/*.asf; do
            local subject
            subject="$(basename "$asf" .asf)"
            for amc in "$data"/mocap/"$subject"_*.amc; do
                { cat "$asf"; printf '\0'; cut_amc "$amc" 3; } >"$s/seed-$(basename "$amc" .amc)"
            done
            cp "$asf" "$s/seed-$subject-alone"
        done
        ;;
    obj)
        for f in "$data"/bunny/*.obj "$root"/assets/*.obj; do
            cut_obj "$f" 120 >"$s/seed-$(basename "$f" .obj).obj"
        done
        printf 'o cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1 1.0\nvt 0 0\nvn 0 0 1\ng sides\nf 1/1/1 4/1/1 3/1/1 2/1/1\nf 5//1 6//1 7//1 8//1\nf -8 -7 -3 -4\nusemtl x\nf 2 3 7 6\nf 4 8 7 3\nf 1 5 8 4\n' >"$s/seed-quads.obj"
        ;;
    settings)
        printf '{}\n' >"$s/seed-empty.json"
        printf '{\n  "lang": "ja",\n  "stage": true,\n  "ui_scale": 1.5,\n  "last_folder": "/data/mocap",\n  "recent": [\n    "/data/mocap/cmu_05_06_dance.bvh",\n    "/data/mocap/cmu_01_01.amc"\n  ]\n}\n' >"$s/seed-full.json"
        printf '\xef\xbb\xbf{"lang": null, "ui_scale": 4.0, "recent": []}' >"$s/seed-bom.json"
        ;;
    kac)
        local cut
        cut="$(mktemp -d)"
        [ -x "$root/target/debug/kaiten" ] ||
            cargo build --quiet --manifest-path "$root/Cargo.toml" --bin kaiten
        for f in "$data"/mocap/cmu_05_06_dance.bvh "$data"/mocap/bandai_dataset-1_walk_normal_001.bvh; do
            cut_bvh "$f" 6 >"$cut/clip.bvh"
            for space in expmap quat euler euler-raw; do
                "$root/target/debug/kaiten" codec "$cut/clip.bvh" --space "$space" \
                    --save "$s/seed-$(basename "$f" .bvh)-$space.kac" >/dev/null
            done
        done
        rm -rf "$cut"
        ;;
    esac
}

if [ -z "$(ls -A "$corpus" 2>/dev/null)" ]; then
    seed
fi
mkdir -p "$artifacts"
cd "$root/fuzz"
# FUZZ_NO_BUILD=1 runs the target as last built (a batch of runs while the tree changes).
sanitizer="${FUZZ_SANITIZER:-none}"
if [ -z "${FUZZ_NO_BUILD:-}" ]; then
    cargo fuzz build --sanitizer "$sanitizer" "$target"
fi
triple="$(rustc -vV | sed -n 's/^host: //p')"
# -timeout: seconds one input may take; -rss_limit_mb: the readers' work budget (1 GiB) plus
# the fuzzer's own; -max_len: inputs stay a few frames or faces long, where mutations are fast.
status=0
"$root/fuzz/target/$triple/release/$target" "$corpus" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" || status=$?
found=$(find "$artifacts" -type f \( -name 'crash-*' -o -name 'oom-*' -o -name 'timeout-*' \) | wc -l)
if [ "$found" -gt 0 ]; then
    mkdir -p "$kept"
    cp -n "$artifacts"/crash-* "$artifacts"/oom-* "$artifacts"/timeout-* "$kept"/ 2>/dev/null || true
    echo "$found input(s) that failed are in $kept: cargo test --test hostile fuzz_crashes" >&2
fi
exit "$status"

#!/usr/bin/env bash
# Every screen of kaiten in both languages, at 1280x720 and in stage mode at 1920x1080, made
# with `kaiten shot` (no display needed), into DIR (default shots/); the Japanese stage-mode
# ones are copied to docs/stage/ for the README. KAITEN picks the binary (default: release).
set -euo pipefail
cd "$(dirname "$0")/.."
kaiten="${KAITEN:-target/release/kaiten}"
out="${1:-shots}"
for lang in ja en; do
  "$kaiten" shot --all "$out/$lang-1280x720" --lang "$lang" --size 1280x720 --time 2 >/dev/null
  "$kaiten" shot --all "$out/$lang-stage-1920x1080" --lang "$lang" --stage --size 1920x1080 \
    --time 2 >/dev/null
done
mkdir -p docs/stage
cp "$out/ja-stage-1920x1080/"*.png docs/stage/
ls "$out"/*/ | wc -l

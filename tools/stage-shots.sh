#!/usr/bin/env bash
# Every screen of kaiten in both languages, in stage mode at 1920x1080 and at 1024x768, made
# with `kaiten shot` (no display needed), into DIR (default shots/), and copied to docs/stage/:
# the Japanese stage-mode ones (the README's) at its top, the others in en-1920x1080/,
# ja-1024x768/ and en-1024x768/. KAITEN picks the binary (default: release).
set -euo pipefail
cd "$(dirname "$0")/.."
kaiten="${KAITEN:-target/release/kaiten}"
out="${1:-shots}"
for lang in ja en; do
  "$kaiten" shot --all "$out/$lang-1920x1080" --lang "$lang" --stage --size 1920x1080 \
    --time 2 >/dev/null
  "$kaiten" shot --all "$out/$lang-1024x768" --lang "$lang" --size 1024x768 --time 2 >/dev/null
done
mkdir -p docs/stage
cp "$out/ja-1920x1080/"*.png docs/stage/
for set in en-1920x1080 ja-1024x768 en-1024x768; do
  mkdir -p "docs/stage/$set"
  cp "$out/$set/"*.png "docs/stage/$set/"
done
ls "$out"/*/ | wc -l

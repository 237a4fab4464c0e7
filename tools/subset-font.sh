#!/usr/bin/env bash
# Makes assets/NotoSansJP-subset.ttf, the Japanese font compiled into kaiten (src/ui/fonts.rs),
# and assets/NotoSans-superscripts.ttf (below).
#
# Source: Noto Sans JP Regular (SIL Open Font License 1.1) from the npm package
# @expo-google-fonts/noto-sans-jp, and the Jōyō kanji list from the npm package joyo-kanji (MIT).
# Kept: printable ASCII and Latin-1, general punctuation, arrows and math symbols, Greek, CJK
# punctuation, hiragana, katakana (and half-width forms), full-width ASCII, the 2,136 Jōyō kanji,
# and every non-ASCII character that appears in src/ (the string table), so a user's Japanese
# joint and file names and every string kaiten shows have a glyph. Rerun after adding strings
# with new characters; the glyph tests of src/ui/fonts.rs fail until you do.
#
# Needs node/npm and python3 with fonttools (`pip install fonttools`).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
npm pack --silent @expo-google-fonts/noto-sans-jp@0.4.3 joyo-kanji@0.2.1 >/dev/null
tar xzf expo-google-fonts-noto-sans-jp-0.4.3.tgz
mkdir joyo && tar xzf joyo-kanji-0.2.1.tgz -C joyo
node -e 'process.stdout.write(require("./joyo/package/index.js").kanji.join(""))' > joyo.txt
python3 - "$root/src" > used.txt <<'PY'
import pathlib, sys
chars = set()
for path in pathlib.Path(sys.argv[1]).rglob("*.rs"):
    chars.update(c for c in path.read_text(encoding="utf-8") if ord(c) > 0x7e)
sys.stdout.write("".join(sorted(chars)))
PY
ranges="U+0020-007E,U+00A0-00FF,U+0131,U+0152-0153,U+02C6-02DC,U+0391-03C9,U+2000-206F,U+2100-215F,U+2190-21FF,U+2200-22FF,U+2300-23FF,U+2460-24FF,U+2500-257F,U+25A0-25FF,U+2600-26FF,U+3000-303F,U+3040-309F,U+30A0-30FF,U+31F0-31FF,U+FF00-FFEF"
cat joyo.txt used.txt > text.txt
pyftsubset package/400Regular/NotoSansJP_400Regular.ttf \
  --unicodes="$ranges" --text-file=text.txt \
  --layout-features='*' --no-hinting --desubroutinize \
  --output-file="$root/assets/NotoSansJP-subset.ttf"
cp package/LICENSE_FONT "$root/assets/NotoSansJP-OFL.txt"
ls -l "$root/assets/NotoSansJP-subset.ttf"

# assets/NotoSans-superscripts.ttf: the superscripts and subscripts (U+2070-209F) and ¹ ² ³ of
# Noto Sans Light (SIL Open Font License 1.1, npm package @expo-google-fonts/noto-sans), for
# the superscript minus of 9.4×10⁻⁵ and J⁻¹: neither egui's Ubuntu-Light nor Noto Sans JP has
# U+207B. Light, as egui's Ubuntu-Light is.
npm pack --silent @expo-google-fonts/noto-sans@0.4.2 >/dev/null
mkdir latin && tar xzf expo-google-fonts-noto-sans-0.4.2.tgz -C latin
pyftsubset latin/package/300Light/NotoSans_300Light.ttf \
  --unicodes="U+00B2-00B3,U+00B9,U+2070-209F" \
  --layout-features='*' --no-hinting --desubroutinize \
  --output-file="$root/assets/NotoSans-superscripts.ttf"
cp latin/package/LICENSE_FONT "$root/assets/NotoSans-OFL.txt"
ls -l "$root/assets/NotoSans-superscripts.ttf"

#!/usr/bin/env python3
"""Regenerates the measured tables of docs/claims.md: `kaiten claims --json --no-timing` on the
three built-in motions and on every file of the mocap data folder, written between the
`<!-- claims-table -->` markers (the rest of the page is left as it is).

Run from the repository root after a build:  tools/claims-table.py
  KAITEN      the binary (default target/debug/kaiten; the figures do not depend on the build)
  KAITEN_DATA_DIR  the data folder (default ../shared/data), as for the tests
"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KAITEN = os.environ.get("KAITEN", os.path.join(ROOT, "target", "debug", "kaiten"))
# Relative to the repository root (the commands run there), so the page shows short paths.
DATA = os.path.join(os.environ.get("KAITEN_DATA_DIR", os.path.join("..", "shared", "data")), "mocap")
DOC = os.path.join(ROOT, "docs", "claims.md")
START, END = "<!-- claims-table:start -->", "<!-- claims-table:end -->"

# (column title, arguments after `kaiten claims`); cm per unit as docs/mocap.md gives them.
CLIPS = [
    ("dance", ["--builtin", "dance"]),
    ("walk", ["--builtin", "walk"]),
    ("jump", ["--builtin", "jump"]),
    ("01_01 jumps", [f"{DATA}/cmu_01_01_jumps.bvh"]),
    ("01_01 AMC", [f"{DATA}/cmu_01_01.amc", "--asf", f"{DATA}/cmu_01.asf"]),
    ("05_06 dance", [f"{DATA}/cmu_05_06_dance.bvh"]),
    ("11_01 kick AMC", [f"{DATA}/cmu_11_01.amc", "--asf", f"{DATA}/cmu_11.asf"]),
    ("131_01 walk", [f"{DATA}/cmu_131_01_walk_3dsmax.bvh"]),
    ("60_05 salsa", [f"{DATA}/cmu_60_05_salsa_daz_scaled.bvh", "--cm-per-unit", "100"]),
    ("Bandai walk", [f"{DATA}/bandai_dataset-1_walk_normal_001.bvh", "--cm-per-unit", "1"]),
]
SHORT = {"holds": "holds", "conditional": "**cond.**", "does-not-hold": "**no**"}


def number(f):
    v = f["value"]
    if isinstance(v, int):
        return str(v)
    if v == 0:
        return "0"
    a = abs(v)
    text = f"{v:.3e}" if a < 1e-3 or a >= 1e6 else f"{v:.4g}"
    return text + ({"": "", "°": "°", "%": "%"}.get(f["unit"], " " + f["unit"]))


def main():
    runs = []
    for title, args in CLIPS:
        out = subprocess.run([KAITEN, "claims", "--json", "--no-timing", *args],
                             capture_output=True, text=True, cwd=ROOT)
        if out.returncode != 0:
            sys.exit(f"kaiten claims {' '.join(args)}: {out.stderr}")
        runs.append((title, json.loads(out.stdout)))
    ids = [c["id"] for c in runs[0][1]["claims"]]
    lines = ["Verdicts (`cond.`: holds under the condition its why line states):", "",
             "| claim | " + " | ".join(t for t, _ in runs) + " |",
             "|---|" + "---|" * len(runs)]
    for i, cid in enumerate(ids):
        lines.append(f"| `{cid}` | " + " | ".join(SHORT[d["claims"][i]["verdict"]] for _, d in runs) + " |")
    lines += ["", "Figures per clip (ᵒ: depends on the clip's Euler channel order):", ""]
    for title, doc in runs:
        lines += [f"<details><summary>{title}: {doc['source']}</summary>", "",
                  "| claim | verdict | figures | why |", "|---|---|---|---|"]
        for c in doc["claims"]:
            shown = "; ".join(f"{f['name']} {number(f)}" + ("ᵒ" if f["kind"] == "channel-order" else "")
                              for f in c["figures"])
            lines.append(f"| `{c['id']}` | {c['verdict']} | {shown} | {c['why']} |")
        lines += ["", "</details>", ""]
    page = open(DOC, encoding="utf-8").read()
    head, rest = page.split(START, 1)
    _, tail = rest.split(END, 1)
    open(DOC, "w", encoding="utf-8").write(head + START + "\n" + "\n".join(lines) + "\n" + END + tail)
    print(f"wrote {DOC}")


if __name__ == "__main__":
    main()

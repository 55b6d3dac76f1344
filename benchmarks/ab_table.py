"""A markdown table of alternated A/B records (``{"series", "commit", "round", "us_per_step"}`` JSON lines, as in
benchmarks/results/field-kernel-episode-cpu.jsonl): per series and round, each commit's best value, and each
commit's median over the rounds against the first commit of the series.

    python benchmarks/ab_table.py benchmarks/results/field-kernel-episode-cpu.jsonl [series ...]
    python benchmarks/ab_table.py benchmarks/results/field-kernel-perception-step.jsonl
"""

from __future__ import annotations

import json
import os
import statistics
import sys
import tempfile


def per_function(rows: list[dict]) -> None:
    """perception_step records (``us_per_step`` one value per function): each function's median per commit."""
    commits = list(dict.fromkeys(r["commit"] for r in rows))
    names = list(rows[0]["us_per_step"])
    print("| function | " + " | ".join(f"{c} [µs/step]" for c in commits) + " |")
    print("|---|" + "---:|" * len(commits))
    for name in names:
        cells = [statistics.median(r["us_per_step"][name] for r in rows if r["commit"] == c) for c in commits]
        print(f"| {name} | " + " | ".join(f"{v:.2f}" for v in cells) + " |")
    print(f"\nmedians of {len(rows) // len(commits)} alternated rounds")


def smoke() -> int:
    """Both tables from toy records written to a temporary folder."""
    series = [{"series": "toy", "note": "toy records", "commit": c, "round": k, "us_per_step": [v, v + 1]}
              for k in (0, 1) for c, v in (("aaaaaaa", 10.0), ("bbbbbbb", 5.0))]
    per = [{"commit": c, "us_per_step": {"linear": v}} for c, v in (("aaaaaaa", 2.0), ("bbbbbbb", 1.0))]
    with tempfile.TemporaryDirectory(prefix="ab-table-") as tmp:
        for name, rows in (("series.jsonl", series), ("per.jsonl", per)):
            path = os.path.join(tmp, name)
            with open(path, "w") as f:
                f.writelines(json.dumps(r) + "\n" for r in rows)
            main([path])
    return 0


def main(argv: list[str]) -> int:
    if argv == ["--smoke"]:
        return smoke()
    rows = [json.loads(line) for line in open(argv[0]) if line.startswith("{")]
    if rows and isinstance(rows[0]["us_per_step"], dict):
        per_function(rows)
        return 0
    wanted = argv[1:] or list(dict.fromkeys(r["series"] for r in rows))
    for series in wanted:
        part = [r for r in rows if r["series"] == series]
        commits = list(dict.fromkeys(r["commit"] for r in part))
        best = {(r["commit"], r["round"]): min(r["us_per_step"]) for r in part}
        rounds = sorted({r["round"] for r in part})
        print(f"{series}: {part[0]['note']}\n")
        print("| round | " + " | ".join(f"{c} [µs/step]" for c in commits) + " |")
        print("|---|" + "---:|" * len(commits))
        for k in rounds:
            print(f"| {k} | " + " | ".join(f"{best[(c, k)]:.1f}" if (c, k) in best else "" for c in commits) + " |")
        medians = {c: statistics.median(best[(c, k)] for k in rounds if (c, k) in best) for c in commits}
        print("| median | " + " | ".join(f"{medians[c]:.1f} ({medians[c] / medians[commits[0]]:.2f})"
                                       for c in commits) + " |\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))

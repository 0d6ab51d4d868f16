#!/usr/bin/env python3
"""Print the results table of a `texfilter compare` or `texfilter sequence` report.json as Markdown.

usage: tools/results-table.py REPORT.json [--replace README.md]
       tools/results-table.py --ranking REPORT.json [REPORT.json ...]

compare: filter | RMSE vs truth | PSNR vs truth | twin | PSNR vs twin | GPU ms |
ratio to hw-trilinear | texels/pixel. A missing field prints "–"; the ratio column is "–"
when the report has no hw-trilinear timing.
sequence (its report has "command": "sequence"): filter | RMSE mean | RMSE worst (frame) |
flicker | change per frame | GPU ms per frame, then a row for the truth's own change. With --replace FILE, the lines between
`<!-- results:begin -->` and `<!-- results:end -->` in FILE are replaced by the table
(written to a temporary file, then renamed); otherwise the table goes to stdout.
--ranking (compare reports, e.g. one per truth): per report a column of filters by RMSE vs truth,
best first, with GPU ms, the name in bold where the filter is on the Pareto front of error
against cost (tools/plot.py's pareto_front and points: the same as pareto.png's).
Standard library only.
"""
import argparse
import json
import math
import sys

from mdblock import replace_block
from plot import compare_points, pareto_front

DASH = "–"


def get(obj, *keys):
    """obj[k0][k1]... or None if any level is missing or not a dict."""
    for k in keys:
        if not isinstance(obj, dict) or k not in obj:
            return None
        obj = obj[k]
    return obj


def number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def fmt(v, spec):
    return format(v, spec) if number(v) else DASH


def fmt_psnr(metrics):
    """PSNR in dB; identical images (rmse 0) have an infinite PSNR, which JSON stores as null."""
    psnr = get(metrics, "psnr")
    if number(psnr):
        return f"{psnr:.2f}"
    if psnr is None and get(metrics, "rmse") == 0:
        return "∞"
    return DASH


def table(report):
    filters = report.get("filters") or []
    base = next((f for f in filters if get(f, "name") == "hw-trilinear"), None)
    base_ms = get(base, "gpu_ms")
    rows = [
        "| filter | RMSE vs truth | PSNR vs truth | twin | PSNR vs twin | GPU ms | ratio to hw-trilinear | texels/pixel |",
        "| --- | ---: | ---: | --- | ---: | ---: | ---: | ---: |",
    ]
    for f in filters:
        ms = get(f, "gpu_ms")
        ratio = f"{ms / base_ms:.2f}×" if number(ms) and number(base_ms) and base_ms > 0 else DASH
        twin = get(f, "vs_twin", "twin")
        cells = [
            str(get(f, "name") or DASH),
            fmt(get(f, "vs_reference", "rmse"), ".4f"),
            fmt_psnr(get(f, "vs_reference")),
            str(twin) if twin else DASH,
            fmt_psnr(get(f, "vs_twin")),
            fmt(ms, ".2f"),
            ratio,
            fmt(get(f, "texels_per_pixel"), ".1f"),
        ]
        rows.append("| " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


def sequence_table(report):
    rows = [
        "| filter | RMSE mean | RMSE worst (frame) | flicker | change per frame | GPU ms per frame |",
        "| --- | ---: | ---: | ---: | ---: | ---: |",
    ]
    for f in report.get("filters") or []:
        s = get(f, "summary") or {}
        worst = fmt(get(s, "rmse_worst"), ".4f")
        if number(get(s, "rmse_worst_frame")):
            worst += f" ({get(s, 'rmse_worst_frame')})"
        cells = [str(get(f, "name") or DASH), fmt(get(s, "rmse_mean"), ".4f"), worst, fmt(get(s, "flicker"), ".5f"),
                 fmt(get(s, "change"), ".5f"), fmt(get(s, "gpu_ms_median"), ".2f")]
        rows.append("| " + " | ".join(cells) + " |")
    truth = get(report, "truth", "summary") or {}
    rows.append(f"| truth ({get(report, 'truth', 'name') or DASH}) | – | – | 0 | {fmt(get(truth, 'change'), '.5f')} | "
                f"{fmt(get(truth, 'gpu_ms_median'), '.2f')} |")
    return "\n".join(rows) + "\n"


def ranking_table(reports):
    """Rank | per report: filter (bold on the front), RMSE, GPU ms; rows as long as the longest."""
    columns = []
    for report in reports:
        points = compare_points(report)
        front = {p[2] for p in pareto_front(points)}
        columns.append([(f"**{name}**" if name in front else name, f"{rmse:.4f}", f"{ms:.2f}")
                        for ms, rmse, name, _ in sorted(points, key=lambda p: (p[1], p[0]))])
    heads = ["rank"] + [h for r in reports for h in
                        (f"{get(r, 'scene')}, {get(r, 'pixel_filter')} truth (EWA radius {fmt(get(r, 'ewa_radius'), '.2f')} px)",
                         "RMSE", "GPU ms")]
    rows = ["| " + " | ".join(heads) + " |", "| ---: " + "| --- | ---: | ---: " * len(reports) + "|"]
    for i in range(max((len(c) for c in columns), default=0)):
        cells = [str(i + 1)] + [x for c in columns for x in (c[i] if i < len(c) else ("", "", ""))]
        rows.append("| " + " | ".join(cells) + " |")
    return "\n".join(rows) + "\n"


def load(path):
    with open(path, encoding="utf-8") as fh:
        report = json.load(fh)
    if not isinstance(report, dict):
        raise ValueError(f"{path}: not a JSON object")
    return report


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report", nargs="+", help="report.json written by texfilter compare or texfilter sequence")
    parser.add_argument("--replace", metavar="FILE", help="replace the results block (compare) or the sequence block of FILE")
    parser.add_argument("--ranking", action="store_true", help="the filters of each compare report by RMSE, side by side")
    args = parser.parse_args(argv)
    try:
        reports = [load(path) for path in args.report]
        if args.ranking:
            sys.stdout.write(ranking_table(reports))
            return 0
        if len(reports) > 1:
            raise ValueError("one report at a time without --ranking")
        report = reports[0]
        sequence = report.get("command") == "sequence"
        block = sequence_table(report) if sequence else table(report)
        if args.replace:
            replace_block(args.replace, "sequence" if sequence else "results", block)
        else:
            sys.stdout.write(block)
    except (OSError, ValueError) as e:  # json.JSONDecodeError is a ValueError
        print(f"results-table: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

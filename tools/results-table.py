#!/usr/bin/env python3
"""Print the results table of a `texfilter compare` or `texfilter sequence` report.json as Markdown.

usage: tools/results-table.py REPORT.json [--replace README.md]

compare: filter | RMSE vs truth | PSNR vs truth | twin | PSNR vs twin | GPU ms |
ratio to hw-trilinear | texels/pixel. A missing field prints "–"; the ratio column is "–"
when the report has no hw-trilinear timing.
sequence (its report has "command": "sequence"): filter | RMSE mean | RMSE worst (frame) |
flicker | change per frame | GPU ms per frame, then a row for the truth's own change. With --replace FILE, the lines between
`<!-- results:begin -->` and `<!-- results:end -->` in FILE are replaced by the table
(written to a temporary file, then renamed); otherwise the table goes to stdout.
Standard library only.
"""
import argparse
import json
import math
import sys

from mdblock import replace_block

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


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report", help="report.json written by texfilter compare or texfilter sequence")
    parser.add_argument("--replace", metavar="FILE", help="replace the results block (compare) or the sequence block of FILE")
    args = parser.parse_args(argv)
    try:
        with open(args.report, encoding="utf-8") as fh:
            report = json.load(fh)
        if not isinstance(report, dict):
            raise ValueError(f"{args.report}: not a JSON object")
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

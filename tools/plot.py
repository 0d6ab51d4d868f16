#!/usr/bin/env python3
"""The project's plots, drawn with matplotlib from the report.json files texfilter writes.

usage: plot.py sequence REPORT.json OUTDIR     error.png (RMSE per frame per filter) and
                                               flicker.png (a bar per filter)

One subcommand per kind of report; `texfilter sequence` runs this script itself
(host/commands/plots.cpp), installed as share/texfilter/plot.py. Exit codes: 0 ok, 2 bad
arguments or report, 3 matplotlib missing (the message names the Debian package).
"""
import argparse
import json
import math
import os
import sys

EXIT_NO_MATPLOTLIB = 3
DPI = 100


def load_pyplot():
    """matplotlib.pyplot on the headless Agg backend, or exit 3 with the package to install."""
    try:
        import matplotlib
    except ImportError:
        sys.stderr.write(
            "plot.py: matplotlib is missing for %s (Debian package python3-matplotlib; "
            "tools/setup.sh installs it)\n" % sys.executable)
        sys.exit(EXIT_NO_MATPLOTLIB)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def number(value):
    """JSON null (a NaN or infinity in the report) as NaN, so that a plot leaves a gap."""
    return float("nan") if value is None else float(value)


def save(fig, path):
    """Writes the figure under a temporary name and renames it: no half-written picture."""
    tmp = os.path.join(os.path.dirname(path) or ".", "." + os.path.basename(path) + ".tmp.png")
    fig.savefig(tmp, dpi=DPI)
    os.replace(tmp, path)


def sequence_title(report):
    return "%s, %dx%d, %d frames, truth %dx%d spp (%s)" % (
        report["scene"], report["width"], report["height"], report["frames"],
        report["spp"], report["spp"], report["device"].split(" / ")[0])


def plot_sequence_error(plt, report, path):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for entry in report["filters"]:
        frames = [f["frame"] for f in entry["frames"]]
        rmse = [number(f["rmse"]) for f in entry["frames"]]
        ax.plot(frames, rmse, marker="o", markersize=2.5, linewidth=1.2, label=entry["name"])
    ax.set_xlabel("frame")
    ax.set_ylabel("RMSE vs truth (linear RGB)")
    ax.set_ylim(bottom=0.0)
    ax.set_xlim(0, max(report["frames"] - 1, 1))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", ncol=2)
    ax.set_title("RMSE per frame: " + sequence_title(report), fontsize="medium")
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def plot_sequence_flicker(plt, report, path):
    names = [entry["name"] for entry in report["filters"]]
    values = [number(entry["summary"]["flicker"]) for entry in report["filters"]]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    colors = ["C%d" % i for i in range(len(names))]  # the same colour per filter as error.png
    bars = ax.bar(names, values, color=colors)
    for bar, value in zip(bars, values):
        if not math.isnan(value):
            ax.annotate("%.4f" % value, (bar.get_x() + bar.get_width() / 2, value),
                        ha="center", va="bottom", fontsize="small")
    change = number(report["truth"]["summary"]["change"])
    if not math.isnan(change) and change > 0:
        ax.axhline(change, color="grey", linestyle="--", linewidth=1)
        ax.annotate("the truth's own change per frame (a frozen image scores this): %.4f" % change,
                    (0.01, change), xycoords=("axes fraction", "data"), va="bottom",
                    fontsize="small", color="grey")
    ax.set_ylabel("flicker: mean |dI - dR| (linear luminance)")
    ax.set_ylim(bottom=0.0)
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title("flicker: " + sequence_title(report), fontsize="medium")
    plt.setp(ax.get_xticklabels(), rotation=20, ha="right")
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def run_sequence(args):
    try:
        with open(args.report) as f:
            report = json.load(f)
        if report.get("command") != "sequence" or not report.get("filters"):
            raise ValueError("not a `texfilter sequence` report with filters")
    except (OSError, ValueError) as e:
        sys.stderr.write("plot.py: %s: %s\n" % (args.report, e))
        return 2
    plt = load_pyplot()
    plot_sequence_error(plt, report, os.path.join(args.outdir, "error.png"))
    plot_sequence_flicker(plt, report, os.path.join(args.outdir, "flicker.png"))
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    kinds = parser.add_subparsers(dest="kind", required=True)
    sequence = kinds.add_parser("sequence", help="error.png and flicker.png of a sequence report.json")
    sequence.add_argument("report")
    sequence.add_argument("outdir")
    sequence.set_defaults(run=run_sequence)
    args = parser.parse_args()
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())

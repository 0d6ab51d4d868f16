#!/usr/bin/env python3
"""The project's plots, drawn with matplotlib from the report.json files texfilter writes.

usage: plot.py sequence REPORT.json OUTDIR     error.png (RMSE per frame per filter) and
                                               flicker.png (a bar per filter)
       plot.py converge REPORT.json OUT.png    log-log RMSE against frames accumulated, per noise
                                               kind, vs the twin and vs the truth

One subcommand per kind of report; `texfilter sequence` and `converge` run this script themselves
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


def load_report(path, command, key):
    """The report.json of `texfilter <command>` with a non-empty `key`, or None (message printed)."""
    try:
        with open(path) as f:
            report = json.load(f)
        if report.get("command") != command or not report.get(key):
            raise ValueError("not a `texfilter %s` report with %s" % (command, key))
        return report
    except (OSError, ValueError) as e:
        sys.stderr.write("plot.py: %s: %s\n" % (path, e))
        return None


def run_sequence(args):
    report = load_report(args.report, "sequence", "filters")
    if report is None:
        return 2
    plt = load_pyplot()
    plot_sequence_error(plt, report, os.path.join(args.outdir, "error.png"))
    plot_sequence_flicker(plt, report, os.path.join(args.outdir, "flicker.png"))
    return 0


def plot_converge(plt, report, path):
    """Log-log RMSE against frames accumulated: per noise kind vs the twin (solid) and vs the truth
    (dashed), with 1/sqrt(N) and 1/N guides and the twin's own distance to the truth."""
    fig, ax = plt.subplots(figsize=(8, 5))
    first = None
    for i, entry in enumerate(report["noise"]):
        points = entry["checkpoints"]
        frames = [p["frames"] for p in points]
        twin = [number(p["vs_twin"]["rmse"]) for p in points]
        truth = [number(p["vs_truth"]["rmse"]) for p in points]
        color = "C%d" % i
        marker = "osD^v"[i % 5]  # r2 and blue often coincide: the markers tell them apart
        ax.plot(frames, twin, marker=marker, markersize=4, fillstyle="none", color=color,
                label="%s: vs %s" % (entry["noise"], report["twin"]))
        ax.plot(frames, truth, linestyle="--", color=color, linewidth=1,
                label="%s: vs truth" % entry["noise"])
        if first is None:
            first = (frames, twin[0])
    if first is not None:
        frames, start = first
        ax.plot(frames, [start / math.sqrt(n) for n in frames], color="grey", linewidth=1.0,
                linestyle=":", label="1/sqrt(N)")
        ax.plot(frames, [start / n for n in frames], color="black", linewidth=0.8,
                linestyle=":", label="1/N")
    floor = number(report["twin_vs_truth"]["rmse"])
    if not math.isnan(floor) and floor > 0:
        ax.axhline(floor, color="grey", linestyle="-.", linewidth=1)
        ax.annotate("%s vs truth: %.4f" % (report["twin"], floor), (0.01, floor),
                    xycoords=("axes fraction", "data"), va="bottom", fontsize="small", color="grey")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("frames accumulated (plain mean)")
    ax.set_ylabel("RMSE (linear RGB)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small", ncol=2)
    ax.set_title("%s on %s, %dx%d, truth %dx%d spp (%s)" % (
        report["filter"], report["scene"], report["width"], report["height"], report["spp"],
        report["spp"], report["device"].split(" / ")[0]), fontsize="medium")
    fig.tight_layout()
    save(fig, path)
    plt.close(fig)


def run_converge(args):
    report = load_report(args.report, "converge", "noise")
    if report is None:
        return 2
    plt = load_pyplot()
    plot_converge(plt, report, args.out)
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    kinds = parser.add_subparsers(dest="kind", required=True)
    sequence = kinds.add_parser("sequence", help="error.png and flicker.png of a sequence report.json")
    sequence.add_argument("report")
    sequence.add_argument("outdir")
    sequence.set_defaults(run=run_sequence)
    converge = kinds.add_parser("converge", help="converge.png (log-log RMSE per frame count) of a converge report.json")
    converge.add_argument("report")
    converge.add_argument("out")
    converge.set_defaults(run=run_converge)
    args = parser.parse_args()
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())

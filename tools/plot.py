#!/usr/bin/env python3
"""The project's plots, drawn with matplotlib from the report.json files texfilter writes.

usage: plot.py sequence REPORT.json OUTDIR     error.png (RMSE per frame per filter) and
                                               flicker.png (a bar per filter)
       plot.py converge REPORT.json OUT.png    log-log RMSE against frames accumulated, per noise
                                               kind, vs the twin and vs the truth
       plot.py compare REPORT.json OUTDIR      pareto.png: RMSE vs truth against GPU ms (log x),
                                               a point per filter, the Pareto front drawn

One subcommand per kind of report; `texfilter sequence`, `compare` and `converge` run this script themselves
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


def dominates(q, p):
    """True when point q = (ms, rmse, ...) is at most as slow and at most as wrong as p, and
    strictly better in one of the two."""
    return q[0] <= p[0] and q[1] <= p[1] and (q[0] < p[0] or q[1] < p[1])


def pareto_front(points):
    """The points (ms, rmse, name) that no other point dominates, by time: the lower-left front of
    error against cost. Exact duplicates are both on it (neither dominates the other)."""
    return sorted((p for p in points if not any(dominates(q, p) for q in points)), key=lambda p: (p[0], p[1]))


def compare_points(report):
    """(ms, rmse, name, manual) per filter of a compare report with an error and a time: not the
    debug views (no error), untimed renders (gpu_ms -1), nor a stochastic filter's mean of N
    frames (gpu_ms is one frame's, its error N frames')."""
    points = []
    for entry in report["filters"]:
        ms, rmse = number(entry.get("gpu_ms")), number((entry.get("vs_reference") or {}).get("rmse"))
        if entry.get("accumulated_frames") or not ms > 0 or math.isnan(rmse):
            continue
        points.append((ms, rmse, entry["name"], bool(entry.get("manual"))))
    return points


# Label offsets in points, tried in turn so that neighbouring labels do not sit on each other.
LABEL_OFFSETS = [(5, 3), (5, -9), (-5, 3), (-5, -9), (5, 10), (-5, 10), (5, -16), (-5, -16),
                 (5, 17), (-5, 17), (5, -23), (-5, -23)]


def label_points(ax, points, color_of):
    """Names beside the points; each label takes the first offset whose box overlaps no point and
    no label placed before (else the last offset)."""
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    from matplotlib.transforms import Bbox  # matplotlib is loaded by now (load_pyplot)
    placed = [Bbox.from_bounds(x - 4, y - 4, 8, 8)
              for x, y in ax.transData.transform([(p[0], p[1]) for p in points])] if points else []
    if ax.get_legend():
        placed.append(ax.get_legend().get_window_extent(renderer))
    middle = ax.transAxes.transform((0.5, 0.5))[0]
    for ms, rmse, name, manual in sorted(points, key=lambda p: (p[1], p[0])):
        right_half = ax.transData.transform((ms, rmse))[0] > middle
        offsets = sorted(LABEL_OFFSETS, key=lambda o: (o[0] > 0) == right_half)  # toward the middle first
        for i, (dx, dy) in enumerate(offsets):
            text = ax.annotate(name, (ms, rmse), xytext=(dx, dy), textcoords="offset points", fontsize=7,
                               color=color_of[manual], ha="left" if dx > 0 else "right")
            box = text.get_window_extent(renderer).expanded(1.05, 1.1)
            if not any(box.overlaps(other) for other in placed) or i == len(offsets) - 1:
                placed.append(box)
                break
            text.remove()


def plot_compare_pareto(plt, report, path):
    points = compare_points(report)
    color_of = {False: "C0", True: "C3"}
    fig, ax = plt.subplots(figsize=(10, 6))
    for manual, marker, label in ((False, "o", "hardware sampler (hw-*)"), (True, "s", "manual (shader)")):
        pts = [p for p in points if p[3] == manual]
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], color=color_of[manual], marker=marker, s=22,
                   label=label, zorder=3)
    front = pareto_front(points)
    if front:
        xs, ys = [front[0][0]], [front[0][1]]
        for ms, rmse, _, _ in front[1:]:  # a staircase: the least error each time buys
            xs += [ms, ms]
            ys += [ys[-1], rmse]
        ax.plot(xs, ys, color="grey", linewidth=1, linestyle="--", zorder=2)
        ax.scatter([p[0] for p in front], [p[1] for p in front], s=90, facecolors="none", edgecolors="black",
                   linewidths=0.8, zorder=4, label="Pareto front: no filter both faster and more accurate")
    ax.set_xscale("log")
    ticker = plt.matplotlib.ticker
    ax.xaxis.set_major_locator(ticker.LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.xaxis.set_major_formatter(ticker.FuncFormatter(lambda x, _: "%g" % x))  # 5, 10, 20: not 10^1
    ax.xaxis.set_minor_formatter(ticker.NullFormatter())
    ax.set_xlabel("GPU ms per frame (log scale)")
    ax.set_ylabel("RMSE vs truth (linear RGB)")
    ax.set_ylim(bottom=0.0)
    ax.margins(x=0.08)  # room for the labels of the first and last points
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small", loc="best")  # where the fewest points are; the labels avoid it
    ax.set_title("error against cost: %s, %dx%d, truth %dx%d spp, %s pixel filter, EWA radius %g px (%s)" % (
        report["scene"], report["width"], report["height"], report["spp"], report["spp"], report["pixel_filter"],
        report["ewa_radius"], report["device"].split(" / ")[0]), fontsize="small")
    fig.tight_layout()
    label_points(ax, points, color_of)
    save(fig, path)
    plt.close(fig)


def run_compare(args):
    report = load_report(args.report, "compare", "filters")
    if report is None:
        return 2
    plt = load_pyplot()
    plot_compare_pareto(plt, report, os.path.join(args.outdir, "pareto.png"))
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
    compare = kinds.add_parser("compare", help="pareto.png (error against cost) of a compare report.json")
    compare.add_argument("report")
    compare.add_argument("outdir")
    compare.set_defaults(run=run_compare)
    args = parser.parse_args()
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""tools/plot.py's error-against-cost plot (test plot_pareto, label unit): the Pareto front of a
made-up compare report whose front is known by construction, which entries are points at all,
and, where matplotlib is installed for this interpreter, that `plot.py compare` draws pareto.png."""
import json
import os
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True
TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
sys.path.insert(0, TOOLS)
import plot  # noqa: E402


def entry(name, ms, rmse, manual, **extra):
    e = {"name": name, "filter": name.split("@")[0], "manual": manual, "gpu_ms": ms,
         "vs_reference": None if rmse is None else {"rmse": rmse}}
    e.update(extra)
    return e


# By construction: hw-nearest is the fastest; hw-trilinear the best at 2 ms; hw-aniso16 ties its
# time with more error; trilinear ties its error but is slower; ripmap is slower and worse;
# ewa-approx and ewa buy less error with more time; twin-a and twin-b are exact duplicates (neither
# dominates the other). Not points: a debug view (no error), an untimed render, and a mean of 16
# stochastic frames (which would otherwise dominate ewa).
REPORT = {
    "command": "compare", "scene": "made-up", "width": 64, "height": 36, "spp": 4,
    "pixel_filter": "box", "ewa_radius": 0.7, "device": "none / test",
    "filters": [
        entry("hw-nearest", 1.0, 0.30, False),
        entry("hw-trilinear", 2.0, 0.10, False),
        entry("hw-aniso16", 2.0, 0.12, False),
        entry("trilinear", 3.0, 0.10, True),
        entry("ripmap", 4.0, 0.20, True),
        entry("ewa-approx", 2.5, 0.08, True),
        entry("ewa", 5.0, 0.05, True),
        entry("twin-a", 6.0, 0.04, True),
        entry("twin-b", 6.0, 0.04, False),
        entry("debug-lod", 0.5, None, True),
        entry("untimed", -1.0, 0.01, True),
        entry("stf-ewa@16", 0.8, 0.01, True, accumulated_frames=16),
    ],
}
WANT_FRONT = ["hw-nearest", "hw-trilinear", "ewa-approx", "ewa", "twin-a", "twin-b"]


def fail(message):
    sys.exit("plot_pareto: " + message)


def check_front():
    points = plot.compare_points(REPORT)
    names = sorted(p[2] for p in points)
    want_points = sorted(["hw-nearest", "hw-trilinear", "hw-aniso16", "trilinear", "ripmap", "ewa-approx", "ewa",
                          "twin-a", "twin-b"])
    if names != want_points:
        fail("points %s, want %s" % (names, want_points))
    front = [p[2] for p in plot.pareto_front(points)]
    if front != WANT_FRONT:
        fail("front %s, want %s" % (front, WANT_FRONT))
    trilinear = next(p for p in points if p[2] == "trilinear")
    beaters = sorted(q[2] for q in points if plot.dominates(q, trilinear))
    if beaters != ["ewa-approx", "hw-trilinear"]:  # 2.5 ms 0.08 and 2 ms 0.10 against its 3 ms 0.10
        fail("trilinear is dominated by %s, want ewa-approx and hw-trilinear" % beaters)
    if plot.pareto_front([]) != []:
        fail("the front of no points is not empty")


def check_drawing():
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("plot_pareto: no matplotlib for %s: pareto.png not drawn (the front is checked)" % sys.executable)
        return
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "report.json")
        with open(path, "w") as f:
            json.dump(REPORT, f)
        run = subprocess.run([sys.executable, os.path.join(TOOLS, "plot.py"), "compare", path, folder],
                             capture_output=True, text=True)
        if run.returncode != 0:
            fail("plot.py compare exit %d: %s" % (run.returncode, run.stderr))
        with open(os.path.join(folder, "pareto.png"), "rb") as f:
            head = f.read(24)
        width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
        if head[:8] != b"\x89PNG\r\n\x1a\n" or (width, height) != (1000, 600):  # figsize 10 x 6 at 100 dpi
            fail("pareto.png is not a 1000x600 PNG (%dx%d)" % (width, height))
        sequence = dict(REPORT, command="sequence")
        with open(path, "w") as f:
            json.dump(sequence, f)
        run = subprocess.run([sys.executable, os.path.join(TOOLS, "plot.py"), "compare", path, folder],
                             capture_output=True, text=True)
        if run.returncode != 2:
            fail("plot.py compare took a sequence report (exit %d)" % run.returncode)


check_front()
check_drawing()
print("plot_pareto: ok (front: %s)" % ", ".join(WANT_FRONT))

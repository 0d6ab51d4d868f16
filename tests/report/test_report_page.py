#!/usr/bin/env python3
"""test_report_page.py — the HTML report in a real browser (headless Chromium, tools/headless.py).

  test_report_page.py --texfilter BIN --render-case BIN --out DIR

1. `texfilter compare` on plane at 192x108 with six filters (manual ones with twins, hardware
   ones without, a debug view without a heat map), then DIR/compare/index.html from file://:
   - no console error or warning, no uncaught exception, no failed resource load;
   - the table has one row per filter of report.json, in its order; clicking a header sorts by
     that column (ascending, then descending; "–" last) as the numbers in report.json say;
   - for every row (clicked with the mouse) every layer key (f, t, w, h) shows the file it
     should (<filter>.png, supersample.png, <twin>.png, <filter>.err.png), loaded (naturalWidth
     > 0, the file's size); a layer the filter lacks has its button disabled;
   - the flip changes the pixels on screen; "+" doubles the drawn size, image-rendering is
     pixelated (and smooth below 1x); dragging pans, the wheel zooms around the cursor; "s" shows the split, and dragging the slider moves the
     clip and changes pixels;
   - every figure loaded; the file list links every file compare wrote; the page names no
     external URL and everything it loads or links is inside its folder;
   - a screenshot of the page is not blank (DIR/compare-page.png).
2. An image-diff case made by the runner's --update for this driver passes and leaves no page
   (a stale one is removed); with its reference renamed to another filter's it must fail: the
   runner exits 1 and prints the path of its page,
   whose table has the failing filter with the threshold that failed, and whose four layers
   (a, e, d, h) load.
3. `texfilter sequence` on plane-dolly, 4 frames at 96x54 with two filters, then its page: one row
   per filter, keys f and t show <filter>.gif and supersample.gif loaded at their size, strip.png
   and the plots report.json lists are figures, every file linked, nothing outside the folder, the
   GIF plays (the viewport changes by itself), no console error, a screenshot not blank
   (DIR/sequence-page.png).
Exit 0 pass, 1 fail, 77 skip (no chromium, or no Vulkan device).
"""
import argparse
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import time

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "tools"))
import headless  # noqa: E402

FILTERS = ["hw-trilinear", "trilinear", "ewa", "hw-aniso16", "hw-nearest", "debug-lod"]
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        failures.append(message)
    return condition


def png_size(path):
    with open(path, "rb") as f:
        header = f.read(24)
    return struct.unpack(">II", header[16:24])


def shown(browser):
    return browser.evaluate("(() => { const i = document.getElementById('viewer-base');"
                            " return {src: i.getAttribute('src'), complete: i.complete, w: i.naturalWidth, h: i.naturalHeight}; })()")


def wait_loaded(browser, selector):
    browser.wait_for("(() => { const i = document.querySelector(%s); return i.complete && i.naturalWidth > 0; })()"
                     % json.dumps(selector), what=selector + " to load")


def viewport_pixels(browser):
    return headless.png_pixels(browser.screenshot(browser.rect("#viewport")))[3]


def expected_layers(report, names):
    """What each filter's layer keys must show, from report.json and the filters compared."""
    layers = {}
    for f in report["filters"]:
        name = f["name"]
        want = {"f": name + ".png", "t": "supersample.png"}
        if f["vs_twin"] and f["vs_twin"]["twin"] in names:
            want["w"] = f["vs_twin"]["twin"] + ".png"
        if f["vs_reference"] is not None:
            want["h"] = name + ".err.png"
        layers[name] = want
    return layers


def check_rows(browser, report):
    names = browser.evaluate("Array.from(document.querySelectorAll('#metrics tbody tr')).map((r) => r.dataset.name)")
    check(names == [f["name"] for f in report["filters"]],
          "table: one row per filter, in report.json's order (%d rows: %s)" % (len(names), ", ".join(names)))


def check_sort(browser, report, label, key):
    """Clicks the header `label` twice: rows ascending then descending by key(filter), None last."""
    heads = browser.evaluate("Array.from(document.querySelectorAll('#metrics th')).map((h) => h.textContent)")
    index = heads.index(label)
    values = {f["name"]: key(f) for f in report["filters"]}
    for direction in ("ascending", "descending"):
        r = browser.rect("#metrics th:nth-child(%d)" % (index + 1))
        browser.click(r["x"] + r["width"] / 2, r["y"] + r["height"] / 2)
        order = browser.evaluate("Array.from(document.querySelectorAll('#metrics tbody tr')).map((r) => r.dataset.name)")
        known = [n for n in order if values[n] is not None]
        want = sorted(known, key=lambda n: values[n], reverse=direction == "descending")
        nulls_last = order[len(known):] == [n for n in order if values[n] is None]
        aria = browser.evaluate("document.querySelectorAll('#metrics th')[%d].getAttribute('aria-sort')" % index)
        check(known == want and nulls_last and aria == direction,
              "sort by %s %s: %s" % (label, direction, ", ".join(order)))


def check_flips(browser, out, report, names):
    layers = expected_layers(report, names)
    buttons = {"f": "filter", "t": "truth", "w": "twin", "h": "heat map"}
    for name, want in layers.items():
        r = browser.rect('#metrics tbody tr[data-name="%s"]' % name)
        browser.click(r["x"] + 10, r["y"] + r["height"] / 2)
        for key in "ftwh":
            disabled = browser.evaluate("document.querySelector('.toolbar button[data-layer=\"%s\"]').disabled" % buttons[key])
            if key not in want:
                check(disabled, "%s: no %s, its button is disabled" % (name, buttons[key]))
                continue
            browser.key(key)
            wait_loaded(browser, "#viewer-base")
            s = shown(browser)
            size = png_size(os.path.join(out, want[key]))
            check(s["src"] == want[key] and (s["w"], s["h"]) == size and not disabled,
                  "%s: key %s shows %s (%dx%d)" % (name, key, s["src"], s["w"], s["h"]))


def check_viewer(browser):
    r = browser.rect('#metrics tbody tr[data-name="ewa"]')
    browser.click(r["x"] + 10, r["y"] + r["height"] / 2)
    browser.key("f")
    wait_loaded(browser, "#viewer-base")
    before = viewport_pixels(browser)
    browser.key("h")
    wait_loaded(browser, "#viewer-base")
    heat = viewport_pixels(browser)
    changed = sum(a != b for a, b in zip(before, heat)) / len(before)
    check(changed > 0.05, "flip ewa -> heat map changes %.1f%% of the viewport's bytes" % (100 * changed))
    browser.key("f")
    browser.key("z")
    width = browser.evaluate("document.getElementById('viewer-base').getBoundingClientRect().width")
    browser.key("+")
    zoomed = browser.evaluate("document.getElementById('viewer-base').getBoundingClientRect().width")
    rendering = browser.evaluate("getComputedStyle(document.getElementById('viewer-base')).imageRendering")
    check(abs(zoomed - 2 * width) < 0.5 and rendering == "pixelated",
          "'+' zooms %.0f -> %.0f px wide, image-rendering %s" % (width, zoomed, rendering))
    r = browser.rect("#viewport")
    cx, cy = r["x"] + r["width"] / 2, r["y"] + r["height"] / 2
    box = "(() => { const b = document.getElementById('viewer-base').getBoundingClientRect(); return [b.x, b.y, b.width]; })()"
    x0, y0, w0 = browser.evaluate(box)
    browser.drag(cx, cy, cx - 120, cy - 40)
    x1, y1, _ = browser.evaluate(box)
    check(abs(x1 - x0 + 120) < 1 and abs(y1 - y0 + 40) < 1, "dragging pans the image by (%.0f, %.0f)" % (x1 - x0, y1 - y0))
    browser.call("Input.dispatchMouseEvent", {"type": "mouseWheel", "x": cx, "y": cy, "deltaX": 0, "deltaY": -200})
    x2, _, w2 = browser.evaluate(box)
    # zoom around the cursor: the image point under it stays put
    u0, u2 = (cx - x1) / w0, (cx - x2) / w2
    check(abs(w2 - 2 * w0) < 1 and abs(u2 - u0) < 1e-3, "the wheel zooms %.0f -> %.0f px around the cursor" % (w0, w2))
    state = "[document.getElementById('zoom-text').textContent," \
            " getComputedStyle(document.getElementById('viewer-base')).imageRendering]"
    steps = []
    for _ in range(8):  # 24x -> 12x -> 6x -> 3x -> 2x (whole factors) -> 1x -> 0.5x
        browser.key("-")
        steps.append(browser.evaluate(state))
        if steps[-1][0] == "0.500× (smoothed)":
            break
    check(steps[-1] == ["0.500× (smoothed)", "auto"] and steps[-2] == ["1×", "pixelated"],
          "'-' down to 0.5x: pixelated at 1x, smooth below (%s)" % ", ".join("%s %s" % tuple(z) for z in steps))
    browser.key("z")
    plain = viewport_pixels(browser)
    browser.key("s")
    wait_loaded(browser, "#viewer-overlay")
    split = browser.evaluate("(() => { const o = document.getElementById('viewer-overlay');"
                             " return {hidden: o.hidden, src: o.getAttribute('src'), clip: o.style.clipPath}; })()")
    check(not split["hidden"] and split["src"] == "supersample.png" and split["clip"] == "inset(0px 0px 0px 50%)",
          "'s' splits against %s, clip %s" % (split["src"], split["clip"]))
    r = browser.rect("#split-slider")
    y = r["y"] + r["height"] / 2
    browser.drag(r["x"] + r["width"] / 2, y, r["x"] + r["width"] * 0.25, y)
    value = float(browser.evaluate("document.getElementById('split-slider').value"))
    clip = browser.evaluate("document.getElementById('viewer-overlay').style.clipPath")
    moved = viewport_pixels(browser)
    changed = sum(a != b for a, b in zip(plain, moved)) / len(plain)
    check(15 < value < 35 and clip == "inset(0px 0px 0px %g%%)" % value and changed > 0.01,
          "dragging the slider: at %.1f%%, clip %s, %.1f%% of the viewport's bytes changed" % (value, clip, 100 * changed))


def check_page_files(browser, out):
    # (the split's image has no src until the split is on)
    images = browser.evaluate("Array.from(document.images).filter((i) => i.hasAttribute('src'))"
                              ".map((i) => [i.getAttribute('src'), i.complete && i.naturalWidth > 0])")
    check(images and all(ok for _, ok in images), "every <img> on the page loaded: " + ", ".join(src for src, _ in images))
    links = browser.evaluate("Array.from(document.querySelectorAll('#files a')).map((a) => a.getAttribute('href'))")
    files = sorted(n for n in os.listdir(out) if n != "index.html" and not n.startswith("."))
    check(sorted(links) == files, "the file list links all %d files" % len(files))


def check_local_only(browser, html_path):
    """Nothing outside the folder: no URL with a scheme in the file (a link the test never
    follows would still need the network), and every src/href the page built resolves to file:
    (or data:, the empty favicon) inside the page's folder."""
    with open(html_path, encoding="utf-8") as f:
        html = f.read()
    external = sorted(set(re.findall(r"\b(?:https?|ftp|wss?):", html)))
    check(not external, "index.html names no external URL%s" % (": " + ", ".join(external) if external else ""))
    folder = "file://" + os.path.dirname(os.path.abspath(html_path)) + "/"
    urls = browser.evaluate("Array.from(document.querySelectorAll('[src], [href]')).map((e) => e.src || e.href)")
    outside = [u for u in urls if not (u.startswith(folder) or u.startswith("data:"))]
    check(urls and not outside, "all %d src/href of the page are inside its folder%s" % (len(urls), "".join("\n     " + u for u in outside)))


def check_problems(browser, what):
    check(not browser.problems, "%s: no console error, exception or failed load%s" %
          (what, "".join("\n     " + p for p in browser.problems)))


def check_screenshot(browser, path):
    png = browser.screenshot()
    with open(path, "wb") as f:
        f.write(png)
    lo, hi, stddev = headless.luminance_stats(png)
    check(hi - lo > 0.5 and stddev > 0.05, "screenshot %s not blank (luma %.2f..%.2f, stddev %.3f)" % (path, lo, hi, stddev))


def run_command(command, out, what):
    """Runs a texfilter command that writes `out` afresh; its report.json, or None if it failed."""
    shutil.rmtree(out, ignore_errors=True)
    code = subprocess.call(command)
    if code == 77:
        print("SKIP: no usable Vulkan device for " + what)
        sys.exit(77)
    if not check(code == 0, what + " exits 0"):
        return None
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f)


def open_page(browser, out, report):
    """Opens out/index.html and checks its table has one row per filter of report.json."""
    browser.open("file://" + os.path.join(out, "index.html"))
    browser.wait_for("!!document.querySelector('#metrics tbody tr')", what="the table")
    check_rows(browser, report)


def test_compare(args):
    out = os.path.join(args.out, "compare")
    command = [args.texfilter, "compare", "--scene", os.path.join(SOURCE, "scenes/plane.toml"), "--out", out,
               "--width", "192", "--height", "108", "--spp", "4", "--filters", ",".join(FILTERS), "--quiet"]
    report = run_command(command, out, "compare")
    if report is None:
        return
    with headless.Browser(1400, 900) as browser:
        open_page(browser, out, report)
        check_page_files(browser, out)
        check_local_only(browser, os.path.join(out, "index.html"))
        check_flips(browser, out, report, FILTERS)
        check_viewer(browser)
        check_sort(browser, report, "RMSE", lambda f: f["vs_reference"] and f["vs_reference"]["rmse"])
        check_sort(browser, report, "GPU ms", lambda f: f["gpu_ms"])
        check_screenshot(browser, os.path.join(args.out, "compare-page.png"))
        check_problems(browser, "compare page")


SEQUENCE_FILTERS = ["hw-trilinear", "trilinear"]


def test_sequence(args):
    """The page of a 4-frame sequence: one row per filter, the GIF layers and figures load, the
    GIFs play (the viewport changes by itself), nothing outside the folder."""
    out = os.path.join(args.out, "sequence")
    command = [args.texfilter, "sequence", "--scene", os.path.join(SOURCE, "scenes/plane-dolly.toml"), "--out", out,
               "--frames", "4", "--width", "96", "--height", "54", "--spp", "2",
               "--filters", ",".join(SEQUENCE_FILTERS), "--quiet"]
    report = run_command(command, out, "sequence")
    if report is None:
        return
    with headless.Browser(1400, 900) as browser:
        open_page(browser, out, report)
        for name in SEQUENCE_FILTERS:
            r = browser.rect('#metrics tbody tr[data-name="%s"]' % name)
            browser.click(r["x"] + 10, r["y"] + r["height"] / 2)
            for key, want in (("f", name + ".gif"), ("t", "supersample.gif")):
                browser.key(key)
                wait_loaded(browser, "#viewer-base")
                s = shown(browser)
                check(s["src"] == want and (s["w"], s["h"]) == (96, 54),
                      "sequence %s: key %s shows %s (%dx%d)" % (name, key, s["src"], s["w"], s["h"]))
        figures = browser.evaluate("Array.from(document.querySelectorAll('.figures img')).map((i) => i.getAttribute('src'))")
        want = ["strip.png"] + (report["plots"]["files"] if report["plots"]["status"] == "drawn" else [])
        check(all(f in figures for f in want), "sequence figures: %s (want %s)" % (", ".join(figures), ", ".join(want)))
        check_page_files(browser, out)
        check_local_only(browser, os.path.join(out, "index.html"))
        # The GIF plays: the viewport changes by itself within a few frames (10 per second).
        browser.key("z")
        first = viewport_pixels(browser)
        deadline = time.monotonic() + 5
        changed = 0.0
        while time.monotonic() < deadline and changed == 0.0:
            time.sleep(0.1)
            now = viewport_pixels(browser)
            changed = sum(a != b for a, b in zip(first, now)) / len(first)
        check(changed > 0, "the truth's GIF plays: %.1f%% of the viewport's bytes changed" % (100 * changed))
        check_screenshot(browser, os.path.join(args.out, "sequence-page.png"))
        check_problems(browser, "sequence page")


def write_case(folder, filt):
    with open(os.path.join(folder, "case.toml"), "w") as f:
        f.write('description = "a case that must fail: its reference is hw-nearest\'s render"\n'
                'label = "image"\nscene = "scenes/plane.toml"\nwidth = 96\nheight = 54\n'
                'filters = ["%s"]\n' % filt)


def test_failing_case(args):
    case = os.path.join(args.out, "failing-case")
    out = os.path.join(args.out, "failing-case-out")
    for d in (case, out):
        shutil.rmtree(d, ignore_errors=True)
    os.makedirs(case)
    # The reference of hw-trilinear is hw-nearest's render, made for this driver by --update.
    write_case(case, "hw-nearest")
    update = subprocess.run([args.render_case, case, "--update", "--out", out], capture_output=True, text=True)
    if update.returncode == 77:
        print("SKIP: no usable Vulkan device for the image-diff runner")
        sys.exit(77)
    if not check(update.returncode == 0, "runner --update makes the reference (exit %d)" % update.returncode):
        print(update.stdout + update.stderr)
        return
    # A passing run removes an earlier failure's page (which would otherwise be mistaken for its own).
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write("stale")
    passing = subprocess.run([args.render_case, case, "--out", out], capture_output=True, text=True)
    check(passing.returncode == 0 and not os.path.exists(os.path.join(out, "index.html")),
          "a passing case (exit %d) leaves no page" % passing.returncode)
    os.rename(os.path.join(case, "ref", "hw-nearest.exr"), os.path.join(case, "ref", "hw-trilinear.exr"))
    write_case(case, "hw-trilinear")
    run = subprocess.run([args.render_case, case, "--out", out], capture_output=True, text=True)
    match = re.search(r"report: (\S+index\.html)", run.stdout)
    if not check(run.returncode == 1 and match, "the failing case exits 1 (%d) and prints its page" % run.returncode):
        print(run.stdout + run.stderr)
        return
    with headless.Browser(1400, 900) as browser:
        browser.open("file://" + os.path.abspath(match.group(1)))
        browser.wait_for("!!document.querySelector('#metrics tbody tr')", what="the table")
        rows = browser.evaluate("Array.from(document.querySelectorAll('#metrics tbody tr')).map((r) => r.innerText)")
        check(len(rows) == 1 and rows[0].startswith("hw-trilinear") and "failpercent" in rows[0],
              "failure page: one row, the failing filter and the threshold that failed: %r" % rows)
        notes = browser.evaluate("document.getElementById('notes').textContent")
        check("image hw-trilinear" in notes, "failure page: the FAIL lines are shown")
        for key, suffix in (("a", ".actual.png"), ("e", ".ref.png"), ("d", ".diff.png"), ("h", ".heat.png")):
            browser.key(key)
            wait_loaded(browser, "#viewer-base")
            s = shown(browser)
            check(s["src"] == "hw-trilinear" + suffix and (s["w"], s["h"]) == (96, 54),
                  "failure page: key %s shows %s (%dx%d)" % (key, s["src"], s["w"], s["h"]))
        check_problems(browser, "failure page")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--texfilter", required=True)
    parser.add_argument("--render-case", required=True)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    try:
        headless.find_chromium()
    except headless.BrowserMissing as e:
        print("SKIP: " + str(e))
        return 77
    os.makedirs(args.out, exist_ok=True)
    start = time.monotonic()
    test_compare(args)
    test_sequence(args)
    test_failing_case(args)
    print("%d failure(s) in %.1f s" % (len(failures), time.monotonic() - start))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

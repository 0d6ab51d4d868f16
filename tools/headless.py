#!/usr/bin/env python3
"""headless.py — drives headless Chromium (Debian package `chromium`) over the DevTools protocol,
with Python's standard library only: the protocol runs on a pipe (--remote-debugging-pipe: the
browser reads JSON messages from fd 3 and writes them to fd 4, each ended by a NUL byte), so there
is no port and no websocket. Used by the report page's browser test (tests/report/) and to take
screenshots of a page:

  python3 tools/headless.py screenshot PAGE.html[#ENTRY] OUT.png [--size 1600x1000] [--keys "s ArrowDown"]

Chromium is $CHROMIUM, else `chromium` on PATH. It runs with a fresh profile in a temporary
folder and with every background service off (this machine has no network: without these flags
Chromium stalls on refused connections), and with --no-sandbox when run as root (Chromium's
sandbox refuses root).
"""
import argparse
import base64
import json
import os
import select
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib


class BrowserMissing(Exception):
    """No Chromium to run: callers skip rather than fail."""


class ProtocolError(Exception):
    pass


def find_chromium():
    path = os.environ.get("CHROMIUM") or shutil.which("chromium")
    if not path:
        raise BrowserMissing("chromium is not installed (Debian package `chromium`; tools/setup.sh installs it)")
    return path


# Keys as the DevTools protocol wants them (Input.dispatchKeyEvent): printable characters carry
# their text; the others a DOM `code` and a Windows virtual key code.
_SPECIAL_KEYS = {"ArrowUp": 38, "ArrowDown": 40, "ArrowLeft": 37, "ArrowRight": 39, "Escape": 27, "Enter": 13}


class Browser:
    """One headless Chromium with one page. Collects the problems a page can report: uncaught
    exceptions, console errors and warnings, browser log errors, failed resource loads."""

    def __init__(self, width=1600, height=1000, timeout=30.0):
        self.timeout = timeout
        self.profile = tempfile.mkdtemp(prefix="texfilter-chromium-")
        self.log_path = os.path.join(self.profile, "chromium.log")
        to_browser_r, self._to_browser = os.pipe()
        self._from_browser, from_browser_w = os.pipe()

        def child_fds():  # fd 3: what the browser reads, fd 4: what it writes
            a, b = os.dup(to_browser_r), os.dup(from_browser_w)
            os.dup2(a, 3)
            os.dup2(b, 4)

        args = [find_chromium(), "--headless", "--disable-gpu", "--disable-background-networking",
                "--disable-component-update", "--disable-sync", "--no-first-run", "--no-default-browser-check",
                "--disable-dev-shm-usage", "--hide-scrollbars", "--mute-audio", "--force-device-scale-factor=1",
                "--user-data-dir=" + self.profile, "--window-size=%d,%d" % (width, height), "--remote-debugging-pipe",
                "about:blank"]
        if os.geteuid() == 0:
            args.insert(1, "--no-sandbox")
        self._log = open(self.log_path, "w")
        # close_fds=False: the pipes are not inheritable (PEP 446) except fds 3 and 4 made above.
        self.process = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=self._log, stderr=self._log,
                                        preexec_fn=child_fds, close_fds=False)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []
        self.problems = []
        self.session = None
        self.width, self.height = width, height

    # ---- the protocol ----------------------------------------------------------------------
    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise ProtocolError("no answer from chromium in %.0f s (log: %s)" % (self.timeout, self.log_path))
            ready, _, _ = select.select([self._from_browser], [], [], left)
            if ready:
                chunk = os.read(self._from_browser, 1 << 20)
                if not chunk:
                    raise ProtocolError("chromium closed the pipe (exit %s; log: %s)" % (self.process.poll(), self.log_path))
                self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def _on_event(self, message):
        self.events.append(message)
        method, params = message.get("method"), message.get("params", {})
        if method == "Runtime.exceptionThrown":
            details = params["exceptionDetails"]
            text = details.get("exception", {}).get("description") or details.get("text")
            self.problems.append("exception: %s (line %s)" % (text, details.get("lineNumber")))
        elif method == "Runtime.consoleAPICalled" and params["type"] in ("error", "assert", "warning"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params["args"])
            self.problems.append("console.%s: %s" % (params["type"], text))
        elif method == "Log.entryAdded" and params["entry"]["level"] in ("error", "warning"):
            entry = params["entry"]
            self.problems.append("log %s: %s %s" % (entry["level"], entry["text"], entry.get("url", "")))
        elif method == "Network.loadingFailed":
            self.problems.append("failed load: %s (%s)" % (params.get("errorText"), params.get("requestId")))

    def call(self, method, params=None, session=True):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + self.timeout
        while True:
            answer = self._read_message(deadline)
            if answer.get("id") == self._next_id:
                if "error" in answer:
                    raise ProtocolError("%s: %s" % (method, answer["error"]))
                return answer.get("result", {})
            if "method" in answer:
                self._on_event(answer)

    def wait_event(self, method, timeout=None):
        """Returns the first event `method` not yet seen (reads on until it comes)."""
        deadline = time.monotonic() + (timeout or self.timeout)
        while True:
            for i, event in enumerate(self.events):
                if event.get("method") == method:
                    return self.events.pop(i)
            message = self._read_message(deadline)
            if "method" in message:
                self._on_event(message)

    def open(self, url):
        """Attaches to the browser's page, turns on the event domains and loads url."""
        targets = self.call("Target.getTargets", session=False)["targetInfos"]
        page = next(t for t in targets if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", {"targetId": page["targetId"], "flatten": True},
                                 session=False)["sessionId"]
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.call(domain + ".enable")
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": self.width, "height": self.height, "deviceScaleFactor": 1, "mobile": False})
        self.events.clear()
        self.call("Page.navigate", {"url": url})
        self.wait_event("Page.loadEventFired")

    # ---- the page --------------------------------------------------------------------------
    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True})
        if "exceptionDetails" in result:
            raise ProtocolError("evaluate %r: %s" % (expression, result["exceptionDetails"].get("exception", {}).get("description")))
        return result["result"].get("value")

    def wait_for(self, expression, timeout=10.0, what=None):
        """Polls a JavaScript expression until it is truthy; raises with `what` when it never is."""
        deadline = time.monotonic() + timeout
        while True:
            value = self.evaluate(expression)
            if value:
                return value
            if time.monotonic() > deadline:
                raise AssertionError("timed out waiting for " + (what or expression))
            time.sleep(0.05)

    def key(self, key):
        if len(key) == 1:
            base = {"key": key, "text": key, "unmodifiedText": key, "code": "Key" + key.upper() if key.isalpha() else ""}
            self.call("Input.dispatchKeyEvent", dict(base, type="keyDown"))
            self.call("Input.dispatchKeyEvent", dict(base, type="keyUp"))
        else:
            base = {"key": key, "code": key, "windowsVirtualKeyCode": _SPECIAL_KEYS[key]}
            self.call("Input.dispatchKeyEvent", dict(base, type="rawKeyDown"))
            self.call("Input.dispatchKeyEvent", dict(base, type="keyUp"))

    def mouse(self, kind, x, y, buttons=0):
        params = {"type": kind, "x": x, "y": y, "button": "left" if kind != "mouseMoved" else "none",
                  "buttons": buttons, "clickCount": 1 if kind != "mouseMoved" else 0}
        if kind == "mouseMoved" and buttons:
            params["button"] = "left"
        self.call("Input.dispatchMouseEvent", params)

    def click(self, x, y):
        self.mouse("mouseMoved", x, y)
        self.mouse("mousePressed", x, y, 1)
        self.mouse("mouseReleased", x, y, 0)

    def drag(self, x0, y0, x1, y1, steps=8):
        self.mouse("mouseMoved", x0, y0)
        self.mouse("mousePressed", x0, y0, 1)
        for i in range(1, steps + 1):
            self.mouse("mouseMoved", x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps, 1)
        self.mouse("mouseReleased", x1, y1, 0)

    def rect(self, selector):
        """The element's box in viewport pixels (scrolled into view first)."""
        return self.evaluate("(() => { const e = document.querySelector(%s); e.scrollIntoView({block: 'nearest'});"
                             " const r = e.getBoundingClientRect();"
                             " return {x: r.x, y: r.y, width: r.width, height: r.height}; })()" % json.dumps(selector))

    def screenshot(self, clip=None):
        params = {"format": "png", "captureBeyondViewport": False}
        if clip:
            params["clip"] = dict(clip, scale=1)
        return base64.b64decode(self.call("Page.captureScreenshot", params)["data"])

    def close(self):
        try:
            self.call("Browser.close", session=False)
            self.process.wait(timeout=10)
        except Exception:
            self.process.kill()
            self.process.wait()
        for fd in (self._to_browser, self._from_browser):
            os.close(fd)
        self._log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# ---- PNG pixels (for "not blank" and "changed" checks; PNG spec, ISO/IEC 15948) ------------
def png_pixels(data):
    """Decodes an 8-bit RGB or RGBA, non-interlaced PNG (what Chromium's screenshots are):
    returns (width, height, channels, bytes of the rows without their filter bytes)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or color not in (2, 6) or interlace:
                raise ValueError("unsupported PNG (depth %d, colour type %d, interlace %d)" % (depth, color, interlace))
            channels = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    out = bytearray(stride * height)
    previous = bytearray(stride)
    for y in range(height):
        kind, row = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = row[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1: row[i] = (row[i] + a) & 255
            elif kind == 2: row[i] = (row[i] + b) & 255
            elif kind == 3: row[i] = (row[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out[y * stride:(y + 1) * stride] = row
        previous = row
    return width, height, channels, bytes(out)


def luminance_stats(data):
    """(min, max, stddev) of the 8-bit luma (Rec. 709 weights, on the stored values, 0..1)."""
    width, height, channels, pixels = png_pixels(data)
    values = [(0.2126 * pixels[i] + 0.7152 * pixels[i + 1] + 0.0722 * pixels[i + 2]) / 255.0
              for i in range(0, len(pixels), channels)]
    mean = sum(values) / len(values)
    stddev = (sum((v - mean) ** 2 for v in values) / len(values)) ** 0.5
    return min(values), max(values), stddev


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    shot = sub.add_parser("screenshot", help="load a page, press keys, write a PNG of the window")
    shot.add_argument("page")
    shot.add_argument("out")
    shot.add_argument("--size", default="1600x1000", help="window size WxH (default 1600x1000)")
    shot.add_argument("--keys", default="", help="keys to press after loading, separated by spaces (e.g. \"s ArrowDown\")")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    try:
        with Browser(width, height) as browser:
            path, hash_sign, fragment = args.page.partition("#")
            browser.open("file://" + os.path.abspath(path) + hash_sign + fragment)
            browser.wait_for("Array.from(document.images).every((i) => i.complete)", what="the images to load")
            for key in args.keys.split():
                browser.key(key)
            browser.wait_for("Array.from(document.images).every((i) => i.complete)", what="the images to load")
            png = browser.screenshot()
            for problem in browser.problems:
                print("headless: " + problem, file=sys.stderr)
    except BrowserMissing as e:
        sys.exit("headless: " + str(e))
    with open(args.out, "wb") as f:
        f.write(png)
    print("headless: wrote %s (%dx%d)" % (args.out, width, height), file=sys.stderr)


if __name__ == "__main__":
    main()

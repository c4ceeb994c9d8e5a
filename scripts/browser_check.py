#!/usr/bin/env python3
"""Opens a report.html in headless Chromium, with the network blocked, and says what a reader
would meet: console errors, requests that leave the file, and where every figure and table is
laid out on the screen and at the A4 print width. Keeps a screenshot.

usage: python3 scripts/browser_check.py REPORT.html [--screenshot OUT.png] [--chromium PROGRAM]

Prints one JSON object (the findings below) and exits 1 if the report breaks any of: no console
error or uncaught exception, no request other than the file itself (every other is blocked and
listed), at least one figure, every figure and table laid out with a non-zero size inside the
page width on a 1200 px screen and at the print width (180 mm, A4 with 15 mm margins) in print
media, nothing wider than the page. The browser is driven over the DevTools protocol
(websocket-client from PyPI, tests/requirements.txt); its fresh profile is removed after."""
import argparse
import base64
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

import websocket

PRINT_WIDTH_PX = round(180 / 25.4 * 96)  # the report's A4 text width (orchestrator plot.rs)
SCREEN = (1200, 900)

LAYOUT_JS = """
JSON.stringify({
  clientWidth: document.documentElement.clientWidth,
  scrollWidth: document.documentElement.scrollWidth,
  figures: [...document.querySelectorAll('figure')].map(f => {
    const s = f.querySelector('svg'), r = s ? s.getBoundingClientRect() : null;
    return {id: f.id, caption: (f.querySelector('figcaption') || {}).textContent || '',
            svg: !!s, left: r && r.left, right: r && r.right, width: r && r.width,
            height: r && r.height};
  }),
  tables: [...document.querySelectorAll('table')].map(t => {
    const r = t.getBoundingClientRect();
    return {left: r.left, right: r.right, width: r.width, height: r.height};
  }),
  images: document.images.length,
  scripts: document.scripts.length,
  title: document.title,
})
"""


class Chromium:
    """One headless Chromium and one page of it, over the DevTools protocol."""

    def __init__(self, program):
        self.profile = tempfile.mkdtemp(prefix="boomsim-browser-")
        self.log = open(os.path.join(self.profile, "browser.log"), "w")
        self.process = subprocess.Popen(
            [program, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--no-default-browser-check", "--disable-extensions",
             "--disable-background-networking", "--remote-debugging-port=0",
             "--remote-allow-origins=*", f"--user-data-dir={self.profile}",
             # no network: every host resolves to nothing, any proxy use fails
             "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
             "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=self.log)
        port_file = pathlib.Path(self.profile, "DevToolsActivePort")
        deadline = time.time() + 60
        while not (port_file.exists() and len(port_file.read_text().splitlines()) >= 2):
            if self.process.poll() is not None or time.time() > deadline:
                raise RuntimeError(f"{program} did not start its DevTools endpoint")
            time.sleep(0.05)
        port, path = port_file.read_text().splitlines()[:2]
        self.ws = websocket.create_connection(f"ws://127.0.0.1:{port}{path}", timeout=60,
                                              suppress_origin=True)
        self.next_id = 0
        self.session = None
        self.events = []
        self.requests = []   # every request the page made: (url, allowed)
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget",
                                 {"targetId": target, "flatten": True})["sessionId"]

    def send(self, method, params=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if self.session and not method.startswith("Target."):
            message["sessionId"] = self.session
        self.ws.send(json.dumps(message))
        return self.next_id

    def handle(self, message):
        """An event: recorded; a paused request: let through if it is a file, else blocked."""
        self.events.append(message)
        if message.get("method") == "Fetch.requestPaused":
            p = message["params"]
            url = p["request"]["url"]
            allowed = url.startswith("file:")
            self.requests.append((url, allowed))
            if allowed:
                self.send("Fetch.continueRequest", {"requestId": p["requestId"]})
            else:
                self.send("Fetch.failRequest", {"requestId": p["requestId"],
                                                "errorReason": "BlockedByClient"})

    def call(self, method, params=None):
        """Sends a command and waits for its answer, handling the events meanwhile."""
        wanted = self.send(method, params)
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == wanted:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message.get("result", {})
            if "method" in message:
                self.handle(message)

    def wait_for(self, event, seconds=60):
        deadline = time.time() + seconds
        while not any(e.get("method") == event for e in self.events):
            if time.time() > deadline:
                raise RuntimeError(f"no {event} within {seconds} s")
            message = json.loads(self.ws.recv())
            if "method" in message:
                self.handle(message)

    def layout(self, width, media):
        self.call("Emulation.setEmulatedMedia", {"media": media})
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": SCREEN[1], "deviceScaleFactor": 1,
                   "mobile": False})
        result = self.call("Runtime.evaluate", {"expression": LAYOUT_JS,
                                                "returnByValue": True})
        return json.loads(result["result"]["value"])

    def close(self):
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)


def console_errors(events):
    """The console's errors, uncaught exceptions and error log entries, as text."""
    out = []
    for e in events:
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            out.append(" ".join(str(a.get("value", a.get("description", ""))) for a in p["args"]))
        elif m == "Runtime.exceptionThrown":
            out.append(p["exceptionDetails"].get("text", "exception"))
        elif m == "Log.entryAdded" and p["entry"].get("level") == "error":
            out.append(p["entry"].get("text", ""))
    return out


def layout_problems(layout, width, where):
    """What is laid out outside the page or with no size."""
    problems = []
    if layout["scrollWidth"] > layout["clientWidth"] + 1:
        problems.append(f"{where}: the page is {layout['scrollWidth']} px wide, more than its "
                        f"{layout['clientWidth']} px")
    for f in layout["figures"]:
        if not f["svg"] or not (f["width"] > 0 and f["height"] > 0):
            problems.append(f"{where}: figure {f['id']} has no size")
        elif f["left"] < -0.5 or f["right"] > width + 0.5:
            problems.append(f"{where}: figure {f['id']} spans {f['left']:.1f}..{f['right']:.1f} px "
                            f"of {width}")
    for k, t in enumerate(layout["tables"]):
        if not (t["width"] > 0 and t["height"] > 0) or t["right"] > width + 0.5:
            problems.append(f"{where}: table {k + 1} spans {t['left']:.1f}..{t['right']:.1f} px "
                            f"of {width}")
    return problems


def check(html, screenshot=None, program="chromium"):
    """The findings of one report (see the module's documentation)."""
    path = pathlib.Path(html).resolve()
    browser = Chromium(program)
    try:
        for domain in ("Page", "Runtime", "Log", "Network"):
            browser.call(f"{domain}.enable")
        browser.call("Fetch.enable", {"patterns": [{"urlPattern": "*"}]})
        browser.call("Emulation.setDeviceMetricsOverride",
                     {"width": SCREEN[0], "height": SCREEN[1], "deviceScaleFactor": 1,
                      "mobile": False})
        browser.call("Page.navigate", {"url": path.as_uri()})
        browser.wait_for("Page.loadEventFired")
        screen = browser.layout(SCREEN[0], "screen")
        if screenshot:
            shot = browser.call("Page.captureScreenshot", {"format": "png"})
            pathlib.Path(screenshot).write_bytes(base64.b64decode(shot["data"]))
        printed = browser.layout(PRINT_WIDTH_PX, "print")
        findings = {
            "report": str(path),
            "title": screen["title"],
            "console_errors": console_errors(browser.events),
            "blocked_requests": [u for u, allowed in browser.requests if not allowed],
            "requests": [u for u, _ in browser.requests],
            "figures": [{k: f[k] for k in ("id", "caption", "width", "height")}
                        for f in screen["figures"]],
            "tables": len(screen["tables"]),
            "images": screen["images"],
            "scripts": screen["scripts"],
            "problems": layout_problems(screen, screen["clientWidth"], "screen")
            + layout_problems(printed, PRINT_WIDTH_PX, "print"),
            "screenshot": screenshot,
        }
    finally:
        browser.close()
    if not findings["figures"]:
        findings["problems"].append("no figure")
    if findings["console_errors"]:
        findings["problems"].append(f"console errors: {findings['console_errors']}")
    if findings["blocked_requests"]:
        findings["problems"].append(f"requests leaving the file: {findings['blocked_requests']}")
    if findings["scripts"] or findings["images"]:
        findings["problems"].append(f"{findings['scripts']} scripts, {findings['images']} "
                                    "linked images (the report holds neither)")
    return findings


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("report")
    parser.add_argument("--screenshot")
    parser.add_argument("--chromium", default=os.environ.get("BOOMSIM_CHROMIUM", "chromium"))
    args = parser.parse_args()
    findings = check(args.report, args.screenshot, args.chromium)
    print(json.dumps(findings, indent=2))
    sys.exit(1 if findings["problems"] else 0)


if __name__ == "__main__":
    main()

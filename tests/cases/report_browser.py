#!/usr/bin/python3
"""Loads erosim report pages in a real headless browser and checks them (issue 19).

    report_browser.py --browser chromium-headless-shell --screenshots DIR REPORT.html...

For each page, opened from a file URL with the network off (the browser's emulated offline mode,
and a proxy that goes nowhere), it checks that:
  - the page loads, with no console error, no uncaught exception and no request off the machine;
  - every image and every SVG has a non-zero rendered size (an image also a decoded one);
  - every link resolves: a link into the folder names a file that exists, a #link an element.
It writes a screenshot of the whole page, DIR/<folder>_report.png, for a person to look at.

The browser is driven over the Chrome DevTools Protocol on a pipe (--remote-debugging-pipe: fd 3
to the browser, fd 4 back, messages ended by NUL), so Python's standard library is all it needs.
Exit code 0 when every page passes, 1 otherwise (each problem printed), 2 when the browser fails.
"""
import argparse
import base64
import json
import os
import select
import subprocess
import sys
import tempfile
import time
import urllib.parse
import pathlib

CHECKS_JS = r"""
(() => {
  const out = {images: [], svgs: [], links: [], fragments: [], counts: {}};
  for (const img of document.images) {
    const r = img.getBoundingClientRect();
    out.images.push({src: img.currentSrc || img.src, width: r.width, height: r.height,
                     natural: img.naturalWidth, complete: img.complete});
  }
  // the outermost SVG elements (a plot), not the ones nested inside them
  for (const svg of document.querySelectorAll('svg')) {
    if (svg.parentElement && svg.parentElement.closest('svg')) continue;
    const r = svg.getBoundingClientRect();
    out.svgs.push({label: svg.getAttribute('aria-label') || '', width: r.width, height: r.height,
                   children: svg.childElementCount});
  }
  for (const a of document.querySelectorAll('a[href]')) {
    const raw = a.getAttribute('href');
    if (raw.startsWith('#')) {
      out.fragments.push({href: raw, found: !!document.getElementById(decodeURIComponent(raw.slice(1)))});
    } else {
      out.links.push({href: raw, url: a.href});
    }
  }
  out.counts = {images: out.images.length, svgs: out.svgs.length, links: out.links.length,
                tables: document.querySelectorAll('table').length,
                scripts: document.querySelectorAll('script').length,
                height: document.documentElement.scrollHeight,
                title: document.title};
  return JSON.stringify(out);
})()
"""


class Browser:
    """One headless browser process, spoken to over its DevTools pipe."""

    def __init__(self, executable, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()

        def plumb():
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        args = [executable, "--headless", "--remote-debugging-pipe", "--user-data-dir=" + profile,
                "--no-first-run", "--no-default-browser-check", "--disable-gpu", "--disable-extensions",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                "--hide-scrollbars", "--mute-audio",
                # the network off: every request that is not a file would go to a closed port
                "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=<-loopback>",
                "--allow-file-access-from-files"]
        if os.geteuid() == 0:
            args.append("--no-sandbox")  # Chromium refuses to run its sandbox as root
        args.append("about:blank")
        # its own messages into a file (a pipe nobody reads would fill and stall it)
        self.stderr_path = os.path.join(profile, "browser-stderr.txt")
        with open(self.stderr_path, "wb") as err:
            self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=plumb, stdin=subprocess.DEVNULL,
                                         stdout=subprocess.DEVNULL, stderr=err)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def send(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        return self.next_id

    def receive(self, timeout):
        deadline = time.monotonic() + timeout
        while b"\0" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("the browser did not answer")
            ready, _, _ = select.select([self.from_browser], [], [], left)
            if ready:
                chunk = os.read(self.from_browser, 1 << 20)
                if not chunk:
                    raise ConnectionError("the browser closed its pipe")
                self.buffer += chunk
        message, _, self.buffer = self.buffer.partition(b"\0")
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout=30):
        wanted = self.send(method, params, session)
        while True:
            m = self.receive(timeout)
            if m.get("id") == wanted:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self.events.append(m)

    def wait_for(self, method, session, timeout=60):
        for i, m in enumerate(self.events):
            if m.get("method") == method and m.get("sessionId") == session:
                return self.events.pop(i)
        deadline = time.monotonic() + timeout
        while True:
            m = self.receive(max(0.1, deadline - time.monotonic()))
            if m.get("method") == method and m.get("sessionId") == session:
                return m
            self.events.append(m)

    def close(self):
        try:
            self.send("Browser.close")
            self.proc.wait(timeout=10)
        except Exception:
            self.proc.kill()
            self.proc.wait()


def local_path(url):
    parsed = urllib.parse.urlparse(url)
    return pathlib.Path(urllib.parse.unquote(parsed.path)) if parsed.scheme == "file" else None


def check_page(browser, report, screenshots):
    problems = []
    report = pathlib.Path(report).resolve()
    if not report.is_file():
        return [f"{report}: no such file"], {}
    target = browser.call("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Runtime", "Log", "Page", "Network"):
        browser.call(domain + ".enable", session=session)
    browser.call("Network.emulateNetworkConditions",
                 {"offline": True, "latency": 0, "downloadThroughput": -1, "uploadThroughput": -1},
                 session=session)
    browser.call("Emulation.setDeviceMetricsOverride",
                 {"width": 1280, "height": 900, "deviceScaleFactor": 1, "mobile": False}, session=session)
    browser.events.clear()
    nav = browser.call("Page.navigate", {"url": report.as_uri()}, session=session)
    if nav.get("errorText"):
        problems.append(f"navigation failed: {nav['errorText']}")
    browser.wait_for("Page.loadEventFired", session)
    time.sleep(0.3)  # let late console messages arrive

    result = browser.call("Runtime.evaluate", {"expression": CHECKS_JS, "returnByValue": True},
                          session=session)
    facts = json.loads(result["result"]["value"])

    # what the page said and asked for while it loaded
    for m in browser.events:
        if m.get("sessionId") != session:
            continue
        method, params = m.get("method"), m.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            problems.append("console error: " + " ".join(str(a.get("value", a.get("description", "")))
                                                         for a in params.get("args", [])))
        elif method == "Runtime.exceptionThrown":
            problems.append("uncaught exception: " + params.get("exceptionDetails", {}).get("text", ""))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            entry = params["entry"]
            problems.append(f"console error ({entry.get('source')}): {entry.get('text')} {entry.get('url', '')}")
        elif method == "Network.requestWillBeSent":
            url = params.get("request", {}).get("url", "")
            if not url.startswith(("file:", "data:", "about:")):
                problems.append("the page asked the network for " + url)
        elif method == "Network.loadingFailed":
            problems.append(f"a resource failed to load: {params.get('errorText')} ({params.get('type')})")

    for img in facts["images"]:
        if not (img["width"] > 0 and img["height"] > 0 and img["natural"] > 0 and img["complete"]):
            problems.append(f"image not rendered: {img}")
    for svg in facts["svgs"]:
        if not (svg["width"] > 0 and svg["height"] > 0 and svg["children"] > 0):
            problems.append(f"SVG not rendered: {svg}")
    for frag in facts["fragments"]:
        if not frag["found"]:
            problems.append(f"link {frag['href']} names no element of the page")
    csv_links = 0
    for link in facts["links"]:
        path = local_path(link["url"])
        if path is None:
            continue  # (none today: the page links only into its folder)
        if path.suffix == ".csv":
            csv_links += 1
        if not path.exists():
            problems.append(f"link {link['href']} -> {path}: no such file")
    facts["counts"]["csv_links"] = csv_links

    # the whole page as one image
    height = min(max(900, int(facts["counts"]["height"])), 16000)
    browser.call("Emulation.setDeviceMetricsOverride",
                 {"width": 1280, "height": height, "deviceScaleFactor": 1, "mobile": False}, session=session)
    shot = browser.call("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True},
                        session=session, timeout=60)
    name = report.parent.name + "_" + report.stem + ".png"
    png = pathlib.Path(screenshots) / name
    png.write_bytes(base64.b64decode(shot["data"]))
    facts["counts"]["screenshot"] = str(png)
    browser.call("Target.closeTarget", {"targetId": target})
    browser.events.clear()
    return problems, facts["counts"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--browser", required=True)
    ap.add_argument("--screenshots", required=True)
    ap.add_argument("reports", nargs="+")
    a = ap.parse_args()
    os.makedirs(a.screenshots, exist_ok=True)
    failed = False
    with tempfile.TemporaryDirectory(prefix="erosim-browser-") as profile:
        browser = Browser(a.browser, profile)
        try:
            for report in a.reports:
                problems, counts = check_page(browser, report, a.screenshots)
                print(f"{report}: {json.dumps(counts)}")
                for p in problems:
                    print(f"  FAIL {p}")
                failed |= bool(problems)
        except (TimeoutError, ConnectionError, RuntimeError) as e:
            browser.proc.kill()
            err = pathlib.Path(browser.stderr_path).read_text(errors="replace")[-2000:]
            print(f"browser failure: {e}\n{err}")
            return 2
        finally:
            browser.close()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

"""The published dashboard in a real browser (docs/gate.md, "Dashboard").

  dashboard_browser.py SCREENSHOT [SITE]

Without SITE: builds a history store whose counts follow a known construction (three workloads
over 14 commits, one of them 4 % slower from commit INJECTED on, one with paired time medians
too), publishes it with scripts/history.sh publish --no-gallery into a temporary folder and checks
it; with SITE, checks an existing site (only the generic checks: every case page has as many
points as its data island, no console error, no request outside SITE; the gallery's images load)
and keeps a screenshot of its last page with a regression marker.

Chromium (Debian chromium, headless) is driven over the DevTools protocol on a pipe
(--remote-debugging-pipe: JSON messages separated by NUL bytes on file descriptors 3 and 4), so
the check needs nothing but Python's standard library and reads the browser's own view: console
messages and exceptions (Runtime, Log), every request the page makes (Network), the DOM after
load. Checks: the index links one page per case; each case page's plot has one point per record
of the case (counted here from the store, not from the page's data), the regression marker is at
the injected commit's point (same index, same x position in the SVG), hovering a point shows its
commit's subject and change; no console error or exception, no request outside the site folder
(and a control page that logs an error and loads a file outside the folder fails both checks).
Keeps a screenshot of the regressed case's page at SCREENSHOT. Prints the load time of each page
(a measurement, not a check). Exit 0 all checks passed, 1 a check failed, 2 no chromium.
"""

import base64
import json
import os
import queue
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TOOLCHAIN = "gnu-0.0.0-synthetic"
COMMITS = 14
INJECTED = 9  # the first commit of the slower regressed case


class Browser:
    """One headless Chromium driven over --remote-debugging-pipe."""

    def __init__(self, profile):
        binary = shutil.which("chromium") or shutil.which("chromium-browser")
        if not binary:
            print("dashboard_browser: no chromium (install the Debian package chromium; scripts/setup.sh does)",
                  file=sys.stderr)
            sys.exit(2)
        to_browser, self.reader = os.pipe(), None
        from_browser = os.pipe()
        child_in, self.writer = to_browser
        self.reader, child_out = from_browser

        def descriptors():
            os.dup2(child_in, 3)
            os.dup2(child_out, 4)

        self.process = subprocess.Popen(
            [binary, "--headless", "--remote-debugging-pipe", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--no-default-browser-check", "--disable-extensions", "--disable-background-networking",
             "--disable-component-update", "--disable-sync", "--hide-scrollbars", "--window-size=1280,1000",
             "--user-data-dir=" + profile, "about:blank"],
            pass_fds=(3, 4), preexec_fn=descriptors, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(child_in)
        os.close(child_out)
        self.next_id = 0
        self.replies, self.events = {}, queue.Queue()
        self.lock = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        buffer = b""
        while True:
            chunk = os.read(self.reader, 1 << 16)
            if not chunk:
                with self.lock:
                    self.replies["closed"] = True
                    self.lock.notify_all()
                return
            buffer += chunk
            while b"\0" in buffer:
                message, buffer = buffer.split(b"\0", 1)
                data = json.loads(message)
                if "id" in data:
                    with self.lock:
                        self.replies[data["id"]] = data
                        self.lock.notify_all()
                else:
                    self.events.put(data)

    def call(self, method, session=None, timeout=30, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        os.write(self.writer, json.dumps(message).encode() + b"\0")
        deadline = time.time() + timeout
        with self.lock:
            while self.next_id not in self.replies:
                if "closed" in self.replies or time.time() > deadline:
                    raise RuntimeError("chromium gave no answer to %s" % method)
                self.lock.wait(0.1)
            reply = self.replies.pop(self.next_id)
        if "error" in reply:
            raise RuntimeError("%s: %s" % (method, reply["error"]))
        return reply.get("result", {})

    def close(self):
        try:
            self.call("Browser.close", timeout=5)
        except RuntimeError:
            pass
        try:
            self.process.wait(10)
        except subprocess.TimeoutExpired:
            self.process.kill()


class Page:
    def __init__(self, browser):
        self.browser = browser
        target = browser.call("Target.createTarget", url="about:blank")["targetId"]
        self.session = browser.call("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
        for domain in ("Page", "Runtime", "Network", "Log"):
            self.call(domain + ".enable")
        self.drain()

    def call(self, method, **params):
        return self.browser.call(method, session=self.session, **params)

    def drain(self):
        """(console errors, requested URLs, load seen) of the events since the last drain."""
        errors, urls, loaded = [], [], False
        while True:
            try:
                event = self.browser.events.get_nowait()
            except queue.Empty:
                return errors, urls, loaded
            if event.get("sessionId") != self.session:
                continue
            method, params = event.get("method"), event.get("params", {})
            if method == "Runtime.exceptionThrown":
                errors.append("exception: %s" % params["exceptionDetails"].get("text", ""))
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                errors.append("console.%s: %s" % (params["type"], " ".join(str(a.get("value", a.get("description")))
                                                                            for a in params.get("args", []))))
            elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
                errors.append("log: %s %s" % (params["entry"].get("text"), params["entry"].get("url", "")))
            elif method == "Network.requestWillBeSent":
                urls.append(params["request"]["url"])
            elif method == "Page.loadEventFired":
                loaded = True

    def open(self, url):
        """Navigates and waits for the load event; (errors, urls, seconds)."""
        started = time.time()
        self.call("Page.navigate", url=url)
        errors, urls, loaded = [], [], False
        while not loaded and time.time() - started < 30:
            time.sleep(0.02)
            more_errors, more_urls, loaded = self.drain()
            errors += more_errors
            urls += more_urls
        seconds = time.time() - started
        time.sleep(0.2)  # late console messages
        more_errors, more_urls, _ = self.drain()
        return errors + more_errors, urls + more_urls, seconds if loaded else None

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError("page script failed: %s" % result["exceptionDetails"].get("text"))
        return result["result"].get("value")


def shoot(page, path):
    page.call("Emulation.setDeviceMetricsOverride", width=1280, height=1000, deviceScaleFactor=1, mobile=False)
    shot = page.call("Page.captureScreenshot", format="png")["data"]
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as stream:
        stream.write(base64.b64decode(shot))
    print("screenshot: %s" % path)


def synthetic_repository(repo):
    """COMMITS empty commits with the subjects "synthetic commit I" (git holds the subjects the
    pages show); their ids, oldest first."""
    def git(*args, **env):
        return subprocess.run(["git", "-C", repo] + list(args), check=True, capture_output=True, text=True,
                              env=dict(os.environ, **env)).stdout.strip()
    os.makedirs(repo)
    git("init", "-q", "-b", "main")
    commits = []
    for i in range(COMMITS):
        date = "2026-12-%02dT10:00:00Z" % (1 + i)
        git("-c", "user.name=synthetic", "-c", "user.email=test@example.invalid", "commit", "-q", "--allow-empty",
            "-m", "synthetic commit %d" % i, GIT_COMMITTER_DATE=date, GIT_AUTHOR_DATE=date)
        commits.append(git("rev-parse", "HEAD"))
    return commits


def synthetic_store(store, commits):
    """Three workloads over COMMITS commits: steady (exactly stable), jitter (code changes of a
    few tenths of a percent at every commit), regressed (stable, then 4 % more from INJECTED on),
    and paired time medians of one benchmark at every other commit. Returns {case: points}."""
    records, parent = [], ""
    expected = {}
    for i in range(COMMITS):
        commit = commits[i]
        info = {"commit": commit, "parent": parent, "date": "2026-12-%02dT10:00:00Z" % (1 + i),
                "toolchain": TOOLCHAIN, "code_changed": i % 3 != 1}
        counts = {"workloads/steady": 5000000, "workloads/jitter": 8000000 + (i % 4) * 16000,
                  "workloads/regressed": 3000000 if i < INJECTED else 3120000}
        for case, count in counts.items():
            record = dict(info, case=case, mode="instructions", instructions=count)
            if case == "workloads/regressed" and i == INJECTED:
                record["functions"] = [{"function": "wsd::SyntheticKernel(int)", "where": "src/wsd/kernel.cc:12",
                                        "change": 120000}]
            records.append(record)
            expected.setdefault(case, {"instructions": 0, "time": 0})["instructions"] += 1
        if i % 2 == 0:
            records.append(dict(info, case="wsd_moments_bench/BM_Exact/ur10e/8", mode="time", seconds=4e-5 * (1 + 0.01 * i),
                                rounds=10, pairing="pair-%d" % i, machine="synthetic CPU, 2 cores", load=[1.0, 2.5]))
            expected.setdefault("wsd_moments_bench/BM_Exact/ur10e/8", {"instructions": 0, "time": 0})["time"] += 1
        parent = commit
    os.makedirs(os.path.join(store, TOOLCHAIN))
    with open(os.path.join(store, TOOLCHAIN, "records.jsonl"), "w", encoding="utf-8") as stream:
        for record in records:
            stream.write(json.dumps(record) + "\n")
    return expected


def main():
    if len(sys.argv) not in (2, 3):
        print("usage: dashboard_browser.py SCREENSHOT [SITE]", file=sys.stderr)
        return 2
    screenshot = os.path.abspath(sys.argv[1])
    scratch = tempfile.mkdtemp(prefix="wsd-dashboard.")
    failures = []

    def check(condition, message):
        if not condition:
            failures.append(message)
            print("FAIL: " + message)
    try:
        expected = None
        if len(sys.argv) == 3:
            site = os.path.abspath(sys.argv[2])
        else:
            store, site, repo = (os.path.join(scratch, name) for name in ("store", "site", "repo"))
            commits = synthetic_repository(repo)
            expected = synthetic_store(store, commits)
            subprocess.run(["bash", os.path.join(ROOT, "scripts", "history.sh"), "publish", site, "--store", store,
                            "--no-gallery", "--repo", repo], check=True)
        prefix = "file://" + urllib.parse.quote(site) + "/"
        browser = Browser(os.path.join(scratch, "profile"))
        try:
            page = Page(browser)
            errors, urls, seconds = page.open(prefix + "index.html")
            print("index.html: loaded in %s s" % ("%.3f" % seconds if seconds is not None else "(no load event)"))
            check(seconds is not None, "index.html fired no load event")
            check(not errors, "index.html: console errors %s" % errors)
            outside = [u for u in urls if not u.startswith(prefix)]
            check(not outside, "index.html requested outside the site: %s" % outside)
            links = page.evaluate("Array.from(document.querySelectorAll('td a')).map(a => [a.textContent, a.getAttribute('href')])")
            if expected is not None:
                check(sorted(name for name, _ in links) == sorted(expected),
                      "index lists %s, expected %s" % (sorted(n for n, _ in links), sorted(expected)))
                flags = page.evaluate("Array.from(document.querySelectorAll('.flag')).map(e => e.closest('tr').querySelector('a').textContent)")
                check(flags == ["workloads/regressed"], "index flags %s, expected only workloads/regressed" % flags)
            for case, href in links:
                errors, urls, seconds = page.open(prefix + href)
                print("%s (%s): loaded in %s s" % (href, case, "%.3f" % seconds if seconds is not None else "-"))
                check(seconds is not None, "%s fired no load event" % href)
                check(not errors, "%s: console errors %s" % (href, errors))
                outside = [u for u in urls if not u.startswith(prefix)]
                check(not outside, "%s requested outside the site: %s" % (href, outside))
                shown = page.evaluate("""(() => {
                  const svg = document.querySelector('#plot svg');
                  const data = JSON.parse(document.getElementById('case-data').textContent);
                  const centre = el => { const b = el.getBBox(); return [b.x + b.width / 2, b.y + b.height / 2]; };
                  const rendered = svg ? svg.getBoundingClientRect() : null;
                  return {svg: !!svg, width: rendered ? rendered.width : 0, height: rendered ? rendered.height : 0,
                          points: svg ? svg.querySelectorAll('[id^="pt-"]').length : 0,
                          timePoints: svg ? svg.querySelectorAll('[id^="tpt-"]').length : 0,
                          data: [data.instructions.length, data.time.length],
                          markers: svg ? Array.from(svg.querySelectorAll('[id^="regression-"]')).map(m => {
                            const i = parseInt(m.id.split('-')[1], 10);
                            const p = document.getElementById('pt-' + i);
                            return {i: i, commit: data.instructions[i].commit, marker: centre(m), point: p ? centre(p) : null};
                          }) : []};
                })()""")
                check(shown["svg"] and shown["width"] > 300 and shown["height"] > 100,
                      "%s: no plot rendered (%s)" % (href, shown))
                check([shown["points"], shown["timePoints"]] == shown["data"],
                      "%s: %d + %d points drawn, the page's data has %s" % (href, shown["points"], shown["timePoints"], shown["data"]))
                if expected is not None:
                    want = expected[case]
                    check([shown["points"], shown["timePoints"]] == [want["instructions"], want["time"]],
                          "%s: %d + %d points drawn, the store has %d + %d" % (
                              case, shown["points"], shown["timePoints"], want["instructions"], want["time"]))
                    markers = shown["markers"]
                    if case == "workloads/regressed":
                        injected = commits[INJECTED]
                        check(len(markers) == 1 and markers[0]["i"] == INJECTED and markers[0]["commit"] == injected,
                              "%s: regression markers %s, expected one at commit %d (%s)" % (
                                  case, [(m["i"], m["commit"][:7]) for m in markers], INJECTED, injected[:7]))
                        check(all(m["point"] and abs(m["marker"][0] - m["point"][0]) < 0.5 for m in markers),
                              "%s: the marker is not drawn at its point: %s" % (case, markers))
                        text = page.evaluate("""(() => {
                          const p = document.getElementById('pt-%d');
                          p.dispatchEvent(new MouseEvent('mouseenter'));
                          return document.getElementById('detail').textContent; })()""" % INJECTED)
                        check("synthetic commit %d" % INJECTED in text and "+4.00 %" in text and "SyntheticKernel" in text,
                              "%s: hovering the injected point shows %r" % (case, text))
                        shoot(page, screenshot)
                    else:
                        check(not markers, "%s: regression markers %s where none was injected" % (case, markers))
                elif shown["markers"] or href == links[-1][1]:  # an existing site: the last flagged page
                    shoot(page, screenshot)
            if expected is not None:
                # A control: a page of the site that requests a file outside it and logs an error
                # must be caught by the same two checks (they are not vacuous).
                with open(os.path.join(site, "control.html"), "w", encoding="utf-8") as stream:
                    stream.write('<!DOCTYPE html><html><body><img src="file://%s/outside.png">'
                                 '<script>console.error("control")</script></body></html>' % urllib.parse.quote(scratch))
                errors, urls, _ = page.open(prefix + "control.html")
                check(any("control" in e for e in errors), "the control page's console error was not seen: %s" % errors)
                check(any(not u.startswith(prefix) for u in urls), "the control page's outside request was not seen: %s" % urls)
            if expected is None and os.path.isfile(os.path.join(site, "gallery.html")):
                errors, urls, seconds = page.open(prefix + "gallery.html")
                print("gallery.html: loaded in %s s" % ("%.3f" % seconds if seconds is not None else "-"))
                images = page.evaluate("Array.from(document.images).map(i => [i.getAttribute('src'), i.complete && i.naturalWidth > 0])")
                check(images and all(ok for _, ok in images), "gallery.html: images not shown: %s" % [i for i in images if not i[1]])
                check(not errors, "gallery.html: console errors %s" % errors)
                outside = [u for u in urls if not u.startswith(prefix)]
                check(not outside, "gallery.html requested outside the site: %s" % outside)
                print("gallery.html: %d figures" % len(images))
        finally:
            browser.close()
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    print("dashboard_browser: %d checks failed" % len(failures) if failures else "dashboard_browser: all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

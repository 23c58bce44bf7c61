"""Headless Chromium driven through the DevTools protocol over a pipe (--remote-debugging-pipe):
no websocket and no npm package, only Debian's `chromium` and the standard library.

    with Browser() as b:
        page = b.open("file:///.../view.html", width=1280, height=800)
        page.evaluate("1 + 1")          # -> 2
        page.click(640, 400)
        png = page.screenshot()

Chromium reads commands from fd 3 and writes replies and events to fd 4, each message one JSON
object ended by a NUL byte. Console errors and uncaught exceptions of every page are collected
in Page.errors.
"""

import base64
import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time


def chromium_path():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


class CdpError(RuntimeError):
    pass


class Browser:
    def __init__(self, executable=None, timeout_s=30.0):
        self.executable = executable or chromium_path()
        if not self.executable:
            raise CdpError("no chromium on PATH (scripts/setup.sh installs Debian's chromium)")
        self.timeout_s = timeout_s
        self._id = 0
        self._buffer = b""
        self._events = []

    def __enter__(self):
        self.profile = tempfile.mkdtemp(prefix="throwcam-chromium-")
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()

        def child_fds():
            # Through copies above 4, since the pipes may themselves be fds 3 or 4; dup2 makes
            # 3 and 4 inheritable.
            read_end = fcntl.fcntl(to_chrome_r, fcntl.F_DUPFD, 10)
            write_end = fcntl.fcntl(from_chrome_w, fcntl.F_DUPFD, 10)
            os.dup2(read_end, 3)
            os.dup2(write_end, 4)

        args = [
            self.executable, "--headless", "--remote-debugging-pipe", "--no-sandbox",
            "--no-first-run", "--no-default-browser-check", "--disable-extensions",
            "--disable-background-networking", "--disable-sync", "--mute-audio",
            # WebGL on the CPU (no GPU on a CI machine): ANGLE over SwiftShader.
            "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
            "--user-data-dir=" + self.profile, "about:blank",
        ]
        # The pipes become fds 3 and 4 after the fork; close_fds would close them again (it
        # runs after preexec_fn), and Python's other descriptors are close-on-exec anyway.
        self.process = subprocess.Popen(args, preexec_fn=child_fds, close_fds=False,
                                        stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.DEVNULL)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        return self

    def __exit__(self, *exc):
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        os.close(self._to_chrome)
        os.close(self._from_chrome)
        shutil.rmtree(self.profile, ignore_errors=True)

    # --- the protocol ------------------------------------------------------------------
    def _send(self, message):
        os.write(self._to_chrome, json.dumps(message).encode() + b"\0")

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise CdpError("chromium did not answer in time")
            ready, _, _ = select.select([self._from_chrome], [], [], left)
            if not ready:
                continue
            chunk = os.read(self._from_chrome, 1 << 20)
            if not chunk:
                raise CdpError("chromium closed its pipe (exit status %s)" % self.process.poll())
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout_s=None):
        self._id += 1
        message = {"id": self._id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        self._send(message)
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._id:
                if "error" in reply:
                    raise CdpError("%s: %s" % (method, reply["error"].get("message")))
                return reply.get("result", {})
            self._events.append(reply)

    def pump(self, seconds=0.0):
        """Reads the events that arrive within `seconds`."""
        deadline = time.monotonic() + seconds
        while True:
            if b"\0" not in self._buffer:
                left = deadline - time.monotonic()
                ready, _, _ = select.select([self._from_chrome], [], [], max(0.0, left))
                if not ready:
                    return
            self._events.append(self._read_message(deadline + 1.0))

    def events(self, session):
        kept, mine = [], []
        for e in self._events:
            (mine if e.get("sessionId") == session else kept).append(e)
        self._events = kept
        return mine

    def open(self, url, width=1280, height=800):
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        page = Page(self, session)
        for domain in ("Page", "Runtime", "Log"):
            self.call(domain + ".enable", session=session)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False},
                  session=session)
        page.started = time.monotonic()
        self.call("Page.navigate", {"url": url}, session=session)
        return page


class Page:
    def __init__(self, browser, session):
        self.browser = browser
        self.session = session
        self.errors = []

    def _collect(self):
        for e in self.browser.events(self.session):
            method, params = e.get("method"), e.get("params", {})
            if method == "Runtime.exceptionThrown":
                d = params.get("exceptionDetails", {})
                text = d.get("exception", {}).get("description") or d.get("text")
                self.errors.append("exception: %s" % text)
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                args = [a.get("value", a.get("description", "")) for a in params.get("args", [])]
                self.errors.append("console.error: %s" % " ".join(str(a) for a in args))
            elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
                entry = params["entry"]
                self.errors.append("log: %s %s" % (entry.get("text"), entry.get("url", "")))

    def call(self, method, params=None):
        result = self.browser.call(method, params, session=self.session)
        self._collect()
        return result

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                "awaitPromise": True})
        if "exceptionDetails" in result:
            raise CdpError("%s: %s" % (expression, result["exceptionDetails"].get("text")))
        return result["result"].get("value")

    def wait_for(self, expression, timeout_s=20.0):
        """Polls `expression` until it is truthy; returns the seconds it took since open()."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            try:
                if self.evaluate(expression):
                    return time.monotonic() - self.started
            except CdpError:
                pass
            self.browser.pump(0.05)
            self._collect()
        raise CdpError("timed out waiting for " + expression)

    def click(self, x, y):
        for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
            params = {"type": kind, "x": x, "y": y}
            if kind != "mouseMoved":
                params.update({"button": "left", "clickCount": 1})
            self.call("Input.dispatchMouseEvent", params)
        self.browser.pump(0.2)
        self._collect()

    def screenshot(self):
        return base64.b64decode(self.call("Page.captureScreenshot", {"format": "png"})["data"])

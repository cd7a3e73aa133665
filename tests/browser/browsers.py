"""The real browsers the tests drive: Debian's headless Chromium and Firefox ESR.

Chromium: `--dump-dom` for values a page writes into its DOM, `--screenshot` for
pixels (../shared/research/browser-probes.md). Firefox has no --dump-dom: it is
driven over Marionette, the protocol geckodriver speaks to it. `make test`
installs both; a missing one fails the test with the package to install.
"""
import base64
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time


def installed(package, *names):
    """The first of names on PATH; without one, the test fails naming the package."""
    for name in names:
        if shutil.which(name):
            return shutil.which(name)
    print(f"{package} is not installed (make test installs it: apt-get install {package})")
    sys.exit(1)


def chromium_exe():
    return installed("chromium", "chromium", "chromium-browser")


def firefox_exe():
    return installed("firefox-esr", "firefox-esr", "firefox")


def chromium_screenshot(url, width, height, out):
    """The page at exactly width x height CSS px (device scale 1)."""
    subprocess.run([chromium_exe(), "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                    "--force-device-scale-factor=1", f"--window-size={width},{height}",
                    "--screenshot=" + out, url],
                   check=True, capture_output=True, timeout=120)


class Firefox:
    """Headless Firefox driven over Marionette, the protocol geckodriver
    speaks to it: length-prefixed JSON commands on a local socket. Firefox
    has no --dump-dom, so the page's result is read with a script."""

    def __init__(self, exe):
        self.profile = tempfile.mkdtemp(prefix="splice-firefox-")
        with open(os.path.join(self.profile, "user.js"), "w") as f:
            f.write('user_pref("marionette.port", 0);\n')  # any free port, written to the profile
        self.proc = subprocess.Popen([exe, "--headless", "--marionette", "--no-remote", "--profile", self.profile],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.sock, self.buf, self.id = None, b"", 0
        port_file = os.path.join(self.profile, "MarionetteActivePort")
        deadline = time.time() + 120
        while True:
            if self.proc.poll() is not None:
                raise RuntimeError(f"firefox exited with status {self.proc.returncode} before Marionette started")
            if time.time() > deadline:
                raise RuntimeError("firefox: Marionette did not start within 120 s")
            try:
                port = int(open(port_file).read().strip())
                self.sock = socket.create_connection(("127.0.0.1", port), timeout=120)
                break
            except (OSError, ValueError):
                time.sleep(0.1)
        self.read()  # the server's greeting
        self.call("WebDriver:NewSession", {"capabilities": {}})

    def read(self):
        while b":" not in self.buf:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise RuntimeError("firefox closed the Marionette connection")
            self.buf += chunk
        n, rest = self.buf.split(b":", 1)
        n = int(n)
        while len(rest) < n:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise RuntimeError("firefox closed the Marionette connection")
            rest += chunk
        self.buf = rest[n:]
        return json.loads(rest[:n])

    def call(self, name, params):
        self.id += 1
        msg = json.dumps([0, self.id, name, params]).encode()
        self.sock.sendall(str(len(msg)).encode() + b":" + msg)
        while True:
            r = self.read()
            if r[0] == 1 and r[1] == self.id:
                if r[2]:
                    raise RuntimeError(f"firefox: {name}: {r[2]}")
                return r[3]

    def values(self, html_path):
        self.call("WebDriver:Navigate", {"url": "file://" + os.path.abspath(html_path)})
        deadline = time.time() + 120
        while True:
            text = self.call("WebDriver:ExecuteScript",
                             {"script": "return document.getElementById('result').textContent", "args": []})["value"]
            if text.startswith("["):
                return json.loads(text)
            if text != "pending" or time.time() > deadline:
                raise RuntimeError("firefox: no result in the page: " + text[:200])
            time.sleep(0.1)

    def close(self):
        try:
            self.call("Marionette:Quit", {})
        except Exception:
            pass
        try:
            self.proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)

    def screenshot(self, url, width, height, out):
        """The page's first <img> as PNG, at its own size in CSS px (an
        element screenshot: the window's chrome and Firefox's smallest
        window width do not enter)."""
        self.call("WebDriver:SetWindowRect", {"width": max(width, 600) + 100, "height": height + 200})
        self.call("WebDriver:Navigate", {"url": url})
        img = self.call("WebDriver:FindElement", {"using": "css selector", "value": "img"})["value"]
        ref = next(iter(img.values()))
        png = self.call("WebDriver:TakeScreenshot", {"id": ref, "full": False, "hash": False})["value"]
        with open(out, "wb") as f:
            f.write(base64.b64decode(png))

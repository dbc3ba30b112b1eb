"""The three.js viewer page on 127.0.0.1, and headless Chromium to run it.

``PageServer`` serves the bundled page (``surfmaps/render/three/``: index.html and viewer.js,
the SURFMAPS_parallax plugin with three.js, and KTX2Loader's Basis Universal transcoder
basis_transcoder.js/.wasm, all built by viewers/three/scripts/build.mjs), the asset's folder under ``/asset/`` and a ``job.json`` saying what the page does (view, preview
or validate; viewers/three/src/app.js). The page posts back console warnings and errors
(``/log``), raw result bytes (``/data/NAME``) and a summary (``/done``). Nothing else is served:
only files inside the asset's folder, by their path relative to it.

``run_headless(asset, job)`` starts the server on a free port, runs Debian's ``chromium``
headless (SwiftShader WebGL2, a fresh profile, no network besides the page) until the page is
done, and returns a ``PageResult``. ``SURFMAPS_CHROMIUM`` names another Chromium binary.
"""

from __future__ import annotations

import importlib.resources
import json
import os
import shutil
import signal
import subprocess
import tempfile
import threading
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import unquote, urlsplit

from surfmaps.errors import RenderUnavailableError, UsageError

#: Chromium's flags for a headless, offline, throw-away run with WebGL2 on the CPU.
CHROMIUM_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--use-angle=swiftshader",
                  "--enable-unsafe-swiftshader", "--mute-audio", "--hide-scrollbars")
#: Binaries tried in turn (Debian's package installs ``chromium``).
CHROMIUM_NAMES = ("chromium", "chromium-browser")
#: Seconds a headless page may take before it is stopped.
DEFAULT_TIMEOUT = 120.0
#: Largest request body the page may post (a 2048² float32 RGBA read-back is 64 MiB).
MAX_POST_BYTES = 1 << 27

_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
          ".json": "application/json", ".glb": "model/gltf-binary",
          ".gltf": "model/gltf+json", ".bin": "application/octet-stream", ".png": "image/png",
          ".jpg": "image/jpeg", ".jpeg": "image/jpeg", ".txt": "text/plain; charset=utf-8",
          ".wasm": "application/wasm", ".ktx2": "image/ktx2"}
#: The page's own files, served from its folder by name (the transcoder: KTX2Loader's
#: setTranscoderPath is the page's folder; its worker gets both from the page, not by URL).
PAGE_FILES = ("index.html", "viewer.js", "basis_transcoder.js", "basis_transcoder.wasm")


def page_folder() -> str:
    """The bundled page's folder (package data)."""
    return os.fspath(importlib.resources.files("surfmaps.render").joinpath("three"))


def three_version() -> str:
    """The three.js version the bundle was built with (three-version.txt beside it)."""
    with open(os.path.join(page_folder(), "three-version.txt"), encoding="utf-8") as file:
        return file.read().strip()


def find_chromium() -> str | None:
    """Path of the Chromium binary (``SURFMAPS_CHROMIUM``, else ``CHROMIUM_NAMES``), or None."""
    named = os.environ.get("SURFMAPS_CHROMIUM")
    if named:
        return shutil.which(named)
    for name in CHROMIUM_NAMES:
        found = shutil.which(name)
        if found:
            return found
    return None


@dataclass
class PageResult:
    """What the page sent back: summary (its /done JSON), data (name -> bytes), logs
    ([{level, text}] console warnings and errors)."""

    summary: dict
    data: dict[str, bytes] = field(default_factory=dict)
    logs: list[dict] = field(default_factory=list)


class PageServer:
    """The page, the asset's folder and job.json on 127.0.0.1 (port 0 = a free one), in a
    background thread; ``url`` is the page's address. Use as a context manager. on_post:
    called with ("log", {level, text}) and ("done", summary) as the page posts them."""

    def __init__(self, asset: str, job: dict, port: int = 0, on_post=None):
        self.asset_folder = os.path.dirname(os.path.abspath(asset))
        self.asset_name = os.path.basename(asset)
        self.job = dict(job, asset="asset/" + self.asset_name)
        self.page = page_folder()
        self.data: dict[str, bytes] = {}
        self.logs: list[dict] = []
        self.summary: dict | None = None
        self.done = threading.Event()
        self.on_post = on_post or (lambda kind, payload: None)
        try:
            self.httpd = ThreadingHTTPServer(("127.0.0.1", port), self._handler())
        except OSError as error:
            raise UsageError(f"127.0.0.1:{port}: cannot listen ({error.strerror})") from error
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.httpd.server_address[1]}/"

    def __enter__(self) -> PageServer:
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()

    def _file(self, path: str) -> str | None:
        """The file a GET path names, or None (outside the served folders, or missing)."""
        if path == "/":
            return os.path.join(self.page, "index.html")
        if path[1:] in PAGE_FILES:
            return os.path.join(self.page, path[1:])
        if path.startswith("/asset/"):
            wanted = os.path.realpath(os.path.join(self.asset_folder, path[len("/asset/"):]))
            inside = os.path.commonpath([wanted, os.path.realpath(self.asset_folder)])
            if inside == os.path.realpath(self.asset_folder) and os.path.isfile(wanted):
                return wanted
        return None

    def _handler(self):
        server = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args):  # the page's requests are not news
                pass

            def _send(self, status: int, body: bytes, kind: str) -> None:
                self.send_response(status)
                self.send_header("Content-Type", kind)
                self.send_header("Content-Length", str(len(body)))
                self.send_header("Cache-Control", "no-store")
                self.end_headers()
                self.wfile.write(body)

            def _from_this_page(self) -> bool:
                """Only a page loaded from this server's own address is answered (a Host of
                another name is a DNS-rebinding page trying to read the asset's folder)."""
                port = server.httpd.server_address[1]
                if self.headers.get("Host") in (f"127.0.0.1:{port}", f"localhost:{port}"):
                    return True
                self._send(403, b"forbidden", "text/plain")
                return False

            def do_GET(self):
                if not self._from_this_page():
                    return
                path = unquote(urlsplit(self.path).path)
                if path == "/job.json":
                    self._send(200, json.dumps(server.job).encode(), _TYPES[".json"])
                    return
                if path == "/favicon.ico":
                    self._send(204, b"", "image/x-icon")
                    return
                found = server._file(path)
                if found is None:
                    self._send(404, b"not found", "text/plain")
                    return
                with open(found, "rb") as file:
                    body = file.read()
                kind = _TYPES.get(os.path.splitext(found)[1].lower(), "application/octet-stream")
                self._send(200, body, kind)

            def do_POST(self):
                if not self._from_this_page():
                    return
                length = int(self.headers.get("Content-Length") or 0)
                if length > MAX_POST_BYTES:
                    self._send(413, b"too large", "text/plain")
                    return
                body = self.rfile.read(length)
                path = urlsplit(self.path).path
                if path == "/log":
                    server.logs.append(json.loads(body))
                    server.on_post("log", server.logs[-1])
                elif path.startswith("/data/"):
                    server.data[path[len("/data/"):]] = body
                elif path == "/done":
                    server.summary = json.loads(body)
                    server.done.set()
                    server.on_post("done", server.summary)
                else:
                    self._send(404, b"not found", "text/plain")
                    return
                self._send(200, b"ok", "text/plain")

        return Handler


def chromium_command(binary: str, url: str, profile: str, size=(800, 600)) -> list[str]:
    """Chromium's command line for a headless run of ``url`` with a fresh ``profile``."""
    return [binary, *CHROMIUM_FLAGS, f"--user-data-dir={profile}",
            f"--window-size={int(size[0])},{int(size[1])}", "--enable-logging=stderr", "--v=0",
            url]


class Chromium:
    """Headless Chromium on ``url`` with a fresh profile, as a context manager: its stderr
    lines collect in ``stderr``; leaving stops it and its helpers and removes the profile.
    RenderUnavailableError (exit code 3) when no Chromium is installed."""

    def __init__(self, url: str, what: str):
        self.binary = find_chromium()
        if self.binary is None:
            raise RenderUnavailableError(f"{what}: no Chromium to run the three.js viewer in "
                                         f"(Debian: apt-get install chromium; or set "
                                         f"SURFMAPS_CHROMIUM)")
        self.url = url
        self.stderr: list[str] = []

    def __enter__(self) -> Chromium:
        self._profile = tempfile.TemporaryDirectory(prefix="surfmaps-chromium-")
        self.process = subprocess.Popen(
            chromium_command(self.binary, self.url, self._profile.name),
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
            start_new_session=True)
        self._reader = threading.Thread(target=lambda: self.stderr.extend(
            line.decode("utf-8", "replace") for line in self.process.stderr), daemon=True)
        self._reader.start()
        return self

    def __exit__(self, *exc) -> None:
        _stop(self.process)
        self._reader.join(timeout=5)
        self._profile.cleanup()

    def last_line(self) -> str:
        return next((line.strip() for line in reversed(self.stderr) if line.strip()), "")

    def console(self) -> list[dict]:
        """The browser's own console warnings and errors in its log (WebGL's messages reach
        the console without going through console.warn): ``:CONSOLE`` lines that are not the
        page's console.warn/error calls (those are posted)."""
        return [{"level": "browser", "text": line.strip()} for line in self.stderr
                if ":CONSOLE" in line and ("WARNING" in line or "ERROR" in line)
                and "/viewer.js" not in line]


def run_headless(asset: str, job: dict, *, timeout: float = DEFAULT_TIMEOUT) -> PageResult:
    """Run the page on ``job`` for ``asset`` in headless Chromium until it posts /done.

    RenderUnavailableError (exit code 3) when no Chromium is installed, or when the page
    does not finish within ``timeout`` seconds or Chromium exits first (its last stderr line
    in the message)."""
    with PageServer(asset, job) as server:
        with Chromium(server.url, asset) as chromium:
            finished = _wait(server, chromium.process, timeout)
        if not finished:
            last = chromium.last_line()
            raise RenderUnavailableError(
                f"{asset}: the three.js viewer did not finish in headless Chromium within "
                f"{timeout:g} s" + (f" ({last})" if last else ""))
        return PageResult(summary=server.summary or {}, data=dict(server.data),
                          logs=list(server.logs) + chromium.console())


def _wait(server: PageServer, process: subprocess.Popen, timeout: float) -> bool:
    """Wait until the page is done (True), Chromium exits or ``timeout`` passes (False)."""
    waited = 0.0
    while waited < timeout:
        if server.done.wait(0.1):
            return True
        if process.poll() is not None:
            return server.done.is_set()
        waited += 0.1
    return False


def _stop(process: subprocess.Popen) -> None:
    """End Chromium and its helper processes (its own process group)."""
    if process.poll() is None:
        try:
            os.killpg(process.pid, signal.SIGTERM)
            process.wait(timeout=5)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            process.wait()

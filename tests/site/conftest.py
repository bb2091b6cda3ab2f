"""Fixtures for the site checks: the built site served on loopback, and headless Chromium.

Where the site or Chromium is missing these tests are *skipped with the reason*, except when
``ADVG_SITE_REQUIRED`` is set (``make site`` sets it under CI): then they fail, so CI can never
pass them silently.
"""

from __future__ import annotations

import functools
import http.server
import os
import shutil
import threading
from pathlib import Path

import pytest
from sitepages import SITE

REQUIRED = bool(os.environ.get("ADVG_SITE_REQUIRED"))

# Chromium flags that keep it from reaching for Google's services on a closed network.
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--disable-quic",
]


def _unavailable(reason: str):
    if REQUIRED:
        pytest.fail(f"{reason} (required here: ADVG_SITE_REQUIRED is set)")
    pytest.skip(reason)


def chromium_path() -> str | None:
    found = (
        os.environ.get("CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
    )
    return found if found and Path(found).exists() else None


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):  # keep pytest output readable
        pass


@pytest.fixture(scope="session")
def site_url():
    if not (SITE / "index.html").exists():
        _unavailable(f"the site is not built ({SITE} has no index.html): run `make site-build`")
    handler = functools.partial(_QuietHandler, directory=str(SITE))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="session")
def browser(tmp_path_factory):
    path = chromium_path()
    if path is None:
        _unavailable("Chromium not found (apt-get install chromium; .ci/run does it)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=path, args=CHROMIUM_ARGS)
        yield browser
        browser.close()

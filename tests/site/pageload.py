"""A page of the built site opened in headless Chromium as a reader opens it, with what the
browser saw on the way: ``open_page`` and ``wait_until_ready``.

Nothing leaves the machine: a request to another host is refused and recorded. Console
errors, uncaught exceptions and failed requests are recorded too, for as long as the page is
open; ``received`` lists what the page has loaded and its size.

The refusal is the browser's own: its contexts send every request to a proxy that is not there
(``NOWHERE``), which only the site's address bypasses. Playwright's request routing would
refuse them as well, but it switches the browser's cache off, and a reader's browser keeps
the theme's files from one page to the next (``open_in``).
"""

from __future__ import annotations

import socket
from dataclasses import dataclass, field
from urllib.parse import urlsplit

from sitepages import print_book

PHONE = {"width": 390, "height": 844}
DESKTOP = {"width": 1280, "height": 800}

# What "the page is ready" means here, awaited directly: typeset, its fonts loaded, every image
# decoded, the reader script's work done (solution toggles named). Not "networkidle", which a
# busy machine missed by 90 s once in CI.
READY = """() => document.readyState === 'complete'
  && [...document.images].every(i => i.complete)
  && !document.documentElement.classList.contains('mathjax-pending')
  && [...document.querySelectorAll('.solution .toggle-button')]
       .every(b => b.hasAttribute('aria-label'))"""

# Two animation frames: layout, and the ResizeObservers of reader.js, have caught up.
SETTLED = "() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))"
# After a resize the theme (300 ms) and reader.js (200 ms) debounce their tab-stop updates; a
# timer set after the resize event, for longer, runs after theirs.
DEBOUNCED_MS = 350


SITE_HOST = "127.0.0.1"  # where the site checks serve the site (conftest.site_url)


def _refusing_port() -> int:
    """A port on this machine that refuses connections for as long as the tests run: bound,
    never listening, and kept, so no other program can take it."""
    held = socket.socket()
    held.bind((SITE_HOST, 0))
    _HELD.append(held)
    return held.getsockname()[1]


_HELD: list[socket.socket] = []
# Every request goes to this proxy, which refuses it, except requests to the site's address.
NOWHERE = {"server": f"http://{SITE_HOST}:{_refusing_port()}", "bypass": SITE_HOST}


def new_context(browser, viewport, *, dark=False, javascript=True):
    """A fresh browser context at ``viewport`` in the dark or light colour scheme, from which
    no request leaves the machine (``NOWHERE``)."""
    return browser.new_context(
        viewport=viewport,
        color_scheme="dark" if dark else "light",
        java_script_enabled=javascript,
        proxy=NOWHERE,
    )


def on_the_site(url: str) -> bool:
    """Whether a request for ``url`` stays on the machine: the site's address, or data:/blob:."""
    parts = urlsplit(url)
    return parts.hostname == SITE_HOST or parts.scheme in ("data", "blob")


@dataclass
class Visit:
    """An open page and what the browser recorded while it was open."""

    context: object
    page: object
    outside: list[str] = field(default_factory=list)  # requests to other hosts (refused)
    console: list[str] = field(default_factory=list)  # console errors, uncaught exceptions
    failed: list[str] = field(default_factory=list)  # requests on the site that failed
    own_context: bool = True  # closing the visit closes its context (else the page alone)

    def close(self):
        (self.context if self.own_context else self.page).close()


def open_page(browser, url, viewport, *, dark=False, javascript=True, block=None) -> Visit:
    """A fresh context and page at ``url`` (loaded: the "load" event has fired), at
    ``viewport``, in the dark or light colour scheme; ``block``: a URL pattern whose requests
    are refused (e.g. MathJax's, to see the page before it has run)."""
    context = new_context(browser, viewport, dark=dark, javascript=javascript)
    return _visit(context, url, block=block)


def open_in(context, url) -> Visit:
    """A new page at ``url`` in ``context`` (made by ``new_context``), at its viewport and
    colour scheme: a reader's browser that has shown other pages of the site before, so that
    the theme's scripts, styles and fonts come from its cache, compiled once. Recorded as
    ``open_page`` records; closing the visit closes the page, not the context."""
    visit = _visit(context, url)
    visit.own_context = False
    return visit


def _visit(context, url, *, block=None) -> Visit:
    page = context.new_page()
    visit = Visit(context, page)

    def failed(request):  # a request elsewhere always fails (NOWHERE): it is recorded so
        (visit.failed if on_the_site(request.url) else visit.outside).append(request.url)

    page.add_init_script(f"performance.setResourceTimingBufferSize({RESOURCE_ENTRIES})")

    def console(message):
        if message.type == "error":  # with the resource's address, for a failed load
            visit.console.append(f"{message.text} ({message.location.get('url', '')})")

    page.on("console", console)
    page.on("pageerror", lambda e: visit.console.append(f"uncaught: {e}"))
    page.on("requestfailed", failed)
    if block:
        page.route(block, lambda route: route.abort())
    page.goto(url, wait_until="load")
    return visit


RESOURCE_ENTRIES = 100_000  # the browser's default, 250, would drop a large page's entries
# (not the browser's own request for /favicon.ico, which the book does not have)
RECEIVED = """() => [...performance.getEntriesByType('navigation'),
                    ...performance.getEntriesByType('resource')]
  .filter(e => new URL(e.name).pathname !== '/favicon.ico')
  .map(e => [e.name, e.decodedBodySize])"""


def received(page) -> list[tuple[str, int]]:
    """Every document, script, stylesheet, font and image the page has loaded so far, with its
    size in bytes as received, uncompressed (the browser's resource timing: asking Playwright
    for each response's body would cost more than the page's load). A file the browser had
    cached is listed with its size too, so a page weighs the same on a first visit and later."""
    return [tuple(e) for e in page.evaluate(RECEIVED)]


def wait_until_ready(page, timeout_ms=60_000):
    """Wait until the page is as ``make pdf`` prints it (typeset, fonts loaded, images
    decoded: ``print_book.wait_until_printable``) and ``READY`` holds."""
    print_book.wait_until_printable(page, timeout_ms)
    page.wait_for_function(READY, timeout=timeout_ms)


def settle(page):
    page.evaluate(SETTLED)


def colour_scheme(page, mode: str):
    """Switch the open page's colour scheme to ``mode`` ("light" or "dark") as a reader's
    system setting does, and wait until the theme has followed."""
    page.emulate_media(color_scheme=mode)
    page.wait_for_function(f"() => document.documentElement.dataset.theme === '{mode}'")
    settle(page)


def resize(page, viewport):
    """Resize the open page to ``viewport`` and wait until every resize handler has run, as it
    has for a reader a moment after turning a phone (scroll boxes made tab stops or not)."""
    page.set_viewport_size(viewport)
    settle(page)  # the resize event has been dispatched
    page.evaluate(f"() => new Promise(r => setTimeout(r, {DEBOUNCED_MS}))")
    settle(page)

"""Every page of the built site, opened in headless Chromium as a reader would.

Per page: math is typeset by the self-hosted MathJax (no raw TeX delimiters left), no request
leaves the machine, the console shows no errors (apart from the documented harmless ones
below), and every image has alt text. Over the whole site: every internal link resolves,
anchors included.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import pytest
from playwright.sync_api import TimeoutError as PlaywrightTimeout
from sitepages import SITE, site_pages

pytestmark = pytest.mark.site

PAGES = site_pages()
REDIRECT = re.compile(r'<meta http-equiv="Refresh" content="\d+; url=([^"]+)"', re.I)

# Console messages that are harmless and expected, each with the reason.
HARMLESS_CONSOLE = [
    # Chromium asks every site for /favicon.ico; the book has none, the server answers 404.
    re.compile(r"Failed to load resource: the server responded with a status of 404 .*favicon"),
]

# Text nodes outside code, scripts and typeset math that still hold TeX delimiters.
RAW_TEX_JS = r"""
() => {
  const skip = new Set(["SCRIPT", "STYLE", "PRE", "CODE", "TEXTAREA", "MJX-CONTAINER"]);
  const found = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    let el = node.parentElement, inside = false;
    while (el) { if (skip.has(el.tagName)) { inside = true; break; } el = el.parentElement; }
    if (!inside && /\\\(|\\\[|\$\$/.test(node.textContent))
      found.push(node.textContent.slice(0, 80));
  }
  return found;
}
"""


def page_id(path: Path) -> str:
    return str(path.relative_to(SITE))


def test_site_is_built_and_served(site_url, browser):
    assert PAGES, "the built site has no pages"
    assert (SITE / "_static" / "mathjax" / "tex-chtml.js").exists(), "MathJax is not self-hosted"


@pytest.mark.parametrize("path", PAGES, ids=[page_id(p) for p in PAGES])
def test_page(path, site_url, browser):
    redirect = REDIRECT.search(path.read_text(encoding="utf-8"))
    if redirect:
        # index.html only forwards the reader to the first chapter, which has its own test
        target = (path.parent / redirect.group(1)).resolve()
        assert target in PAGES, f"{page_id(path)} forwards to {redirect.group(1)}, not a page"
        return
    url = f"{site_url}/{page_id(path)}"
    origin = urlsplit(site_url).netloc
    outside, console, failed = [], [], []

    context = browser.new_context()
    page = context.new_page()

    def route(route):
        if urlsplit(route.request.url).netloc not in (origin, ""):
            outside.append(route.request.url)
            route.abort()
        else:
            route.continue_()

    page.route("**/*", route)
    page.on("console", lambda m: m.type == "error" and console.append(m.text))
    page.on("pageerror", lambda e: console.append(f"uncaught: {e}"))
    page.on("requestfailed", lambda r: failed.append(r.url))
    problems = []  # every problem on the page is reported, not only the first
    try:
        response = page.goto(url, wait_until="load")
        assert response is not None and response.ok, (
            f"{url} answered {response and response.status}"
        )
        has_math = page.evaluate("() => document.querySelector('.math') !== null")
        if has_math:
            try:
                page.wait_for_function(
                    "() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                    timeout=10_000,
                )
                page.evaluate("() => MathJax.startup.promise")
            except PlaywrightTimeout:
                problems.append("the page has math but MathJax did not start within 10 s")
            typeset = page.evaluate("() => document.querySelectorAll('mjx-container').length")
            if typeset == 0:
                problems.append("the page has math but none of it was typeset")
            errors = page.evaluate("() => document.querySelectorAll('mjx-merror').length")
            if errors:
                problems.append(f"MathJax could not typeset {errors} formula(s)")
        raw = page.evaluate(RAW_TEX_JS)
        if raw:
            problems.append(f"raw TeX left on the page: {raw[:3]}")
        no_alt = page.evaluate(
            "() => [...document.images].filter(i => !(i.getAttribute('alt') || '').trim())"
            ".map(i => i.outerHTML.slice(0, 100))"
        )
        if no_alt:
            problems.append(f"images without alt text: {no_alt[:3]}")
        broken = page.evaluate(
            "() => [...document.images].filter(i => i.complete && i.naturalWidth === 0)"
            ".map(i => (i.getAttribute('src') || '').slice(0, 80))"
        )
        if broken:
            problems.append(f"images that did not load: {broken[:3]}")
    finally:
        context.close()

    if outside:
        problems.append(f"requests left the machine: {outside[:5]}")
    real_errors = [m for m in console if not any(h.search(m) for h in HARMLESS_CONSOLE)]
    if real_errors:
        problems.append(f"console errors: {real_errors[:5]}")
    local_failures = [u for u in failed if u not in outside and "favicon" not in u]
    if local_failures:
        problems.append(f"requests that failed: {local_failures[:5]}")
    assert not problems, f"{page_id(path)}:\n- " + "\n- ".join(problems)


class _Links(HTMLParser):
    def __init__(self):
        super().__init__()
        self.hrefs: list[str] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if attrs.get("id"):
            self.ids.add(attrs["id"])
        if tag == "a" and attrs.get("name"):
            self.ids.add(attrs["name"])
        if tag in ("a", "link") and attrs.get("href"):
            self.hrefs.append(attrs["href"])
        if tag in ("img", "script") and attrs.get("src"):
            self.hrefs.append(attrs["src"])


def _parse(path: Path) -> _Links:
    parser = _Links()
    parser.feed(path.read_text(encoding="utf-8"))
    return parser


def test_internal_links_resolve(site_url):
    parsed = {p: _parse(p) for p in PAGES}
    broken = []
    for page, links in parsed.items():
        base = f"file://{page}"
        for href in links.hrefs:
            parts = urlsplit(href)
            if parts.scheme in ("http", "https", "mailto", "data", "javascript"):
                continue
            target = Path(unquote(urlsplit(urljoin(base, href)).path))
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                broken.append(f"{page_id(page)}: {href}")
                continue
            if parts.fragment and target.suffix == ".html":
                ids = parsed[target].ids if target in parsed else _parse(target).ids
                if unquote(parts.fragment) not in ids:
                    broken.append(f"{page_id(page)}: {href} (no such anchor)")
    assert not broken, f"{len(broken)} broken internal link(s): {broken[:10]}"

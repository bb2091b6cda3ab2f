"""Every page of the built site, opened once in headless Chromium and checked as each of its
readers meets it: on a desktop, on a phone in dark, in print.

``test_page`` opens a page at 1280 px in light and, in that one visit:

- checks the site's own rules: math is typeset by the self-hosted MathJax (no raw TeX
  delimiters left, every formula inside a ``.math`` element, where the site's CSS hides it
  until it is typeset: ``test_reader.test_math_is_hidden_until_typeset_and_shown_without_js``
  checks that rule once), no request leaves the machine, the console shows no errors (apart
  from the documented harmless ones below), every image has alt text and loads;
- prints the page if it is a chapter of the book, as ``make pdf`` does, from the page as
  loaded (``print_book.print_chapter``), and checks the printout
  (``print_checks.chapter_problems``);
- opens the solutions and folded cells (as printing does) and runs the reader checks at
  1280 px (``reader_checks.desktop_problems``: axe, tab stops, solution toggles, weight), so
  that every axe rule sees what a reader sees who opens them all (axe leaves folded content
  out as hidden);
- measures every figure at 1280 and 1600 px and printed
  (``figure_checks.desktop_and_print_problems``);
- resizes to 390 px, as a phone shows the page, measures every figure there in light
  (``figure_checks.phone_problems``), switches to the dark colour scheme and runs the reader
  checks there (``reader_checks.phone_problems``), the opened solutions included, and measures
  every figure again in dark. (In this order the page is laid out anew six times: for print
  and back, at 1600 px, at the printed width, at 390 px, in dark; on a long chapter each
  costs up to half a second.)

Every problem on the page is reported, not only the first. Over the whole site: every internal
link resolves, anchors included.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import figure_checks
import pytest
import reader_checks
from pageload import DESKTOP, PHONE, colour_scheme, new_context, open_in, resize, wait_until_ready
from playwright.sync_api import TimeoutError as PlaywrightTimeout
from print_checks import PRINTED, chapter_problems, chapters
from sitepages import SITE, print_book, site_pages

pytestmark = pytest.mark.site

PAGES = site_pages()
CHAPTERS = chapters()

# Console messages that are harmless and expected, each with the reason.
HARMLESS_CONSOLE = [
    # Chromium asks every site for /favicon.ico; the book has none, the server answers 404.
    re.compile(r"Failed to load resource: the server responded with a status of 404 .*favicon"),
    # axe-core fetches each @import-ed stylesheet to read its rules, and resolves the theme's
    # `@import "../basic.css"` (in _static/styles/theme.css) against the page rather than the
    # stylesheet. Chromium loads the real one, _static/basic.css; a 404 for that still counts.
    re.compile(r"status of 404 \(File not found\) \(http://[^/]+/(chapters/)?basic\.css\)$"),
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
    assert len(CHAPTERS) >= 2, f"the site's navigation lists {CHAPTERS}"
    assert set(CHAPTERS) <= {page_id(p) for p in PAGES}, "a chapter has no page"


def site_problems(page) -> list[str]:
    """The page as loaded and typeset: its math typeset, inside ``.math``, no raw TeX; its
    images with alt text, loaded."""
    problems = []
    if page.evaluate("() => document.querySelector('.math') !== null"):
        if page.evaluate("() => document.querySelectorAll('mjx-container').length") == 0:
            problems.append("the page has math but none of it was typeset")
        errors = page.evaluate("() => document.querySelectorAll('mjx-merror').length")
        if errors:
            problems.append(f"MathJax could not typeset {errors} formula(s)")
    outside_math = page.evaluate(
        "() => [...document.querySelectorAll('mjx-container')].filter(m => !m.closest('.math'))"
        ".length"
    )
    if outside_math:
        problems.append(f"{outside_math} formula(s) typeset outside a .math element")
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
    return problems


def visit_problems(visit) -> list[str]:
    """What the browser recorded while the page was open: requests that left the machine,
    console errors, failed requests."""
    problems = []
    if visit.outside:
        problems.append(f"requests left the machine: {visit.outside[:5]}")
    real_errors = [m for m in visit.console if not any(h.search(m) for h in HARMLESS_CONSOLE)]
    if real_errors:
        problems.append(f"console errors: {real_errors[:5]}")
    local = [u for u in visit.failed if "favicon" not in u]
    if local:
        problems.append(f"requests that failed: {local[:5]}")
    return problems


# the largest pages first (their checks take longest): the two workers then finish together
LARGEST_FIRST = sorted(PAGES, key=lambda p: -p.stat().st_size)


@pytest.fixture(scope="module")
def reader(browser):
    """A reader's browser (1280 px, light) that goes from page to page of the book: each test
    process opens its pages in one context, so the theme's files come from its cache after the
    first page (a fresh context each time compiled MathJax and the theme's scripts again,
    about 2 CPU-seconds a page). The pages' own state does not carry over: each is a new tab,
    its colour scheme and size set on the tab, and it starts with the empty storage of a first
    visit (the theme keeps the last colour scheme in localStorage); a first, cold visit is
    what test_reader's pages see, each in a fresh context."""
    context = new_context(browser, DESKTOP)
    context.add_init_script("localStorage.clear(); sessionStorage.clear();")
    yield context
    context.close()


@pytest.mark.parametrize("path", LARGEST_FIRST, ids=[page_id(p) for p in LARGEST_FIRST])
def test_page(path, site_url, reader):
    html = path.read_text(encoding="utf-8")
    redirect = print_book.FORWARD.search(html)
    if redirect:
        # index.html only forwards the reader to the first chapter, which has its own test
        target = (path.parent / redirect.group(1)).resolve()
        assert target in PAGES, f"{page_id(path)} forwards to {redirect.group(1)}, not a page"
        return
    visit = open_in(reader, f"{site_url}/{page_id(path)}")
    page, problems = visit.page, []
    try:
        try:
            wait_until_ready(page)
        except PlaywrightTimeout:
            pytest.fail(f"{page_id(path)}: not typeset and ready within 60 s")
        problems += site_problems(page)
        title = CHAPTERS.get(page_id(path))
        if title is not None:
            # printed as make pdf prints it: as loaded in the desktop window, light, screen
            # media (print_chapter opens the solutions and folded cells first, and leaves
            # them open)
            pdf = print_book.chapter_pdf(PRINTED, page_id(path))
            shown = print_book.print_chapter(page, pdf, text=True)
            has_figures = 'caption-number">Fig.' in html
            problems += chapter_problems(pdf, shown, title, has_figures=has_figures)
        else:
            page.evaluate(print_book.PREPARE)  # solutions and folded cells open, as printed
        # every axe rule then sees the solutions and folded cells too (folded, axe skips them
        # as hidden); the folded page's own markup is test_reader's page-chrome check
        problems += reader_checks.desktop_problems(page, path)
        figures, floors = "<img" in html, {}
        if figures:  # at 1280 px still, then 1600 px and printed
            problems += figure_checks.desktop_and_print_problems(page, floors)
        resize(page, PHONE)
        if figures:
            problems += figure_checks.phone_problems(page, floors, "light")
        colour_scheme(page, "dark")
        problems += reader_checks.phone_problems(page)
        if figures:
            problems += figure_checks.phone_problems(page, floors, "dark")
    finally:
        visit.close()
    problems += visit_problems(visit)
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

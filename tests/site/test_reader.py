"""What a reader meets across the built site (issue 16), checked in headless Chromium once
each; what is checked on every page is in ``reader_checks`` (``test_site.test_page`` runs it).

Once: every axe rule at 390 px in dark on one chapter (the header, drawers and buttons every
page shares); before MathJax has run the math is hidden and, without JavaScript, it shows as
TeX (the site's CSS rule for every ``.math`` element; ``test_site`` checks that each page's
formulas are in one); the sidebar toggles work at every width; a code block that a reader
unfolds and that scrolls is a tab stop; every control shows a focus ring; search snippets
hold no TeX; every colour the code highlighter uses reads against the code background in both
themes (axe's contrast rule skips the code cells' source: ``reader_checks``), and that skip
leaves out the code cells' source and nothing else.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from pageload import DESKTOP, PHONE, READY, open_page, wait_until_ready
from reader_checks import axe_problems
from sitepages import SITE, site_pages

pytestmark = pytest.mark.site

PAGES = [p for p in site_pages() if 'http-equiv="Refresh"' not in p.read_text(encoding="utf-8")]


def page_id(path: Path) -> str:
    return str(path.relative_to(SITE))


def _open(browser, url, viewport, **kwargs):
    visit = open_page(browser, url, viewport, **kwargs)
    return visit.context, visit.page, visit


# What a page of the book can hold: formulas, a figure, code cells, an exercise's solution.
CONTENT = ('class="math', "<img", "cell_input", 'class="solution')


def _chapter_url(site_url) -> str:
    """The smallest chapter that holds every kind of content (``CONTENT``): what these tests
    check is the page's frame (header, sidebars, drawers, buttons), which every page shares,
    around content of every kind; each page's own content is checked on it by test_site."""
    chapters = [p for p in PAGES if p.parent != SITE]
    full = [p for p in chapters if all(c in p.read_text(encoding="utf-8") for c in CONTENT)]
    assert full, f"no chapter page holds all of {CONTENT}"
    return f"{site_url}/{page_id(min(full, key=lambda p: p.stat().st_size))}"


def test_page_chrome_at_390_px_dark(site_url, browser):
    """Every axe rule at 390 px in dark on one chapter, loaded that way: the header, drawers
    and buttons every page shares (each page's content gets reader_checks'
    WIDTH_AND_COLOUR_RULES there, in test_site.test_page)."""
    context, page, _ = _open(browser, _chapter_url(site_url), PHONE, dark=True)
    try:
        wait_until_ready(page)
        found = axe_problems(page)
    finally:
        context.close()
    assert not found, "390 px, dark:\n- " + "\n- ".join(found)


def test_phone_toggle_opens_the_chapter_list(site_url, browser):
    context, page, _ = _open(browser, _chapter_url(site_url), PHONE)
    try:
        page.wait_for_function(READY, timeout=60_000)
        visible = page.locator(".primary-toggle:visible")
        assert visible.count() >= 1, "no visible primary sidebar toggle at 390 px"
        visible.first.click()
        dialog = page.locator("#pst-primary-sidebar-modal")
        dialog.wait_for(state="visible", timeout=3_000)
        links = dialog.locator("nav a.reference:visible")
        assert links.count() >= 3, "the drawer opened without the chapter list"
        page.keyboard.press("Escape")
        dialog.wait_for(state="hidden", timeout=3_000)

        secondary = page.locator(".secondary-toggle:visible")
        assert secondary.count() >= 1, "no visible page-contents toggle at 390 px"
        secondary.first.click()
        page.locator("#pst-secondary-sidebar-modal").wait_for(state="visible", timeout=3_000)
    finally:
        context.close()


def test_desktop_toggle_hides_and_shows_the_sidebar(site_url, browser):
    context, page, _ = _open(browser, _chapter_url(site_url), DESKTOP)
    try:
        page.wait_for_function(READY, timeout=60_000)
        sidebar = page.locator("#pst-primary-sidebar")
        assert sidebar.is_visible(), "the chapter list is not shown at 1280 px"
        toggle = page.locator(".primary-toggle:visible").first
        toggle.click()
        sidebar.wait_for(state="hidden", timeout=3_000)
        assert not page.locator("#pst-primary-sidebar-modal").is_visible(), "a modal opened"
        toggle.click()
        sidebar.wait_for(state="visible", timeout=3_000)
    finally:
        context.close()

    # between 992 and 1200 px the page contents sit behind their own toggle
    context, page, _ = _open(browser, _chapter_url(site_url), {"width": 1100, "height": 800})
    try:
        page.wait_for_function(READY, timeout=60_000)
        page.locator(".secondary-toggle:visible").first.click()
        page.locator("#pst-secondary-sidebar-modal").wait_for(state="visible", timeout=3_000)
    finally:
        context.close()


def test_math_is_hidden_until_typeset_and_shown_without_js(site_url, browser):
    """Before MathJax has run (its script blocked here) the TeX source is hidden, and without
    JavaScript it is shown (the fallback: TeX rather than nothing): on the page with the most
    formulas. The rule is the site's CSS for ``.math``, the same on every page; every page's
    formulas are inside ``.math`` (test_site.test_page checks it)."""
    most = max(PAGES, key=lambda p: p.read_text(encoding="utf-8").count('class="math'))
    url = f"{site_url}/{page_id(most)}"
    count = "() => document.querySelectorAll('.bd-article .math').length"
    context, page, _ = _open(browser, url, PHONE, block="**/mathjax/**")
    try:
        assert page.evaluate(count) > 50, f"{page_id(most)} has few formulas"
        shown = page.evaluate(
            """() => [...document.querySelectorAll('.bd-article .math')]
                 .filter(m => getComputedStyle(m).visibility !== 'hidden')
                 .map(m => m.textContent.slice(0, 40))"""
        )
        assert not shown, f"raw TeX visible before MathJax ran: {shown[:3]}"
    finally:
        context.close()
    context, page, _ = _open(browser, url, PHONE, javascript=False)
    try:
        hidden = page.evaluate(
            "() => [...document.querySelectorAll('.bd-article .math')]"
            ".filter(m => getComputedStyle(m).visibility === 'hidden').length"
        )
        assert not hidden, f"without JavaScript {hidden} formula(s) are hidden"
    finally:
        context.close()


FOCUS_RING = """() => {
  const el = document.activeElement;
  if (!el || el === document.body) return null;
  const s = getComputedStyle(el);
  const ring = s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) >= 2;
  return {ring, what: el.outerHTML.slice(0, 90)};
}"""


def test_every_control_shows_focus(site_url, browser):
    context, page, _ = _open(browser, _chapter_url(site_url), DESKTOP)
    try:
        wait_until_ready(page)
        seen, missing = 0, []
        for _ in range(60):
            page.keyboard.press("Tab")
            state = page.evaluate(FOCUS_RING)
            if state is None:
                continue
            seen += 1
            if not state["ring"]:
                missing.append(state["what"])
        assert seen >= 20, f"only {seen} focusable controls reached by Tab"
        assert not missing, f"controls without a visible focus ring: {missing[:5]}"
    finally:
        context.close()


def test_some_page_has_solutions(site_url):
    """The solution-toggle check of every page (reader_checks) has something to check."""
    assert any('class="solution' in p.read_text(encoding="utf-8") for p in PAGES)


# The ids of the solutions that hold a folded code cell, and the code blocks in one of them that
# scroll sideways.
FOLDED_CODE_IN_SOLUTIONS = """() => [...document.querySelectorAll('.solution')]
  .filter(s => s.querySelector('.tag_hide-input details pre'))
  .map(s => s.id)"""
SCROLLERS_IN = """(id) => [...document.getElementById(id).querySelectorAll('pre')]
  .filter(pre => pre.scrollWidth > pre.clientWidth)
  .map(pre => ({id: pre.id, tabIndex: pre.tabIndex}))"""


def test_unfolded_code_that_scrolls_is_a_tab_stop(site_url, browser):
    """A solution opened by its toggle, and a folded code cell in it opened by its summary:
    a code line wider than the column scrolls, so its block is a tab stop (reader.js marks it
    as the theme does on load and on resize, which it does not do when something unfolds)."""
    candidates = sorted(
        (p for p in PAGES if 'class="solution' in p.read_text(encoding="utf-8")),
        key=lambda p: p.stat().st_size,
    )
    found = []
    for path in candidates:
        context, page, _ = _open(browser, f"{site_url}/{page_id(path)}", DESKTOP)
        try:
            wait_until_ready(page)
            for solution in page.evaluate(FOLDED_CODE_IN_SOLUTIONS):
                box = page.locator(f'[id="{solution}"]')
                box.locator(".toggle-button").first.click()
                for summary in box.locator(".tag_hide-input details > summary").all():
                    summary.click()
                found += [(page_id(path), pre) for pre in page.evaluate(SCROLLERS_IN, solution)]
        finally:
            context.close()
        if found:
            break
    assert found, "no page has a folded code cell in a solution wider than its column"
    not_stops = [(where, pre["id"]) for where, pre in found if pre["tabIndex"] != 0]
    assert not not_stops, f"unfolded code blocks that scroll but are no tab stops: {not_stops}"


# WCAG 2's contrast ratio of two CSS colours (rgb()/rgba() as getComputedStyle gives them),
# after compositing a translucent foreground on the background.
CODE_COLOURS = """(theme) => {
  document.documentElement.dataset.theme = theme;
  const pre = document.querySelector('.cell_input div.highlight pre');
  const classes = new Set();
  for (const sheet of document.styleSheets) {
    let rules; try { rules = sheet.cssRules; } catch (e) { continue; }
    for (const r of rules) {
      for (const m of (r.selectorText || '').matchAll(/\\.highlight \\.([A-Za-z0-9]+)\\b/g))
        classes.add(m[1]);
    }
  }
  const rgba = c => (c.match(/[\\d.]+/g) || []).map(Number);
  const lum = ([r, g, b]) => [r, g, b].map(v => v / 255)
    .map(v => v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4)
    .reduce((s, v, i) => s + v * [0.2126, 0.7152, 0.0722][i], 0);
  let el = pre, bg = [0, 0, 0, 0];
  while (el && (bg = rgba(getComputedStyle(el).backgroundColor)).length === 4 && bg[3] === 0)
    el = el.parentElement;
  const out = [];
  for (const cls of ['', ...classes]) {
    const span = document.createElement('span');
    if (cls) span.className = cls;
    span.textContent = 'x';
    pre.appendChild(span);
    const [r, g, b, a = 1] = rgba(getComputedStyle(span).color);
    const fg = [r, g, b].map((v, i) => a * v + (1 - a) * bg[i]);
    const [l1, l2] = [lum(fg), lum(bg)].sort((x, y) => y - x);
    out.push({cls, ratio: (l1 + 0.05) / (l2 + 0.05), color: getComputedStyle(span).color});
    span.remove();
  }
  return {background: getComputedStyle(el || pre).backgroundColor, tokens: out};
}"""


def test_code_colours_read_in_both_themes(site_url, browser):
    """Every token class of the highlighter's stylesheet, on a code cell's background, in light
    and dark: at least 4.5:1 (WCAG AA for body-size text), as axe's rule would require."""
    with_code = [p for p in PAGES if "cell_input" in p.read_text(encoding="utf-8")]
    assert with_code, "no page shows code"
    context, page, _ = _open(browser, f"{site_url}/{page_id(with_code[0])}", DESKTOP)
    try:
        page.wait_for_function(READY, timeout=60_000)
        problems = []
        for theme in ("light", "dark"):
            found = page.evaluate(CODE_COLOURS, theme)
            assert len(found["tokens"]) > 20, f"{theme}: only {len(found['tokens'])} token classes"
            problems += [
                f"{theme}: .{t['cls'] or '(plain)'} {t['color']} on {found['background']}: "
                f"{t['ratio']:.2f}:1"
                for t in found["tokens"]
                if t["ratio"] < 4.5
            ]
        assert not problems, "code colours below 4.5:1:\n- " + "\n- ".join(problems)
    finally:
        context.close()


def test_requests_that_leave_the_site_are_refused_and_recorded(site_url, browser):
    """``pageload.open_page`` refuses every request to another host, by name or address, over
    http or https (the machine's own name, localhost, too: only the site's address reaches the
    site), and records it; the site's own requests, and data: ones, go through."""
    port = int(site_url.rsplit(":", 1)[1])
    away = [
        "http://example.invalid/x.js",
        "https://example.com/x.js",
        "http://192.0.2.1/x.js",
        f"http://localhost:{port}/search.html",
    ]
    visit = open_page(browser, f"{site_url}/search.html", DESKTOP)
    why = {}  # the browser's reason for each failed request
    visit.page.on("requestfailed", lambda r: why.setdefault(r.url, r.failure))
    try:
        fetched = visit.page.evaluate(
            "urls => Promise.all(urls.map(u => fetch(u).then(r => r.status, () => 'refused')))",
            [f"{site_url}/search.html", "data:text/plain,x", *away],
        )
    finally:
        visit.close()
    assert fetched == [200, 200, *["refused"] * len(away)], fetched
    assert sorted(visit.outside) == sorted(away), visit.outside
    assert not visit.failed, visit.failed
    # refused by the browser itself (the proxy that is not there), not by a network that is down
    assert all(why[u] == "net::ERR_PROXY_CONNECTION_FAILED" for u in away[:3]), why


# Grey on white (2.3:1) in a code cell's source, outside it, and in a code cell's output; an
# image without alt text in the source.
LOW_CONTRAST = """<!doctype html><html lang="en"><head><title>contrast</title></head><body>
<main><h1>Contrast</h1>
<div class="cell_input"><pre><span id="in-code" style="color:#aaa">x = 1</span></pre>
  <img id="no-alt" src="data:image/gif;base64,R0lGODlhAQABAAAAACw="></div>
<div class="cell_output"><p id="in-output" style="color:#aaa">an output</p></div>
<p id="in-text" style="color:#aaa">some prose</p></main></body></html>"""


def test_axe_contrast_skips_the_code_source_and_nothing_else(browser):
    """In one ``axe.run`` (``reader_checks.axe_problems``): low contrast in a code cell's
    source is left to ``test_code_colours_read_in_both_themes``; in its output and in the
    prose it is found, and every other rule still checks the source (an image without alt)."""
    context = browser.new_context()
    try:
        page = context.new_page()
        page.set_content(LOW_CONTRAST)
        found = " ".join(axe_problems(page))
        found_again = " ".join(axe_problems(page))  # the skip is configured once per page
    finally:
        context.close()
    assert "color-contrast (2x)" in found, found
    assert "#in-output" in found and "#in-text" in found and "#in-code" not in found, found
    assert "image-alt" in found and "#no-alt" in found, found
    assert found_again == found


def test_search_snippets_hold_no_tex(site_url, browser):
    context, page, _ = _open(browser, f"{site_url}/search.html?q=basis", DESKTOP)
    try:
        page.wait_for_function(
            "() => document.querySelectorAll('#search-results li p.context').length > 0",
            timeout=20_000,
        )
        page.wait_for_function(READY, timeout=60_000)
        page.wait_for_timeout(300)
        text = page.locator("#search-results").inner_text()
        assert not re.search(r"\\\(|\\\)|\\\[|\$\$|\\[a-zA-Z]+", text), text[:500]
        converted = page.evaluate(r"() => readerTexToText('\\(N_{1,3}(t) \\le \\frac{1}{2}\\)')")
        assert converted == "N₁,₃(t) ≤ (1)/(2)"
    finally:
        context.close()

"""A figure too wide for a phone scrolls in a box a keyboard reader can reach and scroll
(issue 10, item 19). Every figure of every page is measured by ``figure_checks`` (from
``test_site.test_page``); this checks the scroll box once: Tab reaches it at 390 px, its focus
ring shows, the arrow keys scroll it, and its caption says that it scrolls.
"""

from __future__ import annotations

import pytest
from pageload import PHONE, settle
from sitepages import SITE, site_pages

pytestmark = pytest.mark.site

PAGES = [p for p in site_pages() if "advg-figure-scroll" in p.read_text(encoding="utf-8")]


START_BEFORE_THE_FIRST_WIDE_FIGURE = """() => {
  const box = document.querySelector('.advg-figure-scroll[data-reader-wide]');
  const links = [...document.querySelectorAll('.bd-article a[href]')].filter(a =>
    a.compareDocumentPosition(box) & Node.DOCUMENT_POSITION_FOLLOWING && a.offsetParent);
  if (!links.length) return false;
  links[links.length - 1].focus();
  return document.activeElement === links[links.length - 1];
}"""


def test_a_scrolling_figure_is_reached_by_tab_scrolled_by_keys_and_says_so(site_url, browser):
    assert PAGES, "no page has a figure in a scroll box"
    context = browser.new_context(viewport=PHONE)
    page = context.new_page()
    try:
        page.goto(f"{site_url}/{PAGES[0].relative_to(SITE)}", wait_until="load")
        settle(page)
        assert page.evaluate("() => document.querySelector('[data-reader-wide]') !== null"), (
            "no figure scrolls at 390 px"
        )
        # start from the last link before the first scrolling figure: Tab goes on from there
        # in document order (rather than pressing it through the whole page above)
        assert page.evaluate(START_BEFORE_THE_FIRST_WIDE_FIGURE), "no link before the figure"
        for _ in range(20):
            page.keyboard.press("Tab")
            if page.evaluate("() => document.activeElement.matches('.advg-figure-scroll')"):
                break
        else:
            pytest.fail("Tab never reached a scrolling figure")
        state = page.evaluate(
            """() => { const box = document.activeElement, s = getComputedStyle(box);
                 const caption = box.closest('figure').querySelector(':scope > figcaption');
                 return {ring: s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) >= 2,
                         name: box.getAttribute('aria-label'), before: box.scrollLeft,
                         cue: caption && getComputedStyle(caption, '::before').content}; }"""
        )
        assert state["ring"], "the focused figure shows no focus ring"
        assert state["name"].endswith("(scrolls sideways)"), state
        assert "Scroll sideways" in (state["cue"] or ""), f"the caption gives no cue: {state}"
        for _ in range(3):
            page.keyboard.press("ArrowRight")
        page.wait_for_function(
            f"() => document.activeElement.scrollLeft > {state['before']}", timeout=5_000
        )
    finally:
        context.close()

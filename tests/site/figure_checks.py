"""Figures that read on a phone, on a desktop and on paper (issue 10, item 19): the checks
``test_site.test_page`` makes of every page with figures, beside the reader checks at each
width (``desktop_and_print_problems``, ``phone_problems``).

The rule is the figure style's (``advgraphics.plotting``): no figure text under
``MIN_TEXT_PT`` (9 pt) as the page shows it. plotting checks every figure's text as the figure
is saved, at its true size (a figure inch shown as a CSS inch, ``CSS_PX_PER_IN`` pixels) or,
for a figure saved wider than ``DISPLAY_WIDTH_IN``, scaled down to that width. So the page
keeps the rule wherever it shows a figure image no narrower than its *floor*,

    CSS_PX_PER_IN * min(width_px / dpi, DISPLAY_WIDTH_IN),

which this test computes from the image file itself: its width in pixels and the dpi it
records (a PNG's pHYs chunk; an animation frame's WebP EXIF). On every page with figures, its
solutions and folded cells opened as a reader opens them, every figure image is measured
(``test_site.test_page`` measures in the order that lays the page out the fewest times:
``desktop_and_print_problems`` at 1280 and 1600 px and printed, then ``phone_problems`` at
390 px in light and in dark):

- at 390 px, light and dark (the theme frames dark images with padding, so the image's content
  box is measured): at least its floor; the page does not scroll sideways; a figure box that
  scrolls lies within the screen, is a tab stop with role ``region`` and a name of its own,
  and axe finds no violation in it;
- at 1280 and 1600 px: at least its floor, never wider than the image itself, inside the
  article; no figure scrolls; at 1600 px every figure shows at its natural size (as before);
- printed (``make pdf``'s page, ``_ext/print_book.py``): within the page's text width, and as
  wide as its floor or, where that is less, the whole text width.

Once (``test_figures``): Tab reaches a scrolling figure at 390 px, its focus ring shows, the
arrow keys scroll it, and its caption says that it scrolls.
"""

from __future__ import annotations

from urllib.parse import unquote, urlsplit

from pageload import PHONE, settle
from PIL import Image
from reader_checks import inject_axe
from sitepages import SITE, print_book

from advgraphics.plotting import CSS_PX_PER_IN, DISPLAY_WIDTH_IN

DESKTOPS = [{"width": 1280, "height": 800}, {"width": 1600, "height": 900}]
EXIF_X_RESOLUTION, EXIF_RESOLUTION_UNIT, PER_INCH = 282, 296, 2
SLACK = 0.05  # CSS px: layout rounds to 1/64 px; the floor is rounded up to 1/10 px

AXE_OPTIONS = {
    "resultTypes": ["violations"],
    "runOnly": {
        "type": "tag",
        "values": ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa", "best-practice"],
    },
}

# Every image in the article, with its box (the figure's scroll box, if it has one).
FIGURES = """() => [...document.querySelectorAll('.bd-article img')].map(img => {
  const r = img.getBoundingClientRect(), s = getComputedStyle(img);
  const inset = ['paddingLeft', 'paddingRight', 'borderLeftWidth', 'borderRightWidth']
    .reduce((sum, p) => sum + parseFloat(s[p]), 0);
  const box = img.closest('.advg-figure-scroll');
  const b = box && box.getBoundingClientRect();
  const article = img.closest('.bd-article').getBoundingClientRect();
  return {
    src: img.currentSrc || img.src, alt: (img.alt || '').slice(0, 50),
    natural: img.naturalWidth, shown: r.width, content: r.width - inset,
    left: r.left, right: r.right, article: [article.left, article.right],
    box: box && {left: b.left, right: b.right, client: box.clientWidth, scroll: box.scrollWidth,
                 tab: box.tabIndex, role: box.getAttribute('role'),
                 name: box.getAttribute('aria-label')},
  };
})"""
PAGE_WIDTH = "() => ({scroll: document.scrollingElement.scrollWidth, inner: innerWidth})"


def floor_px(src: str) -> tuple[float | None, str]:
    """The floor of the image at URL ``src``, from its file: (CSS px or None, what it is)."""
    path = SITE / unquote(urlsplit(src).path).lstrip("/")
    with Image.open(path) as image:
        width = image.width
        dpi = image.info.get("dpi", (None,))[0]
        if dpi is None:
            exif = image.getexif()
            if exif.get(EXIF_RESOLUTION_UNIT) == PER_INCH and EXIF_X_RESOLUTION in exif:
                dpi = exif[EXIF_X_RESOLUTION]
    if not dpi:
        return None, f"{path.name} ({width} px) records no dpi"
    return CSS_PX_PER_IN * min(width / float(dpi), DISPLAY_WIDTH_IN), path.name


def measure(page, where: str, floors: dict, *, phone=False, desktop=False, printed=None):
    """What breaks the rule in the page as laid out now, as sentences."""
    problems = []
    figures = page.evaluate(FIGURES)
    names = [f["box"]["name"] for f in figures if f["box"] and f["box"]["name"]]
    for f in figures:
        if f["src"] not in floors:
            floors[f["src"]] = floor_px(f["src"])
        floor, what = floors[f["src"]]
        label = f"{where}: {what} ({f['alt']}...)"
        if floor is None:
            problems.append(f"{label}: no floor can be derived")
            continue
        need = floor if printed is None else min(floor, printed)
        if f["content"] < need - SLACK:
            problems.append(
                f"{label}: shown {f['content']:.1f} px wide, under its floor {need:.1f} px "
                f"(a 9 pt label there: {9 * f['content'] / floor:.1f} pt)"
            )
        box = f["box"]
        scrolls = bool(box) and box["scroll"] > box["client"]
        if phone:
            if box and (box["left"] < -SLACK or box["right"] > PHONE["width"] + SLACK):
                problems.append(f"{label}: its box {box['left']:.0f}..{box['right']:.0f} px")
            if scrolls and (box["tab"] < 0 or box["role"] != "region" or not box["name"]):
                problems.append(f"{label}: it scrolls, but is no named tab stop ({box})")
            if scrolls and names.count(box["name"]) > 1:
                problems.append(f"{label}: its box's name {box['name']!r} is not unique")
        if desktop:
            if scrolls:
                problems.append(
                    f"{label}: it scrolls sideways ({box['scroll']} px in {box['client']})"
                )
            if f["shown"] > f["natural"] + SLACK:
                problems.append(f"{label}: shown {f['shown']:.1f} px, wider than its image")
            left, right = f["article"]
            if box and (box["left"] < left - SLACK or box["right"] > right + SLACK):
                problems.append(f"{label}: its box leaves the article")
            if desktop == "wide" and abs(f["shown"] - f["natural"]) > SLACK:
                problems.append(f"{label}: shown {f['shown']:.1f} px, not at its natural size")
        if printed is not None and (f["left"] < -SLACK or f["right"] > printed + SLACK):
            problems.append(f"{label}: {f['left']:.0f}..{f['right']:.0f} px, off the page")
    wide = page.evaluate(PAGE_WIDTH)
    if wide["scroll"] > wide["inner"]:
        problems.append(f"{where}: the page scrolls sideways ({wide['scroll']} px wide)")
    return problems


def axe_in_boxes(page) -> list[str]:
    if not page.evaluate("() => document.querySelector('.advg-figure-scroll[data-reader-wide]')"):
        return []
    inject_axe(page)
    violations = page.evaluate(
        "options => axe.run({include: [['.advg-figure-scroll[data-reader-wide]']]}, options)"
        ".then(r => r.violations)",
        AXE_OPTIONS,
    )
    return [
        f"390 px: axe {v['impact']} {v['id']} ({len(v['nodes'])}x): {v['nodes'][0]['target']}"
        for v in violations
    ]


def desktop_and_print_problems(page, floors: dict) -> list[str]:
    """Every figure image of ``page`` at 1280 px, as the page is (the desktop window, light,
    its solutions and folded cells opened: ``print_book.PREPARE``), and at 1600 px, then
    printed. The page is left in screen media at the printed text width. ``floors``: the
    images' floors found so far (``floor_px``), shared with ``phone_problems``."""
    size = page.viewport_size
    assert size == DESKTOPS[0], f"the page is at {size}, not {DESKTOPS[0]}"
    problems = []
    for viewport in DESKTOPS:
        if viewport != size:
            page.set_viewport_size(viewport)
        settle(page)  # (unfolded figures observed by reader.js)
        wide = "wide" if viewport is DESKTOPS[-1] else True
        problems += measure(page, f"{viewport['width']} px", floors, desktop=wide)
    page.emulate_media(media="print")
    width = print_book.text_width_px()
    page.set_viewport_size({"width": int(width), "height": 1000})
    settle(page)
    problems += measure(page, "printed", floors, printed=int(width))
    page.emulate_media(media="screen")
    return problems


def phone_problems(page, floors: dict, scheme: str) -> list[str]:
    """Every figure image of ``page`` at 390 px in the colour scheme it shows (``scheme``,
    "light" or "dark"), as ``pageload.resize`` and ``pageload.colour_scheme`` have left it;
    in light, axe besides on the figures' scroll boxes."""
    assert page.viewport_size == PHONE, f"the page is at {page.viewport_size}, not {PHONE}"
    problems = measure(page, f"390 px, {scheme}", floors, phone=True)
    if scheme == "light":
        problems += axe_in_boxes(page)
    return problems

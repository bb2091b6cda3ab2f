"""What a reader meets on a page (issue 16): the checks ``test_site.test_page`` makes of every
page it opens, first at 1280 px in light (``desktop_problems``), then at 390 px in dark
(``phone_problems``). Each returns the problems it finds, as sentences.

- axe-core (the copy bundled in the pinned axe-playwright-python wheel, run offline) finds no
  critical and no serious violation; the moderate ones are fixed (none is accepted below). At
  1280 px in light every rule axe has runs on the page with its solutions and folded cells
  opened (folded, axe leaves their content out as hidden); at 390 px in dark, still opened,
  the rules whose outcome can change with the width or the colour scheme alone
  (``WIDTH_AND_COLOUR_RULES``; the page's markup is the same). Every rule runs at 390 px in
  dark on one page besides, as loaded, folded (``test_reader.test_page_chrome_at_390_px_dark``):
  the header, drawers and buttons every page shares.
- axe's colour-contrast rule skips the code cells' source (``.cell_input``): on a chapter that
  is thousands of highlighted tokens, half of axe's time, and each token's colour is fixed by
  its class and the theme. ``test_reader.test_code_colours_read_in_both_themes`` checks every
  class the highlighter's stylesheet defines, in both themes, once -- also the classes no page
  uses yet. Every other rule runs on the whole page, code included. The skip is made in the
  rule's own matching (``CONTRAST_SKIPS_CODE``), so that all the rules run in one ``axe.run``:
  what axe measures of a page once per run (every element's box, its stacking, its visibility)
  is most of its time, and two runs measured it twice.
- No formula is a tab stop unless it is wider than the column and scrolls; solution toggles
  are named after their exercise; the page's weight stays in budget.
- At 390 px the page does not scroll sideways, and an animation player fits its column and
  its slider has a name.
"""

from __future__ import annotations

import re
from pathlib import Path

from pageload import received

MB = 1_000_000

# Every rule axe has, the experimental ones (label-content-name-mismatch, ...) included.
AXE_OPTIONS = {
    "resultTypes": ["violations"],
    "runOnly": {
        "type": "tag",
        "values": [
            "wcag2a",
            "wcag2aa",
            "wcag21a",
            "wcag21aa",
            "wcag22aa",
            "best-practice",
            "experimental",
        ],
    },
}
# Moderate or minor violations accepted, each with its reason. (None at present.)
ACCEPTED = {}

# Page weight (bytes the browser receives, uncompressed: a host that gzips sends less).
BUDGET_NO_MATH = 1 * MB
BUDGET_ANIMATION = 2 * MB

CONTRAST_RULES = ["color-contrast"]  # (the AAA "enhanced" rule is not in AXE_OPTIONS' tags)
# The rules whose outcome can change with the width or the colour scheme alone.
WIDTH_AND_COLOUR_RULES = [*CONTRAST_RULES, "link-in-text-block", "target-size"]
WIDTH_AND_COLOUR_RULES += ["scrollable-region-focusable"]


# The colour-contrast rule's own test of which elements it checks (axe's "matches"), with the
# code cells' source left out; axe.configure takes a function for it. (axe keeps its rules in
# axe._audit: the wheel's axe-core version is pinned, and a missing rule raises here.)
CONTRAST_SKIPS_CODE = """rules => {
  for (const id of rules) {
    const rule = axe._audit.rules.find(r => r.id === id);
    if (!rule) throw new Error(`axe has no rule ${id}`);
    if (rule.advgSkipsCode) continue;
    const own = rule.matches;
    axe.configure({rules: [{id, matches(node, ...rest) {
      return !node.closest('.cell_input') && own.call(this, node, ...rest);
    }}]});
    rule.advgSkipsCode = true;
  }
}"""


def inject_axe(page) -> None:
    """axe-core in the page (once), as ``Axe.run`` of axe-playwright-python injects it, its
    colour-contrast rule skipping the code cells' source (``CONTRAST_SKIPS_CODE``)."""
    from axe_playwright_python.sync_playwright import Axe

    if not page.evaluate("() => typeof axe !== 'undefined'"):
        page.evaluate(Axe().axe_script)
        page.evaluate(CONTRAST_SKIPS_CODE, CONTRAST_RULES)


def axe_problems(page, rules: list[str] | None = None) -> list[str]:
    """axe's violations on the page, as lines: every rule (or only ``rules``) on the whole
    page, in one run, except that the colour-contrast rule skips the code cells' source (see
    above)."""
    inject_axe(page)
    only = {"runOnly": {"type": "rule", "values": rules}}
    options = AXE_OPTIONS if rules is None else {**AXE_OPTIONS, **only}
    violations = page.evaluate(
        "async options => (await axe.run(document, options)).violations", options
    )
    found = []
    for v in violations:
        if v["impact"] in ("critical", "serious") or v["id"] not in ACCEPTED:
            targets = [n["target"] for n in v["nodes"][:3]]
            found.append(f"{v['impact']} {v['id']} ({len(v['nodes'])}x): {targets}")
    return found


TAB_STOP_FORMULAS = """() => [...document.querySelectorAll('mjx-container')]
  .filter(m => m.tabIndex >= 0 && !('readerWide' in m.dataset)).length"""

WIDER_THAN_PAGE = """() => ({scroll: document.scrollingElement.scrollWidth, inner: innerWidth})"""


def desktop_problems(page, path: Path) -> list[str]:
    """At 1280 px in light, the page typeset, its solutions and folded cells opened
    (``print_book.PREPARE``): axe (every rule), formulas that are tab stops, solution toggles,
    the page's weight (what it has received)."""
    problems = [f"1280 px, light: {v}" for v in axe_problems(page)]
    if page.evaluate(TAB_STOP_FORMULAS):
        problems.append(f"{page.evaluate(TAB_STOP_FORMULAS)} formula(s) are tab stops")
    problems += solution_toggle_problems(page, 'class="solution' in path.read_text("utf-8"))
    has_math = page.evaluate("() => document.querySelector('.math') !== null")
    has_animation = page.evaluate("() => document.querySelector('.animation') !== null")
    sizes = received(page)
    weight = sum(n for _, n in sizes)
    budget = BUDGET_ANIMATION if has_animation else None if has_math else BUDGET_NO_MATH
    if budget is not None and weight > budget:
        biggest = sorted(sizes, key=lambda s: -s[1])[:4]
        problems.append(
            f"the page loads {weight / MB:.2f} MB (budget {budget / MB:.0f} MB); biggest: "
            + ", ".join(f"{u.rsplit('/', 1)[-1][:40]} {n / MB:.2f} MB" for u, n in biggest)
        )
    return problems


def phone_problems(page) -> list[str]:
    """At 390 px in dark (the page resized and its colour scheme switched, its solutions and
    folded cells opened): axe's ``WIDTH_AND_COLOUR_RULES``, sideways scrolling, animation
    players."""
    problems = [f"390 px, dark: {v}" for v in axe_problems(page, WIDTH_AND_COLOUR_RULES)]
    wide = page.evaluate(WIDER_THAN_PAGE)
    if wide["scroll"] > wide["inner"]:
        problems.append(f"at 390 px the page scrolls sideways ({wide['scroll']} px wide)")
    players = page.evaluate(
        """() => [...document.querySelectorAll('.animation')].map(a => ({
             player: a.getBoundingClientRect().width,
             column: a.parentElement.getBoundingClientRect().width,
             label: a.querySelector('input.anim-slider')?.getAttribute('aria-label') || ''}))"""
    )
    for p in players:
        if p["player"] > p["column"] + 1:
            problems.append(f"an animation player is wider than its column: {p}")
        if not p["label"]:
            problems.append("an animation slider has no accessible name")
    return problems


def solution_toggle_problems(page, has_solutions: bool) -> list[str]:
    """Solution toggles are named after their exercise ("Solution to Exercise 3.2"), each name
    once on the page (reader.js names them; READY waits for it)."""
    names = page.evaluate(
        "() => [...document.querySelectorAll('.solution .toggle-button')]"
        ".map(b => b.getAttribute('aria-label'))"
    )
    if not has_solutions:
        return []
    if not names:
        return ["solutions without toggle buttons"]
    problems = []
    bad = [n for n in names if not re.match(r"Solution to Exercise \d+\.\d+", n or "")]
    if bad:
        problems.append(f"solution toggles named {bad[:3]}")
    if len(set(names)) != len(names):
        problems.append("two solution toggles share a name")
    return problems

"""The printed book (``make pdf``, ``_ext/print_book.py``): what a printed chapter must hold.
``test_site.test_page`` prints each chapter of the navigation with ``print_book.print_chapter``
as it checks the chapter's page, into ``PRINTED``, and checks the printout here
(``chapter_problems``); ``test_pdf`` joins those printouts into the book as ``make pdf`` does.
"""

from __future__ import annotations

import re
import unicodedata

from sitepages import ROOT, SITE, print_book

PDF = ROOT / "_build" / "pdf" / "advanced-graphics-worked.pdf"
PRINTED = ROOT / "_build" / "pdf" / "chapters"  # one PDF per chapter, as the site checks print them

# Controls of the screen that must not be printed: the folded-cell bars, the animation player.
CONTROLS = ("Show code cell source", "Hide code cell source", "Once Loop Reflect")


def chapters() -> dict[str, str]:
    """The book's chapters, in the order of its navigation: {page's path in the site: title}
    (none while the site is not built): ``print_book.chapters``, which ``make pdf`` prints."""
    return print_book.chapters(SITE)


def normal(text: str) -> str:
    """Text as extracted from a PDF, for comparison: ligatures (ﬁ, ﬂ) undone by NFKC,
    spaces and hyphenation folded."""
    text = unicodedata.normalize("NFKC", text.replace("\u00ad", ""))
    return re.sub(r"\s+", " ", text).strip()


def pdf_text(pdf, pages=None) -> list[str]:
    """The ``normal`` text of each page of ``pdf`` (or of the page numbers in ``pages``)."""
    from pypdf import PdfReader

    reader = PdfReader(str(pdf))
    numbers = range(len(reader.pages)) if pages is None else pages
    return [normal(reader.pages[n].extract_text() or "") for n in numbers]


def opens_with(page_text: str, title: str) -> bool:
    """Whether a chapter's first printed page opens with its title, number included ("4.
    NURBS ..."); text extraction may put a float, e.g. the bibliography's labels, first."""
    return normal(title)[:50] in page_text[:300]


def chapter_problems(pdf, shown: str, title: str, *, has_figures: bool) -> list[str]:
    """A chapter printed into ``pdf`` opens with its numbered title (the PDF's first page),
    numbers its figures with their captions and prints no screen controls (``shown``: the
    text its page showed in print media as it was printed, ``print_chapter(..., text=True)``,
    which is what Chromium prints: reading all of every chapter's PDF back would cost more
    than the rest of its checks together)."""
    problems = []
    first = pdf_text(pdf, [0])[0]
    if not opens_with(first, title):
        problems.append(f"printed, it starts with {first[:80]!r}, not {title!r}")
    text = normal(shown)
    if has_figures and not re.search(r"Fig\. \d+\.\d+", text):
        problems.append("printed, it has no numbered figure caption")
    problems += [f"printed, it shows {c!r}" for c in CONTROLS if c in text]
    return problems

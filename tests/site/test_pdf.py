"""The printed book (``make pdf``): one PDF holding every chapter of the built site, in order,
each starting on a page of its own under its numbered title, with a bookmark. The chapter list
is read from the built site's navigation, so chapters added later are expected in the PDF too.

What each chapter holds in print (its title, numbered figure captions, no player controls or
"show code" bars) is checked by ``test_site.test_page`` as it prints the chapter
(``print_checks``). Here the book is joined from those printouts as ``make pdf`` joins its own
(``print_book.py --printed``): a chapter not printed since the site was built is printed here.
``make site`` runs this after the page checks, so nothing is printed twice.
"""

from __future__ import annotations

import os
import subprocess
import sys

import pytest
from print_checks import PDF, PRINTED, chapters, opens_with, pdf_text
from sitepages import ROOT, SITE

pytestmark = pytest.mark.site


@pytest.fixture(scope="module")
def outline():
    """The book's bookmarks, (title, first page), and the text of each bookmarked page."""
    if not (SITE / "index.html").exists():
        if os.environ.get("ADVG_SITE_REQUIRED"):
            pytest.fail("the site is not built: run `make site-build`")
        pytest.skip("the site is not built: run `make site-build`")
    # a subprocess: a test process with Playwright's session open cannot start a second one
    done = subprocess.run(
        [sys.executable, ROOT / "_ext" / "print_book.py", SITE, PDF, "--printed", PRINTED],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-3000:]
    from pypdf import PdfReader

    reader = PdfReader(str(PDF))
    marks = [
        (item.title, reader.get_destination_page_number(item))
        for item in reader.outline
        if not isinstance(item, list)
    ]
    return marks, pdf_text(PDF, [page for _, page in marks])


def test_the_printed_book_has_every_chapter_in_order(outline):
    marks, first_pages = outline
    titles = list(chapters().values())
    assert len(titles) >= 2, f"the site's navigation lists {titles}"
    assert [t for t, _ in marks] == titles, "the bookmarks are not the book's chapters"
    starts = [page for _, page in marks]
    assert starts == sorted(set(starts)), f"chapters do not start on pages of their own: {starts}"
    for (title, page), text in zip(marks, first_pages, strict=True):
        assert opens_with(text, title), f"chapter {title!r} (page {page}) starts with {text[:80]!r}"

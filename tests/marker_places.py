"""Where the tests of each separately run check live (the Makefile's ``*_TESTS`` lines).

``make site``, ``live``, ``env`` and ``published`` run the tests with their marker from those
places only, so that their pytest processes do not import every unit test module to deselect
it; ``make unit`` runs everything without those markers. A test with one of the markers
anywhere else would run in neither: ``tests/conftest.py`` refuses it at collection
(``refuse_misplaced``).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# the Makefile's variable for each marker
VARIABLES = {
    "site": "SITE_TESTS",
    "live": "LIVE_TESTS",
    "env": "ENV_TESTS",
    "publish": "PUBLISH_TESTS",
}


def places(makefile: str) -> dict[str, list[str]]:
    """Each marker's places (files or folders, relative to the repository), read from the
    text of the Makefile; a missing line raises ValueError naming it."""
    found = {}
    for marker, variable in VARIABLES.items():
        line = re.search(rf"^{variable} := (.+)$", makefile, re.M)
        if line is None:
            raise ValueError(f"the Makefile has no line '{variable} := ...'")
        found[marker] = line[1].split()
    return found


def misplaced(tests, where: dict[str, list[str]]) -> list[str]:
    """The tests outside their marker's places, as "test id (marker: its places)" lines.

    ``tests``: (test id, path relative to the repository, marker names) triples."""
    out = []
    for test_id, path, markers in tests:
        path = Path(path)
        for marker in sorted(set(markers) & set(where)):
            allowed = [Path(p) for p in where[marker]]
            if not any(path == p or p in path.parents for p in allowed):
                out.append(f"{test_id} (marked {marker}: belongs in {' or '.join(where[marker])})")
    return out


def refuse_misplaced(items) -> None:
    """Raise pytest.UsageError naming each collected test (pytest items) that is outside its
    marker's places in the Makefile; tests outside the repository are not looked at."""
    tests = []
    for item in items:
        path = Path(str(item.path)).resolve()
        if ROOT in path.parents:
            relative = path.relative_to(ROOT)
            tests.append((item.nodeid, relative, {m.name for m in item.iter_markers()}))
    wrong = misplaced(tests, places((ROOT / "Makefile").read_text()))
    if wrong:
        raise pytest.UsageError("tests no make target runs:\n" + "\n".join(wrong))

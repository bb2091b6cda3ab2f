"""The tests of make site, live, env and published are where those targets run them
(tests/marker_places.py, whose refuse_misplaced tests/conftest.py calls at collection)."""

from __future__ import annotations

import types

import pytest
from marker_places import ROOT, VARIABLES, misplaced, places, refuse_misplaced

MAKEFILE = (ROOT / "Makefile").read_text()


def test_the_makefile_names_a_place_for_each_marker_and_each_place_exists():
    where = places(MAKEFILE)
    assert set(where) == set(VARIABLES)
    for marker, paths in where.items():
        assert paths, marker
        for path in paths:
            assert (ROOT / path).exists(), f"{marker}: {path} does not exist"
    assert where["site"] == ["tests/site"] and where["env"] == [
        "tests/test_binder.py",
        "tests/test_colab.py",
    ]


def test_a_missing_line_is_named():
    with pytest.raises(ValueError, match="ENV_TESTS"):
        places(MAKEFILE.replace("ENV_TESTS :=", "ENV_TESTZ :="))


WHERE = {"site": ["tests/site"], "env": ["tests/test_a.py", "tests/test_b.py"]}


def test_misplaced_finds_each_test_outside_its_places_and_only_those():
    tests = [
        ("in-folder", "tests/site/test_x.py", {"site"}),
        ("deeper", "tests/site/sub/test_y.py", {"site", "parametrize"}),
        ("a-file", "tests/test_b.py", {"env"}),
        ("unmarked", "tests/test_c.py", set()),
        ("other-mark", "tests/test_c.py", {"slow"}),
        ("outside", "tests/test_c.py", {"site"}),
        ("prefix-only", "tests/site_extra/test_z.py", {"site"}),
        ("wrong-file", "tests/test_c.py", {"env"}),
        ("two-marks", "tests/site/test_x.py", {"site", "env"}),
    ]
    wrong = misplaced(tests, WHERE)
    assert [w.split()[0] for w in wrong] == ["outside", "prefix-only", "wrong-file", "two-marks"]
    assert wrong[-1] == "two-marks (marked env: belongs in tests/test_a.py or tests/test_b.py)"


def _item(path, *markers):
    marks = [types.SimpleNamespace(name=m) for m in markers]
    return types.SimpleNamespace(
        nodeid=f"{path}::t", path=ROOT / path, iter_markers=lambda: iter(marks)
    )


def test_collection_refuses_a_marked_test_no_target_runs():
    refuse_misplaced(
        [_item("tests/site/test_site.py", "site"), _item("tests/test_colab.py", "env")]
    )
    refuse_misplaced([_item("../elsewhere/test_x.py", "site")])  # not this repository's
    with pytest.raises(pytest.UsageError, match=r"tests/test_bezier\.py::t \(marked live"):
        refuse_misplaced([_item("tests/test_bezier.py", "live")])

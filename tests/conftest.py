"""Shared test settings: hypothesis profiles (deterministic in CI); one import skipped; tests
marked for a separately run check only where that check runs them."""

import os
import sys

import marker_places
import pytest
from hypothesis import HealthCheck, settings

# jsonschema (imported by nbformat, which the notebook bookkeeping tests use) imports
# rfc3987_syntax, when installed, only to check the "iri" string formats, and that
# builds a parser at import: 1.2 s in every test process. No test checks those formats
# (nbformat validates without format checks), so the tests run without it. (Only `make nbval`
# loads nbval's plugin, which would import nbformat before this file.)
sys.modules.setdefault("rfc3987_syntax", None)

settings.register_profile(
    "ci",
    derandomize=True,
    max_examples=200,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("dev", max_examples=100, deadline=None)
settings.load_profile("ci" if os.environ.get("CI") else "dev")


@pytest.hookimpl(tryfirst=True)  # before -m deselects them
def pytest_collection_modifyitems(config, items):
    """Refuse a test marked site, live, env or publish outside the places its make target runs
    (tests/marker_places.py)."""
    marker_places.refuse_misplaced(items)

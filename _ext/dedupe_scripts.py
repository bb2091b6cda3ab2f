"""Write each <script> once per page.

Sphinx 7.4 keeps an inline script (``add_js_file(None, body=...)``) added after the builder
started under two keys, ``None`` and ``""``, so sphinx-thebe's and sphinx-togglebutton's inline
configuration lands on every page twice. Twice is harmless for ``var`` but not for thebe's
``const THEBE_JS_URL``: the browser reports "Identifier 'THEBE_JS_URL' has already been
declared" on every page. This drops the repeats, keeping the first of each.
"""

from __future__ import annotations


def script_key(script) -> tuple:
    """What makes two script entries the same: file (``None`` and ``""`` alike) and attributes."""
    filename = getattr(script, "filename", script) or ""
    attributes = getattr(script, "attributes", {}) or {}
    return (filename, tuple(sorted((k, str(v)) for k, v in attributes.items())))


def unique_scripts(scripts: list) -> list:
    seen, kept = set(), []
    for script in scripts:
        key = script_key(script)
        if key not in seen:
            seen.add(key)
            kept.append(script)
    return kept


def _on_page_context(app, pagename, templatename, context, doctree) -> None:
    if "script_files" in context:
        context["script_files"][:] = unique_scripts(list(context["script_files"]))


def setup(app):
    # run after the themes and extensions that add per-page scripts
    app.connect("html-page-context", _on_page_context, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

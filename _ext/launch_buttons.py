"""Turn launch buttons on only when the book knows its public repository.

sphinx-book-theme crashes while writing a notebook page when launch buttons are
configured but ``repository.url`` is empty. With this extension, ``_config.yml``
keeps the launch-button providers (Binder, Colab, JupyterHub) configured all the
time, and whoever publishes the book turns the buttons on with one line:
``repository: url: https://github.com/<owner>/<repo>``.
"""

from __future__ import annotations

from typing import Any

PROVIDER_KEYS = ("binderhub_url", "jupyterhub_url", "colab_url", "thebe", "jupyterlite_url")


def launch_options(theme_options: dict[str, Any]) -> dict[str, Any]:
    """Theme options with the launch providers removed when no repository URL is set."""
    options = dict(theme_options)
    if str(options.get("repository_url") or "").strip():
        return options
    launch = dict(options.get("launch_buttons") or {})
    for key in PROVIDER_KEYS:
        launch.pop(key, None)
    options["launch_buttons"] = launch
    options.pop("repository_url", None)
    return options


def _on_config_inited(app, config) -> None:
    config.html_theme_options = launch_options(config.html_theme_options or {})


def setup(app):
    app.connect("config-inited", _on_config_inited)
    return {"parallel_read_safe": True, "parallel_write_safe": True}

"""The one-line publishing switch (``make published``): with repository.url set, launch buttons
appear and the build still passes with warnings as errors (the default, empty URL is built by
`make site-build`).

The URL changes only what Sphinx writes (the theme's options), not what it reads: where
``make site-build`` has left its environment (``_build/.doctrees``; ``make test`` runs the two
one after the other), the build starts from a copy of it, and Sphinx reads a source again only
where a setting that changes what it reads differs (it compares them itself: the execution
mode of ``make book``, say). It writes every page, warnings as errors, either way.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.publish


def test_build_with_repository_url_has_launch_buttons(tmp_path):
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    config["repository"]["url"] = "https://github.com/example-org/advanced-graphics-worked"
    config["execute"]["execute_notebooks"] = "off"  # render the committed outputs: fast
    # local extensions are found relative to the config file, which lives in tmp_path here
    config["sphinx"]["local_extensions"] = {
        name: str(ROOT / path) for name, path in config["sphinx"]["local_extensions"].items()
    }
    config_path = tmp_path / "_config.yml"
    # (in their order: a different order of the extensions is a different environment)
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    built = ROOT / "_build" / ".doctrees"
    if (built / "environment.pickle").exists():
        shutil.copytree(built, tmp_path / "_build" / ".doctrees")
    jb = Path(sys.executable).with_name("jupyter-book")
    result = subprocess.run(
        [
            jb,
            "build",
            "-W",
            "-n",
            "--keep-going",
            "--config",
            config_path,
            "--path-output",
            tmp_path,
            ROOT,
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    page = (tmp_path / "_build/html/chapters/pipeline.html").read_text()
    assert re.search(
        r"mybinder\.org/v2/gh/example-org/advanced-graphics-worked/main\?urlpath=lab", page
    )
    assert "colab.research.google.com/github/example-org/advanced-graphics-worked" in page

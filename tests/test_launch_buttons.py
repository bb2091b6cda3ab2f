"""_ext/launch_buttons.py: launch buttons follow the one repository setting."""

import importlib.util
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("launch_buttons", ROOT / "_ext/launch_buttons.py")
launch_buttons = importlib.util.module_from_spec(spec)
spec.loader.exec_module(launch_buttons)

CONFIG = yaml.safe_load((ROOT / "_config.yml").read_text())
PROVIDERS = {
    "binderhub_url": "https://mybinder.org",
    "colab_url": "https://colab.research.google.com",
}


def test_config_names_real_providers_and_no_placeholder_repository():
    launch = CONFIG["launch_buttons"]
    assert launch["binderhub_url"] == PROVIDERS["binderhub_url"]
    assert launch["colab_url"] == PROVIDERS["colab_url"]
    assert CONFIG["repository"]["url"] == "", "publishers set repository.url; main keeps it empty"
    assert "launch_buttons" in CONFIG["sphinx"]["local_extensions"]


def test_no_repository_means_no_launch_buttons():
    options = {
        "launch_buttons": {**PROVIDERS, "notebook_interface": "jupyterlab"},
        "repository_url": "",
    }
    out = launch_buttons.launch_options(options)
    assert out["launch_buttons"] == {"notebook_interface": "jupyterlab"}
    assert "repository_url" not in out


def test_repository_url_turns_them_on():
    options = {"launch_buttons": dict(PROVIDERS), "repository_url": "https://github.com/o/r"}
    assert launch_buttons.launch_options(options) == options

"""Drop what changes on every execution of a notebook and means nothing to a reader.

``make execute`` runs this after ``jupyter execute --inplace``: per-cell timing metadata
(new timestamps on every run make every commit a diff of every cell) and the sliders'
widget state (the static site cannot show widgets; they work when the notebook runs live).

Usage: ``python tools/strip_volatile.py NOTEBOOK.ipynb ...``
"""

import sys

import nbformat


def strip(path: str) -> None:
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    nb.metadata.pop("widgets", None)
    nbformat.write(nb, path)


if __name__ == "__main__":
    for notebook in sys.argv[1:]:
        strip(notebook)

"""Writes demo_analysis.ipynb from demo_analysis.py (cells split at `# %%` lines, markdown cells
at `# %% [markdown]`), so the notebook and the script are the same analysis.
`--check` only compares and exits 1 when the committed notebook differs."""
import json
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent


def cells(script):
    blocks = []
    for line in script.splitlines():
        if line.startswith("# %%"):
            blocks.append(("markdown" if "[markdown]" in line else "code", []))
        elif blocks:
            blocks[-1][1].append(line)
    out = []
    for kind, lines in blocks:
        while lines and not lines[-1].strip():
            lines.pop()
        if kind == "markdown":
            lines = [line[2:] if line.startswith("# ") else line.lstrip("#") for line in lines]
        source = [line + "\n" for line in lines]
        if source:
            source[-1] = source[-1].rstrip("\n")
        cell = {"cell_type": kind, "metadata": {}, "source": source}
        if kind == "code":
            cell.update(execution_count=None, outputs=[])
        out.append(cell)
    return out


def notebook(script):
    return json.dumps({
        "cells": cells(script),
        "metadata": {"kernelspec": {"display_name": "Python 3", "language": "python",
                                    "name": "python3"},
                     "language_info": {"name": "python"}},
        "nbformat": 4,
        "nbformat_minor": 5,
    }, indent=1, ensure_ascii=False) + "\n"


if __name__ == "__main__":
    text = notebook((HERE / "demo_analysis.py").read_text())
    target = HERE / "demo_analysis.ipynb"
    if "--check" in sys.argv:
        if not target.exists() or target.read_text() != text:
            sys.exit(f"{target} differs from demo_analysis.py: run python3 {__file__}")
    else:
        target.write_text(text)

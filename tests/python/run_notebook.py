"""Executes a notebook headless with nbclient (Debian's python3-nbclient and python3-ipykernel), in
a scratch folder, and checks that every cell ran without error and that the tour's pictures came
out: an SVG drawing and PNG figures.

usage: run_notebook.py NOTEBOOK WORK_DIR [MIN_PNG_FIGURES]"""
import os
import sys

import nbformat
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError


def main():
    notebook, work = sys.argv[1], sys.argv[2]
    min_png = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    os.makedirs(work, exist_ok=True)
    nb = nbformat.read(notebook, as_version=4)
    client = NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": work}})
    try:
        client.execute()
    except CellExecutionError as e:
        sys.exit(f"{notebook}: a cell failed:\n{e}")
    outputs = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.get("outputs", [])]
    svgs = sum("image/svg+xml" in o.get("data", {}) for o in outputs)
    pngs = sum("image/png" in o.get("data", {}) for o in outputs)
    if svgs < 1 or pngs < min_png:
        sys.exit(f"{notebook}: {svgs} SVG and {pngs} PNG outputs; expected at least 1 and {min_png}")
    nbformat.write(nb, os.path.join(work, os.path.basename(notebook)))  # the executed copy, to look at
    print(f"notebook ran: {os.path.basename(notebook)} ({len(nb.cells)} cells, {svgs} SVG, {pngs} PNG)")


if __name__ == "__main__":
    main()

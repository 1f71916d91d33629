"""MkDocs hook of the documentation site (mkdocs.yml): what the site takes from outside docs/.

- The top-level files a reader looks for become pages: CHANGELOG.md (changelog.md), CITATION.cff
  (citing.md), LICENSE and THIRD_PARTY_NOTICES.md (license.md).
- A line ``<!-- README: Heading -->`` in a page is replaced by that section of README.md (one
  definition of the results and the bond-graph text); its pictures are copied in, their links
  rewritten to the site's paths.
- The Modelica library's Icon and Diagram SVGs (`make diagrams`) are served under images/modelica/.
- The figures the runs wrote into results/ (`make figures`, `make optimize`, `make vehicle`), where
  there are any, are served under images/results/ and shown where a page has ``<!-- RESULTS FIGURES -->``.
- The FMU user guide (docs/using-the-fmus.md) is listed under "User guides" when it is there.
- The worked examples (docs/examples/*.md) are executable pages: their ```python blocks run, in order
  and in one namespace, in a temporary directory while the site builds; what each prints follows it,
  the figures it saves are shown after it, and an exception (a failed assert) fails the build.
"""

from __future__ import annotations

import base64
import contextlib
import io
import os
import re
import tempfile
from pathlib import Path

from mkdocs.structure.files import File

REPOSITORY = Path(__file__).resolve().parent.parent
IMAGES = REPOSITORY / "modelica" / "BrakeByWire" / "Resources" / "Images"
RESULTS = REPOSITORY / "results"
FIGURES = "<!-- RESULTS FIGURES -->"
INCLUDE = re.compile(r"^<!-- README: (.+?) -->$", re.M)
LINKS = (("](modelica/BrakeByWire/Resources/Images/", "](images/modelica/"), ("](docs/figures/", "](figures/"))
FMU_GUIDE = "using-the-fmus.md"
PYTHON_BLOCK = re.compile(r"^```python\n(.*?)^```$", re.S | re.M)


def readme_section(heading: str) -> str:
    """The section of README.md under ``## heading`` (without it), its links rewritten for the site."""
    text = (REPOSITORY / "README.md").read_text()
    match = re.search(rf"^## {re.escape(heading)}\n(.*?)(?=^## |\Z)", text, re.S | re.M)
    if match is None:
        raise ValueError(f"README.md has no section '## {heading}' (a docs page includes it)")
    section = match.group(1)
    for old, new in LINKS:
        section = section.replace(old, new)
    return section.strip() + "\n"


def _fenced(text: str, language: str = "text") -> str:
    return f"```{language}\n{text.rstrip()}\n```\n"


def _generated_pages() -> dict[str, str]:
    notices = (REPOSITORY / "THIRD_PARTY_NOTICES.md").read_text()
    return {
        "changelog.md": (REPOSITORY / "CHANGELOG.md").read_text(),
        "citing.md": "# Citing\n\nThe repository's `CITATION.cff` (the software, with the paper it builds on under "
                     "`references`):\n\n" + _fenced((REPOSITORY / "CITATION.cff").read_text(), "yaml"),
        "license.md": "# Licence\n\nThe repository's `LICENSE`:\n\n" + _fenced((REPOSITORY / "LICENSE").read_text())
                      + "\n" + re.sub(r"^# ", "## ", re.sub(r"^## ", "### ", notices, flags=re.M), flags=re.M),
    }


def on_config(config, **kwargs):
    if (Path(config["docs_dir"]) / FMU_GUIDE).is_file():
        for entry in config["nav"]:
            if isinstance(entry, dict) and "User guides" in entry:
                entry["User guides"].insert(0, {"Using the FMUs": FMU_GUIDE})
    return config


def on_files(files, config, **kwargs):
    for name, content in _generated_pages().items():
        files.append(File.generated(config, name, content=content))
    for svg in sorted(IMAGES.glob("*.svg")):
        files.append(File.generated(config, f"images/modelica/{svg.name}", abs_src_path=str(svg)))
    for png in _result_figures():
        files.append(File.generated(config, f"images/results/{png.name}", abs_src_path=str(png)))
    return files


def _result_figures() -> list[Path]:
    return sorted(RESULTS.glob("*.png"))


def _figures_section() -> str:
    figures = _result_figures()
    if not figures:
        return ("No figures in `results/` when this site was built: `make figures`, `make optimize` and "
                "`make vehicle` write them there, and `make docs` then shows them here.\n")
    return "\n".join(f"![{png.stem}](images/results/{png.name})\n" for png in figures)


def run_example(markdown: str, name: str) -> str:
    """``markdown`` with each python block followed by what it printed and the figures it saved."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    namespace: dict = {"__name__": f"docs_example_{name}"}
    pieces, end = [], 0
    with tempfile.TemporaryDirectory() as folder:
        here = os.getcwd()
        os.chdir(folder)
        try:
            for number, block in enumerate(PYTHON_BLOCK.finditer(markdown), start=1):
                before = set(Path(folder).glob("*.png"))
                printed = io.StringIO()
                with contextlib.redirect_stdout(printed):
                    exec(compile(block.group(1), f"{name} block {number}", "exec"), namespace)
                plt.close("all")
                pieces.append(markdown[end:block.end()])
                end = block.end()
                if printed.getvalue().strip():
                    pieces.append("\n\n" + _fenced(printed.getvalue()).rstrip())
                for png in sorted(set(Path(folder).glob("*.png")) - before):
                    data = base64.b64encode(png.read_bytes()).decode()
                    pieces.append(f"\n\n![{png.stem}](data:image/png;base64,{data})")
        finally:
            os.chdir(here)
    return "".join(pieces) + markdown[end:]


def on_page_markdown(markdown, page, config, files, **kwargs):
    if page.file.src_uri.startswith("examples/"):
        markdown = run_example(markdown, Path(page.file.src_uri).stem)
    return INCLUDE.sub(lambda m: readme_section(m.group(1)), markdown).replace(FIGURES, _figures_section())

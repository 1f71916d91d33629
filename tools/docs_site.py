"""MkDocs hook of the documentation site (mkdocs.yml): what the site takes from outside docs/.

- The top-level files a reader looks for become pages: CHANGELOG.md (changelog.md), CITATION.cff
  (citing.md), LICENSE and THIRD_PARTY_NOTICES.md (license.md).
- A line ``<!-- README: Heading -->`` in a page is replaced by that section of README.md (one
  definition of the results and the bond-graph text); its pictures are copied in, their links
  rewritten to the site's paths.
- The Modelica library's Icon and Diagram SVGs (`make diagrams`) are served under images/modelica/.
- The FMU user guide (docs/using-the-fmus.md) is listed under "User guides" when it is there.
"""

from __future__ import annotations

import re
from pathlib import Path

from mkdocs.structure.files import File

REPOSITORY = Path(__file__).resolve().parent.parent
IMAGES = REPOSITORY / "modelica" / "BrakeByWire" / "Resources" / "Images"
INCLUDE = re.compile(r"^<!-- README: (.+?) -->$", re.M)
LINKS = (("](modelica/BrakeByWire/Resources/Images/", "](images/modelica/"), ("](docs/figures/", "](figures/"))
FMU_GUIDE = "using-the-fmus.md"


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
    return files


def on_page_markdown(markdown, page, config, files, **kwargs):
    return INCLUDE.sub(lambda m: readme_section(m.group(1)), markdown)

# The documentation site: `make docs` builds it into build/site (--strict: a warning fails the build);
# tests/test_docs.py builds it and runs the worked examples' code.
site_name: BrakeByWire
site_description: Bond-graph models, Youla controllers and optimization of brake-by-wire actuators
docs_dir: docs
theme:
  name: readthedocs
  navigation_depth: 3
extra_css:
  - stylesheets/extra.css
hooks:
  - tools/docs_site.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
markdown_extensions:
  - admonition
  - toc:
      permalink: true
  - tables
  - fenced_code
nav:
  - Home: README.md
  - Getting started: getting-started.md
  - Worked examples:
      - A closed loop and its metrics: examples/closed-loop.md
      - A small optimization: examples/optimization.md
      - A stop with ABS: examples/vehicle-stop.md
  - User guides:
      - The Modelica library: modelica.md
  - Results: results.md
  - API reference: api.md
  - Background:
      - Parameters and their origins: parameters.md
      - Readings of the paper: paper-readings.md
      - Tools tried: toolchain.md
  - About:
      - Changelog: changelog.md
      - Citing: citing.md
      - Licence and third-party notices: license.md

# The docs site: `.venv/bin/mkdocs serve` (live preview) or `mkdocs build --strict` (tests/project/test_docs.py
# builds it so in CI: a broken link or anchor fails the build). The pages are docs/*.md.
site_name: hilbench
site_description: A hardware-in-the-loop test bench for the embedded MPC lab
docs_dir: docs
site_dir: site
strict: true
# docs/incoming/ holds notes of work in progress that are folded into these pages: not a page.
exclude_docs: |
  incoming/
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
theme:
  name: material
  font: false          # no web fonts fetched by the browser: the site works offline
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - admonition
  - pymdownx.superfences
nav:
  - Home: index.md
  - Tutorials:
      - A first run: tutorials/first-run.md
      - A first test of your controller: tutorials/first-test.md
  - How-to guides:
      - Write your own test: how-to/own-test.md
      - Run your own ELF: how-to/own-elf.md
      - Run an ELF on the emulated board alone: how-to/chip.md
      - Use an FMU as the plant: how-to/fmu-plant.md
      - Run against a real board: how-to/real-rig.md
      - Run a campaign: how-to/campaign.md
      - Change a running experiment: how-to/live-changes.md
      - The live instrument panel: how-to/panel.md
      - Grade a hand-in: how-to/grading.md
      - Grade a class: how-to/grade.md
      - Debug a run: how-to/debugging.md
      - Add a transport, target or plant (plugins): how-to/plugins.md
  - Reference:
      - The command line: reference/cli.md
      - The verdict and its outputs: reference/verdict.md
      - Configuration: reference/configuration.md
      - The rig file: reference/rig-file.md
      - The campaign file: reference/campaign-file.md
      - The battery file: reference/battery-file.md
      - The Python API: reference/python-api.md
      - The serial shim protocol: reference/protocol.md
      - The C firmware: reference/firmware.md
      - The F446 model: reference/f446-model.md
      - ST's examples on the F446 model: reference/st-examples.md
      - Recordings and MF4: reference/recordings.md
  - Explanation:
      - Architecture: explanation/architecture.md
      - The time model: explanation/time-model.md
      - Design choices: explanation/design-choices.md
  - Benchmarks: benchmarks.md

# The documentation site: `make docs` (mkdocs build --strict: a broken link or anchor fails the build).
# A page added as docs/<topic>.md builds without being listed here; list it under nav to place it.
site_name: dlcrunner
site_description: Design-load-case campaigns for wind turbines giving grid frequency support
repo_name: dlcrunner
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
markdown_extensions:
  - tables
  - admonition
  - attr_list
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
  - pymdownx.snippets:  # docs/changelog.md shows the repository's CHANGELOG.md
      base_path: ["."]
      check_paths: true
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - User guide:
      - Commands: user-guide.md
      - Load-case tables and campaigns: campaigns.md
      - Campaigns at scale: campaigns-at-scale.md
      - Turbulence boxes: turbulence-boxes.md
      - Turbine templates: templates.md
      - Template schema: template-schema.md
      - Template keys: template-keys.md
      - Turbine import: turbine-import.md
      - windIO import: windio-import.md
      - Tuning a support law: tune.md
      - File formats: file-formats.md
      - Input limits: input-limits.md
      - The report: report.md
      - Control and aero switches: control-and-aero-switches.md
      - Skewed wake: skewed-wake.md
      - Tower mode shapes: tower-mode-shapes.md
      - Tower damping: tower-damping.md
      - Blade structural twist: blade-structural-twist.md
      - Minimum-pitch schedule: min-pitch-schedule.md
      - Low-wind operation: low-wind-operation.md
      - Blade prebend: blade-prebend.md
      - Paired statistics: paired-statistics.md
  - Tutorial (the study): tutorial-study.md
  - Reference:
      - Model: model.md
      - Blades and tower coupling: blade-tower-coupling.md
      - Tower-top loads: tower-top-loads.md
      - Channel glossary: channels.md
      - Architecture: architecture.md
      - Performance: performance.md
      - References: references.md
  - Verification:
      - What the tests show: verification.md
      - Against OpenFAST: openfast-reference.md
      - OpenFAST steady loads (generated): openfast-steady-generated.md
      - IEA-3.4 steady curve (generated): iea-3.4mw-performance.md
      - Robustness passes: robustness.md
  - Changelog: changelog.md

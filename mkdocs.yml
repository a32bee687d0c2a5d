# The documentation site: mkdocs build --strict (docs/ -> site/); mkdocs serve to read it locally.
site_name: sphtank
site_description: A 2D SPH numerical wave tank for floating breakwaters, and the workflow that reproduces one paper
docs_dir: docs
site_dir: site
theme:
  name: mkdocs
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Scenes: scenes.md
  - Scene keys: scene-keys.md
  - Workflow: workflow.md
  - Outputs: outputs.md
  - Method: method.md
  - Assumptions: assumptions.md
  - Validation: validation.md
  - Performance: performance.md
  - Testing: testing.md
  - Architecture: architecture.md
validation:
  nav:
    omitted_files: warn
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    unrecognized_links: warn

# The documentation site: `pip install '.[docs]'`, then `mkdocs serve` (or `mkdocs build --strict`,
# as CI does). The pages are docs/*.md; every transcript in them is run by tests/test_docs.py.
site_name: raysolve
site_description: Show-your-working solver for the maths of ray tracing
docs_dir: docs
site_dir: site
strict: true
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

nav:
  - Home: index.md
  - Using raysolve:
      - Solving a problem: commands.md
      - Pasting a question: question.md
      - What you can type: input.md
      - Errors: errors.md
      - Limits: limits.md
      - How the answers are written: forms.md
      - The catalogue and errata: catalogue.md
  - Checking:
      - Checking answers: checking.md
      - Checking the working: working.md
      - The number rules: number-rules.md
      - The diagnosis codes: diagnoses.md
  - Teaching:
      - Documents: documents.md
      - Practice sets: practice.md
      - Practice keys: practice-keys.md
  - Scenes:
      - Tracing and rendering: scenes.md
      - The scene file: scene-files.md
  - Reference:
      - What accuracy costs: accuracy.md
      - Speed: speed.md
      - "--json": json.md
      - The library and Jupyter: library.md
      - Adding a shape: adding-a-shape.md
      - Development: development.md

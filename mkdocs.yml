# The docs site: scripts/docs.sh lays out its sources (docs/, the pages generated from the
# built tool, and the files they link to) and builds it with --strict into BUILD/docs/site.
site_name: throwcam
site_description: Camera networks for catching robots
copyright: throwcam contributors; the paper is Qadeer et al. (see Citing)
theme:
  name: material
  font: false          # the system's fonts: the site loads nothing from the network
  features:
    - navigation.sections
    - navigation.top
    - search.highlight
    - content.code.annotate
  palette:
    primary: blue grey
markdown_extensions:
  - tables
  - admonition
  - attr_list
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
plugins:
  - search
nav:
  - Home: README.md
  - Getting started: docs/getting-started.md
  - Tutorials:
      - Plan your cell: docs/tutorials/plan-your-cell.md
      - Plan a plant: docs/tutorials/plan-a-plant.md
      - Your own cameras and calibrations: docs/tutorials/cameras-and-calibrations.md
      - "Your robot: exporting a plan": docs/tutorials/your-robot.md
      - The catch: docs/tutorials/the-catch.md
      - Parts that are not spheres: docs/tutorials/parts.md
      - Splitting long jobs: docs/tutorials/splitting-long-jobs.md
  - Reference:
      - Commands: docs/reference/commands/index.md
      - simulate: docs/reference/commands/simulate.md
      - render: docs/reference/commands/render.md
      - observe: docs/reference/commands/observe.md
      - track: docs/reference/commands/track.md
      - calibrate-noise: docs/reference/commands/calibrate-noise.md
      - check-model: docs/reference/commands/check-model.md
      - grid: docs/reference/commands/grid.md
      - merge: docs/reference/commands/merge.md
      - plan: docs/reference/commands/plan.md
      - subsets: docs/reference/commands/subsets.md
      - dataset: docs/reference/commands/dataset.md
      - train: docs/reference/commands/train.md
      - evaluate: docs/reference/commands/evaluate.md
      - predict: docs/reference/commands/predict.md
      - report: docs/reference/commands/report.md
      - params: docs/reference/commands/params.md
      - view: docs/reference/commands/view.md
      - export: docs/reference/commands/export.md
      - identify: docs/reference/commands/identify.md
      - calibrate-rig: docs/reference/commands/calibrate-rig.md
      - network: docs/reference/commands/network.md
      - Study files: docs/reference/study-files.md
      - Parameters: docs/reference/parameters.md
      - Hardware catalogue: docs/reference/catalogue.md
      - From Python: docs/reference/python.md
      - Python API: docs/reference/python-api.md
      - Source layout: docs/reference/layout.md
      - Architecture: docs/architecture.md
  - How it works: docs/how-it-works.md
  - Accuracy: docs/accuracy.md
  - Performance: docs/performance.md
  - Reliability: docs/reliability.md
  - Results beside the paper: docs/results.md
  - Limits: docs/limits.md
  - Citing: docs/citing.md
  - Changelog: CHANGELOG.md

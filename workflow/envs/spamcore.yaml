# Software of every rule: spamcore and its dependencies (see pyproject.toml).
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - pip
  - pip:
      - -e ../..

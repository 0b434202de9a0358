"""The documentation stays what a newcomer reads: a short README for users that points to
the rest, no commit hashes or machine history in it, no timings in docstrings, and a
findings table with a row for every figure of the default study."""

import ast
import re

import pytest
from conftest import ROOT

from spamcore import config
from spamcore.report.figures import figures

README = (ROOT / "README.md").read_text()
DOCS = {path.relative_to(ROOT).as_posix(): path.read_text()
        for path in [ROOT / "README.md", *(ROOT / "docs").glob("*.md"),
                     ROOT / "benchmarks/README.md", ROOT / "config/README.md"]}
HASH = re.compile(r"\b(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}\b")
TIMING = re.compile(r"\d+(\.\d+)? ?(µs|ms|ns)\b|\d+(\.\d+)?[–-]?\d* ?% (faster|slower)"
                    r"|\d+(\.\d+)? times (faster|slower)|\b\d+ ?(min|minutes|s) of\b")


def test_the_readme_is_short_and_points_to_the_rest():
    assert len(README.splitlines()) <= 200
    for target in ("docs/methods.md", "docs/extending.md", "docs/outputs.md", "docs/running.md",
                   "benchmarks/README.md", "config/README.md", "results/reports/findings.md",
                   "config/config.yaml"):
        assert target in README, target
        assert (ROOT / target.replace("results/reports/findings.md", "spamcore")).exists()


@pytest.mark.parametrize("name", list(DOCS))
def test_no_commit_hash_machine_or_session_history_in_the_docs(name):
    text = DOCS[name]
    assert not HASH.search(text), HASH.search(text)
    assert not re.search(r"\bVM\b|issue \d+|\bsession\b", text)


def _docstrings(tree):
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.FunctionDef | ast.ClassDef):
            text = ast.get_docstring(node)
            if text:
                yield node, text


@pytest.mark.parametrize("path", sorted((ROOT / "spamcore").rglob("*.py")),
                         ids=lambda p: p.relative_to(ROOT).as_posix())
def test_docstrings_give_formulas_and_reasons_not_timings(path):
    for node, text in _docstrings(ast.parse(path.read_text())):
        assert not TIMING.search(text), (getattr(node, "name", "module"), TIMING.search(text))
        assert not HASH.search(text), (getattr(node, "name", "module"), HASH.search(text))


def test_the_findings_table_has_a_row_for_every_figure_with_claims():
    table = README[README.index("## Findings at a glance"):README.index("## Run a new sweep")]
    labels = [row.split("|")[1].replace(",", " ").split() for row in table.splitlines()
              if row.startswith("| fig") or row.startswith("| energy")]
    default = config.study(config.read_yaml(ROOT / "config/config.yaml"),
                           config.read_yaml(ROOT / "config/schema.yaml"))
    for name, figure in figures(default).items():
        if figure.claims:
            assert any(name.split("_")[0] in label for label in labels), name

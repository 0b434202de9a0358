"""Code inputs come from the imports: each job depends on exactly the spamcore modules its
script imports (directly or through other modules, as Python itself loads them), editing a
module reruns exactly those jobs and the ones downstream of their outputs, and a moved or
re-cloned checkout with its results/ and .snakemake/ reruns nothing."""

import json
import os
import re
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import pytest
from conftest import ROOT, TINY_CONFIG, snakemake

from spamcore import config, sources
from spamcore.report.figures import figures

pytestmark = pytest.mark.workflow
REGISTRY = figures(config.study(TINY_CONFIG, config.read_yaml(ROOT / "config/schema.yaml")))

# Run in a fresh interpreter: each target (a script, with the modules a generic script
# imports by name) in a forked child that executes the script with a `snakemake` object that
# stops it at its first use, i.e. right after its imports, then lists the spamcore modules
# Python has loaded.
ORACLE = r"""
import importlib, json, os, runpy, sys
import matplotlib, numba, numpy, scipy, xarray  # third-party, loaded once before forking
matplotlib.use("Agg")
import matplotlib.pyplot

class Stop(Exception):
    pass

class Stub:
    def __getattr__(self, name):
        raise Stop

out = {}
for target in json.loads(sys.argv[1]):
    read, write = os.pipe()
    if os.fork() == 0:
        try:
            runpy.run_path(target[0], init_globals={"snakemake": Stub()}, run_name="__main__")
        except Stop:
            pass
        for module in target[1:]:
            importlib.import_module(module)
        root = os.path.dirname(os.path.dirname(sys.modules["spamcore"].__file__))
        files = sorted(os.path.relpath(m.__file__, root) for name, m in list(sys.modules.items())
                       if name.split(".")[0] == "spamcore" and getattr(m, "__file__", None))
        os.write(write, json.dumps(files).encode())
        os._exit(0)
    os.close(write)
    with os.fdopen(read) as f:
        out[json.dumps(target)] = json.load(f)
    os.wait()
print(json.dumps(out))
"""


def _scripts():
    """{rule: its script}, read from the rule files."""
    text = "".join(p.read_text() for p in (ROOT / "workflow/rules").glob("*.smk"))
    return dict(re.findall(r"^rule (\w+):.*?^    script:\s+\"\.\./scripts/(\w+\.py)\"", text,
                           re.M | re.S))


def _jobs(dry_run):
    """The jobs of a dry run: rule, wildcards, inputs and outputs."""
    jobs = []
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", dry_run):
        head = re.match(r"(?:local)?rule (\w+):", block)
        if not head or head.group(1) == "all":
            continue
        fields = dict(re.findall(r"^    (input|output|wildcards): (.*)$", block, re.M))
        jobs.append({"rule": head.group(1),
                     "inputs": fields["input"].split(", ") if "input" in fields else [],
                     "outputs": tuple(fields["output"].split(", ")),
                     "wildcards": dict(w.split("=", 1) for w in
                                       fields.get("wildcards", "").split(", ") if w)})
    return jobs


def _target(job, scripts):
    """[script, modules that a generic script imports by name] of a job."""
    target = [str(ROOT / "workflow/scripts" / scripts[job["rule"]])]
    figure = REGISTRY.get(job["wildcards"].get("figure"))
    if job["rule"] == "plot":
        target.append(figure.module_name("plot"))
    if job["rule"] == "validate":
        target.append(figure.module_name("claims"))
    return target


@pytest.fixture(scope="module")
def dag(tiny_run):
    """Every job of the tiny study, with the spamcore files Python loads for its script."""
    jobs = _jobs(snakemake(tiny_run, "--dry-run", "--forceall").stdout)
    scripts = _scripts()
    targets = sorted({json.dumps(_target(job, scripts)) for job in jobs})
    result = subprocess.run([sys.executable, "-c", ORACLE, json.dumps(
        [json.loads(t) for t in targets])], capture_output=True, text=True, check=True)
    loaded = json.loads(result.stdout)
    for job in jobs:
        job["loads"] = set(loaded[json.dumps(_target(job, scripts))])
        job["script"] = f"workflow/scripts/{scripts[job['rule']]}"
    return jobs


def test_every_job_depends_on_exactly_the_modules_its_script_loads(dag):
    assert len(dag) > 60
    for job in dag:
        code = {p for p in job["inputs"] if p.startswith("spamcore/")}
        assert code == job["loads"], job["outputs"]
        assert job["script"] in job["inputs"], job["outputs"]  # the script itself, relative


def test_an_edited_module_is_parsed_again(tmp_path):
    package = tmp_path / "spamcore"
    package.mkdir()
    module = package / "a.py"
    module.write_text("import os\n")
    assert sources.imported_names(module, package) == ["os"]
    module.write_text("from . import b\nfrom .c import d\n")  # parses are cached by text
    assert sources.imported_names(module, package) == [
        "spamcore", "spamcore.b", "spamcore.c", "spamcore.c.d"]


def test_imports_nested_in_any_block_are_followed(tmp_path):
    """Imports in functions, classes, branches, handlers, loops, with and match blocks count
    (a lazy import still runs the module); names in expressions are no imports."""
    package = tmp_path / "spamcore"
    package.mkdir()
    (package / "a.py").write_text(
        "def f():\n    import spamcore.b\n"
        "class C:\n    from spamcore import c\n"
        "try:\n    pass\nexcept ImportError:\n    import spamcore.d\n"
        "else:\n    import spamcore.e\nfinally:\n    import spamcore.f\n"
        "for _ in ():\n    pass\nelse:\n    import spamcore.g\n"
        "with open(__file__):\n    if True:\n        pass\n    else:\n"
        "        import spamcore.h\n"
        "match 1:\n    case 1:\n        import spamcore.i\n"
        "x = [spamcore.j for spamcore in ()]\n")
    for name in "bcdefghij":
        (package / f"{name}.py").write_text("")
    files = sources.imported_files(package / "a.py", package)
    assert [f.stem for f in files] == list("bcdefghi")


def _downstream(jobs, first):
    """The jobs `first` and every job that reads an output of one of them, transitively."""
    scheduled, produced = set(first), {o for outputs in first for o in outputs}
    grown = True
    while grown:
        grown = False
        for job in jobs:
            if job["outputs"] not in scheduled and produced & set(job["inputs"]):
                scheduled.add(job["outputs"])
                produced |= set(job["outputs"])
                grown = True
    return scheduled


def _scheduled_after_editing(work, module):
    path = work / module
    original, stat = path.read_bytes(), path.stat()
    path.write_bytes(original + b"\n# edited by the test\n")
    try:
        out = snakemake(work, "--dry-run").stdout
    finally:
        path.write_bytes(original)
        os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns))
    return {job["outputs"] for job in _jobs(out)}


def _edit_each(work, modules):
    """[(module, jobs scheduled after editing it)], one module after another in `work`."""
    return [(module, _scheduled_after_editing(work, module)) for module in modules]


def test_editing_a_module_reruns_the_jobs_that_import_it_and_their_downstream(
        dag, tiny_run, tmp_path):
    """Every spamcore module in turn (in two copies of the finished tiny run, side by side)."""
    works = [tmp_path / name for name in ("a", "b")]
    for work in works:
        shutil.copytree(tiny_run, work, symlinks=True)
    modules = sorted(str(p.relative_to(tiny_run)) for p in (tiny_run / "spamcore").rglob("*.py"))
    assert len(modules) > 40
    shares = [modules[k::len(works)] for k in range(len(works))]
    with ThreadPoolExecutor(len(works)) as pool:  # one worker per copy: one edit at a time in it
        by_module = dict(kv for part in pool.map(_edit_each, works, shares) for kv in part)
    assert sorted(by_module) == modules
    for module, got in by_module.items():
        importers = {job["outputs"] for job in dag if module in job["loads"]}
        assert got == _downstream(dag, importers), module
    rules = {job["outputs"]: job["rule"] for job in dag}
    # the examples: dependencies the hand-written lists used to miss (the map's MD
    # points record the zone-boundary points their box admits, geometry of `core/lattices.py`)
    assert any(rules[o] == "stability_md" for o in by_module["spamcore/core/lattices.py"])
    # and none they do not have: the MD points import no theory, so editing it reruns only
    # the theory map and what reads it, not the map's MD jobs
    for module in ("lattice_dynamics", "elastic"):
        scheduled = {rules[o] for o in by_module[f"spamcore/theory/{module}.py"]}
        assert "stability_theory" in scheduled and "stability_md" not in scheduled, module
    assert any(rules[o] == "validate" and "fig1_density" in o[0]
               for o in by_module["spamcore/core/kernels.py"])
    assert any(rules[o] == "validate" and "fig4_trajectories" in o[0]
               for o in by_module["spamcore/core/analysis.py"])
    assert not by_module["spamcore/report/figures.py"]  # read when the DAG is built


def test_a_moved_checkout_with_its_results_reruns_nothing(tiny_run, tmp_path):
    """A re-clone has fresh file times; its copied results and .snakemake/ stay valid."""
    moved = tmp_path / "elsewhere" / "checkout"
    shutil.copytree(tiny_run, moved, symlinks=True)
    for path in [*(moved / "spamcore").rglob("*.py"), *(moved / "workflow").rglob("*"),
                 moved / "Snakefile"]:
        if path.is_file():
            path.touch()
    result = snakemake(moved, "--dry-run")
    assert "Nothing to be done" in result.stdout + result.stderr, result.stdout[-3000:]

"""The last classes of bad input, in-process: configs whose jobs would not fit the machine,
YAML read as a user means it, files that cannot be read, `--config` values, sections that
need another, and a NaN never written as an "ok" run.  Each case takes milliseconds."""

import copy
import dataclasses
import time
import tracemalloc

import numpy as np
import pytest
import xarray as xr
from conftest import ROOT, TINY_CONFIG, replaced

from spamcore import config, jobs
from spamcore.core import system
from spamcore.report.figures import check_needs
from spamcore.studies import estimates

SCHEMA = config.read_yaml(ROOT / "config/schema.yaml")
DEFAULT = config.read_yaml(ROOT / "config/config.yaml")
MEMORY = 24 * 2**30  # the study's machine, whatever machine runs the tests


# --- nothing accepted dies of its size ------------------------------------------------------

OVERSIZED = {  # section: (keys, value, the key the refusal names)
    "lattice_sums": (("lattice_sums", "h"), {"min": 2.0, "max": 150.0, "count": 2},
                     "lattice_sums.h"),
    "scenes": (("scenes", "fig4"), {**DEFAULT["scenes"]["fig4"], "steps": 10**9, "stride": 1},
               "scenes.fig4"),
    "melting": (("melting", "replicas", "cells"), [[4, 3], [4000, 3000]],
                "melting.replicas.cells"),
    "lattice_dynamics": (("lattice_dynamics", "cells"), {"few_k": {"square": [10**5, 10**5]}},
                         "lattice_dynamics"),
    "stability_map": (("stability_map", "h", "count"), 10**12 + 1, "stability_map"),
    "energy_conservation": (("energy_conservation", "jump_duration"), 1.0e7,
                            "energy_conservation.jump_duration"),
    "timestep_stability": (("timestep_stability", "scene", "cells"), [4000, 3000],
                           "timestep_stability.steps"),
    "accuracy_vs_cost": (("accuracy_vs_cost", "duration"), 4.0e7, "accuracy_vs_cost.dts"),
    "lattice_sum_convergence": (("lattice_sum_convergence", "cost_cells"), [16000, 12000],
                                "lattice_sum_convergence.cost_cells"),
    "free_surfaces": (("free_surfaces", "drops", "cells"), [8000, 8000], "free_surfaces.drops"),
    "liquid_surface": (("liquid_surface", "drops", "radii"), [9.0, 12.0, 30000.0],
                       "liquid_surface.drops.radii"),
    "kernel_transforms": (("kernel_transforms", "count"), 10**10, "kernel_transforms.count"),
    "pressure_stability": (("pressure_stability", "zone_points"), 10**5, "pressure_stability"),
    "pairing_md": (("pairing_md", "run"), {**DEFAULT["pairing_md"]["run"], "steps": 10**9,
                                           "stride": 1}, "pairing_md.run"),
}


def test_every_section_of_the_study_has_its_estimate_and_a_test():
    assert set(estimates.SECTIONS) == {f.name for f in dataclasses.fields(config.Study)}
    assert set(OVERSIZED) == set(estimates.SECTIONS)


def test_the_estimates_count_what_the_jobs_do():
    from spamcore.studies import timestep
    from spamcore.theory import transforms

    assert estimates.BISECTION_RUNS == timestep.MAX_TRIES
    assert estimates.TRANSFORM_NODES == transforms.NODES


def test_the_default_study_fits_the_machine_without_a_warning():
    study = config.study(DEFAULT, SCHEMA)
    assert estimates.check(study, memory=MEMORY) == []
    assert {e.job.split()[0] for e in estimates.estimates(study)} >= {
        "lattice_sums", "md_scene", "md_replica", "lattice_dynamics", "stability_theory",
        "stability_md", "energy_conservation_study", "timestep_stability", "accuracy_vs_cost",
        "lattice_sum_convergence", "surface_tension_kernel", "drops", "laplace",
        "liquid_surface_kernel", "kernel_transforms", "pressure_stability", "pairing_md"}


@pytest.mark.parametrize("section", list(OVERSIZED))
def test_a_job_beyond_the_machine_is_refused_at_start_up_without_allocating_it(section):
    keys, value, named = OVERSIZED[section]
    raw = replaced(DEFAULT, keys, value)
    tracemalloc.start()
    start = time.perf_counter()
    try:
        with pytest.raises(config.ConfigError) as err:
            estimates.check(config.study(raw, SCHEMA), memory=MEMORY)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    message = str(err.value)
    assert message.startswith(f"config error at '{named}': ") and "\n" not in message
    assert "more than this machine's 24 GiB" in message or "no run" in message, message
    assert peak < 50 * 2**20 and time.perf_counter() - start < 2.0


def test_a_grid_too_long_to_make_is_refused_before_it_is_made():
    """The map's MD h is checked on the grid by arithmetic (`Grid.holds`): a grid of 10^12
    values is never made."""
    grid = config.Grid(min=2.0, max=5.0, count=13)
    assert all(grid.holds(h) for h in grid.values)
    assert not grid.holds(3.1) and not grid.holds(5.25) and not grid.holds(1.75)
    assert config.Grid(min=2.0, max=5.0, count=10**12 + 1).holds(3.0)
    assert config.Grid(min=3.0, max=3.0, count=1).holds(3.0)
    raw = replaced(DEFAULT, ("stability_map", "h", "count"), 3_000_000_001)
    tracemalloc.start()
    try:
        study = config.study(raw, SCHEMA)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert study.stability_map.h.count == 3_000_000_001 and peak < 50 * 2**20


# --- YAML as a user means it ------------------------------------------------------------------


def _read(tmp_path, text, name="config.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return config.read_yaml(path)


def test_numbers_follow_yaml_1_2(tmp_path):
    values = _read(tmp_path, "a: 1e-3\nb: 1.0e-3\nc: .5\nd: 0o17\ne: 0x1F\nf: yes\ng: 2001-12-14\n"
                             "h: -.inf\ni: 0\nj: +3\nk: ~\n")
    assert values == {"a": 0.001, "b": 0.001, "c": 0.5, "d": 15, "e": 31, "f": "yes",
                      "g": "2001-12-14", "h": float("-inf"), "i": 0, "j": 3, "k": None}
    assert isinstance(values["a"], float) and isinstance(values["d"], int)


@pytest.mark.parametrize("text, problem", [
    ("h:\n  count: 0301\n", "'0301' is a number with a leading zero"),
    ("scene:\n  dt: 11:06:40\n", "'11:06:40' is a sexagesimal number"),
])
def test_yaml_1_1_readings_are_refused_naming_the_line(tmp_path, text, problem):
    with pytest.raises(config.ConfigError, match=rf"config.yaml' line 2, column \d+: not valid "
                                                 rf"YAML \({problem}"):
        _read(tmp_path, text)
    assert _read(tmp_path, text.replace(text.split(": ")[-1].strip(), '"x"'))  # quoted: a name


def test_the_default_files_read_as_before():
    """The study's own files mean the same in YAML 1.1 and 1.2."""
    import yaml

    for name in ("config/config.yaml", "config/extended.yaml", "config/schema.yaml"):
        assert config.read_yaml(ROOT / name) == yaml.safe_load((ROOT / name).read_text())


def _alias_bomb(levels=9):
    lines = ['a0: &a0 ["x", "x", "x", "x", "x", "x", "x", "x", "x", "x"]']
    for k in range(1, levels + 1):
        lines.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 10) + "]")
    return "\n".join([*lines, f"unknown_key: *a{levels}"]) + "\n"


@pytest.mark.parametrize("text, problem", [
    (_alias_bomb(), "its aliases expand to more than 100000 values"),
    ("x: &a [*a]\n", "an alias inside the value it names"),
    ("x: " + "[" * 5000 + "]" * 5000 + "\n", "nested deeper than 32 levels"),
    ("a: &a [1]\n" + "".join(f"b{k}: &b{k} [*{'a' if k == 0 else f'b{k - 1}'}]\n"
                             for k in range(40)), "its aliases expand to deeper than 32"),
])
def test_a_document_that_expands_too_far_is_refused_at_once(tmp_path, text, problem):
    start = time.perf_counter()
    with pytest.raises(config.ConfigError, match=f"not valid YAML \\({problem}"):
        _read(tmp_path, text)
    assert time.perf_counter() - start < 1.0


def test_a_file_that_cannot_be_read_is_refused_naming_it(tmp_path):
    (tmp_path / "folder.yaml").mkdir()
    with pytest.raises(config.ConfigError, match="folder.yaml': is a folder, not a YAML file$"):
        config.read_yaml(tmp_path / "folder.yaml")
    (tmp_path / "latin1.yaml").write_bytes("melting:\n  threshold: 0.5  # café\n".encode("latin-1"))
    with pytest.raises(config.ConfigError, match=r"latin1.yaml': is not UTF-8 text \(byte 32\)"):
        config.read_yaml(tmp_path / "latin1.yaml")


def test_command_line_values_are_read_as_yaml():
    """Snakemake hands nested --config values on as strings ('0.5')."""
    given = {"melting": {"threshold": "0.5", "replicas": {"scenes": ["fig4"], "seeds": ["1"]}}}
    assert config.command_line(given) == {
        "melting": {"threshold": 0.5, "replicas": {"scenes": ["fig4"], "seeds": [1]}}}
    with pytest.raises(config.ConfigError, match=r"^config error at 'melting': --config gives "
                                                 r"'\{threshold: 0.5', not a mapping: write "
                                                 r"--config 'melting=\{key: value, ...\}'"):
        config.command_line({"melting": "{threshold: 0.5"})
    with pytest.raises(config.ConfigError, match="^config error at 'melting.threshold': "
                                                 r"\(from --config\) '0301' is a number with a "
                                                 "leading zero"):
        config.command_line({"melting": {"threshold": "0301"}})
    study = config.study(config.overlaid(TINY_CONFIG, config.command_line(given)), SCHEMA)
    assert study.melting.threshold == 0.5


def test_files_and_values_are_laid_over_the_config_as_snakemake_does(tmp_path):
    from snakemake.common.configfile import load_configfile
    from snakemake.utils import update_config

    overlay = tmp_path / "overlay.yaml"
    overlay.write_text("melting:\n  threshold: 0.5\nscenes:\n  fig4:\n    dt: 0.1\n")
    ours = config.layered(ROOT / "config/config.yaml",
                          [ROOT / "config/extended.yaml", overlay],
                          {"melting": {"report_thresholds": ["0.2"]}})
    theirs = copy.deepcopy(load_configfile(ROOT / "config/config.yaml"))
    for path in (ROOT / "config/extended.yaml", overlay):
        update_config(theirs, load_configfile(path))
    update_config(theirs, {"melting": {"report_thresholds": [0.2]}})
    assert ours == theirs
    assert config.layered(None, [overlay]) == config.read_yaml(overlay)


# --- sections, scenes and datasets ------------------------------------------------------------


def test_a_section_without_the_section_its_figure_needs_is_refused_naming_both():
    raw = copy.deepcopy(TINY_CONFIG)
    del raw["kernel_transforms"]
    with pytest.raises(config.ConfigError, match="^config error at 'pressure_stability': needs "
                                                 "the kernel_transforms section too"):
        check_needs(config.study(raw, SCHEMA))
    del raw["pressure_stability"]
    with pytest.raises(config.ConfigError, match="^config error at 'pairing_md': needs the "
                                                 "kernel_transforms section too"):
        check_needs(config.study(raw, SCHEMA))
    del raw["pairing_md"]
    check_needs(config.study(raw, SCHEMA))


def test_replicas_of_scenes_the_config_does_not_have_name_both_keys():
    raw = copy.deepcopy(TINY_CONFIG)
    del raw["scenes"]
    with pytest.raises(config.ConfigError, match=r"^config error at 'scenes': the config has no "
                                                 r"scenes, but melting.replicas.scenes names "):
        config.study(raw, SCHEMA)


def test_a_run_of_one_particle_or_a_non_finite_start_stops_with_its_cause():
    with pytest.raises(ValueError, match="need at least 2 particles, got 1"):
        system.random_displacements(1, 0.02, 1)
    from spamcore.studies import scenes

    scene = config.study(TINY_CONFIG, SCHEMA).scenes["fig4"]
    start, potential = scenes.build(scene)
    start.positions[0, 0] = np.nan
    from spamcore.core import dynamics

    with pytest.raises(ValueError, match="the start is not finite"):
        dynamics.simulate(start, potential, "rk4", 0.05, 10, 10)


def test_a_nan_is_never_written_with_status_ok(tmp_path):
    ds = xr.Dataset({"energy_error": ("time", [0.0, np.nan]),
                     "melting_time": ("threshold", [np.nan])}, attrs={"status": "ok"})
    ds["melting_time"].attrs["nan_means"] = "not melted within the run"
    path = tmp_path / "scene.nc"
    with pytest.raises(ValueError, match="energy_error holds NaN although the run's status is ok"):
        jobs.save_dataset(ds, path, {}, "md_scene")
    assert not path.exists()
    jobs.save_dataset(ds.assign(energy_error=("time", [0.0, 1e-9])), path, {}, "md_scene")
    jobs.save_dataset(ds.assign_attrs(status="energy error above the blow-up limit"),
                      tmp_path / "blown.nc", {}, "md_scene")
    assert path.exists() and (tmp_path / "blown.nc").exists()


def _numbers(node, path=()):
    """(path, value) of every number of a config."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _numbers(v, (*path, k))
    elif isinstance(node, list):
        for k, v in enumerate(node):
            yield from _numbers(v, (*path, k))
    elif isinstance(node, int | float) and not isinstance(node, bool):
        yield path, node


EXTREMES = {float: (1e308, 1e200, 5e-324), int: (2**62,)}


def test_an_extreme_number_at_any_key_is_refused_in_one_line_or_accepted():
    """No OverflowError, no 200-digit "use at least": every number of the tiny config set to
    the extremes of its type, one at a time."""
    import warnings

    cases = 0
    for path, value in _numbers(TINY_CONFIG):
        for extreme in EXTREMES[type(value)]:
            cases += 1
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # no overflow warning either
                try:
                    study = config.study(replaced(TINY_CONFIG, path, extreme), SCHEMA)
                    check_needs(study)
                    estimates.check(study, memory=MEMORY)
                except config.ConfigError as err:
                    assert "\n" not in str(err) and len(str(err)) < 400, (path, extreme)
    assert cases > 300

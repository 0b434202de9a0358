"""The config as typed objects, and every refusal, in-process (spamcore.config)."""

import copy
import dataclasses
import os
import re

import numpy as np
import pytest
from conftest import ROOT, TINY_CONFIG, replaced

from spamcore import config
from spamcore.core import kernels
from spamcore.core.potentials import Coefficients

SCHEMA = config.read_yaml(ROOT / "config/schema.yaml")


def _study(raw):
    return config.study(raw, SCHEMA)


def _with(keys, value):
    return replaced(TINY_CONFIG, keys, value)


def test_the_tiny_config_builds_frozen_typed_objects():
    study = _study(TINY_CONFIG)
    scene = study.scenes["fig4"]
    assert isinstance(scene, config.Scene) and scene.cells == (4, 3)
    assert scene.coefficients == Coefficients(1.0, 0.0, 0.0)  # curv: the schema's default 0
    assert scene.rho0 is None and scene.duration == pytest.approx(20.0)
    assert isinstance(study.lattice_sums.h, config.Grid)
    np.testing.assert_array_equal(study.lattice_sums.h.values, np.linspace(2.0, 5.0, 31))
    assert study.melting.thresholds == (0.1, 0.5, 1.0)
    assert study.replica("fig5", (8, 6), 3) == study.scenes["fig5"].with_(cells=(8, 6), seed=3)
    with pytest.raises(dataclasses.FrozenInstanceError):
        scene.h = 4.0


def test_the_default_config_is_accepted():
    study = _study(config.read_yaml(ROOT / "config/config.yaml"))
    assert study.free_surfaces.drops.a_grad == (0.0, 0.3, 1.0)
    assert study.liquid_surface.drops.kernel in study.liquid_surface.kernels


def test_the_extended_overlay_is_accepted_over_the_default():
    """config/extended.yaml, laid over the default as `--configfile` does (mappings merged
    key by key)."""

    def merged(base, over):
        return {k: merged(base[k], v) if isinstance(v, dict) and isinstance(base.get(k), dict)
                else v for k, v in {**base, **over}.items()}

    overlay = config.read_yaml(ROOT / "config/extended.yaml")
    study = _study(merged(config.read_yaml(ROOT / "config/config.yaml"), overlay))
    assert len(study.liquid_surface.temperatures) > 1
    assert study.stability_map.md.kernel == "smooth" in study.stability_map.kernels


def test_sections_left_out_are_none_and_defaults_are_filled():
    scenes = {name: TINY_CONFIG["scenes"][name] for name in ("fig4", "fig5", "fig5_long")}
    raw = {"scenes": copy.deepcopy(scenes)}
    study = _study(raw)
    assert study.energy_conservation is None and study.free_surfaces is None
    assert study.lattice_sums.h.count == 301 and study.lattice_dynamics.kernel == "lucy"
    assert study.melting.replicas.scenes == ("fig4", "fig5", "fig5_long")
    assert study.melting.stop_when_melted == ()  # every scene runs its full length
    assert study.melting.scene_stop("fig5_long") is None and study.melting.stop_threshold == 1.0
    assert raw == {"scenes": scenes}  # the input is not changed


def test_a_listed_scene_stops_at_the_largest_threshold():
    scenes = {name: TINY_CONFIG["scenes"][name] for name in ("fig4", "fig5", "fig5_long")}
    melting = {"threshold": 0.5, "report_thresholds": [0.1, 1.5],
               "stop_when_melted": ["fig5_long"]}
    study = _study({"scenes": copy.deepcopy(scenes), "melting": melting})
    assert study.melting.stop_threshold == 1.5  # every reported melting time is then known
    assert study.melting.scene_stop("fig5_long") == 1.5
    assert study.melting.scene_stop("fig4") is None


def test_allowed_names_come_from_the_registries():
    schema = config.with_registries(SCHEMA)
    assert schema["$defs"]["kernel"]["enum"] == ["lucy", "smooth", "m4", "m6", "wendland_c4",
                                                 "wendland_c6"]
    assert schema["$defs"]["stable_integrator"]["enum"] == ["rk4", "verlet"]
    assert schema["$defs"]["potential"]["enum"] == ["rho", "rho_grad", "rho_curv",
                                                    "rho_grad_curv"]


BAD_CONFIGS = {
    "unknown lattice": (("lattice_sums", "lattices"), ["square", "kagome"],
                        "lattice_sums.lattices.1"),
    "unknown kernel": (("lattice_sums", "kernels"), ["gauss"], "lattice_sums.kernels.0"),
    "h <= 0": (("lattice_sums", "h", "min"), 0.0, "lattice_sums.h.min"),
    "h not a number": (("lattice_sums", "h", "max"), "five", "lattice_sums.h.max"),
    "empty grid": (("lattice_sums", "h", "count"), 0, "lattice_sums.h.count"),
    "no lattices": (("lattice_sums", "lattices"), [], "lattice_sums.lattices"),
    "reversed grid": (("lattice_sums", "h", "min"), 6.0, "lattice_sums.h"),
    "misspelled key": (("lattice_sums", "hh"), 3, "lattice_sums"),
    "box shorter than 2h": (("scenes", "fig4", "cells"), [3, 3], "scenes.fig4.cells"),
    "dt <= 0": (("scenes", "fig4", "dt"), 0.0, "scenes.fig4.dt"),
    "negative steps": (("scenes", "fig5", "steps"), -10, "scenes.fig5.steps"),
    "stride larger than the run": (("scenes", "fig4", "stride"), 500, "scenes.fig4.stride"),
    "unknown integrator": (("scenes", "fig4", "integrator"), "euler",
                           "scenes.fig4.integrator"),
    "unknown potential term": (("scenes", "fig4", "coefficients", "curvature"), 1.0,
                               "scenes.fig4.coefficients"),
    "seed not an integer": (("scenes", "fig4", "seed"), 1.5, "scenes.fig4.seed"),
    "scene name with a path separator": (("scenes", "../evil"), TINY_CONFIG["scenes"]["fig4"],
                                         "scenes"),
    "replica of an unknown scene": (("melting", "replicas", "scenes"), ["fig9"],
                                    "melting.replicas.scenes"),
    "replica box shorter than 2h": (("melting", "replicas", "cells"), [[2, 2]],
                                    "melting.replicas.cells"),
    "an unknown scene stops when melted": (("melting", "stop_when_melted"), ["fig9"],
                                           "melting.stop_when_melted"),
    "dt not dividing the frame time": (("accuracy_vs_cost", "dts"), [0.3, 0.1],
                                       "accuracy_vs_cost.dts.0"),
    "accuracy sweep of an unknown scene": (("accuracy_vs_cost", "scenes"), ["fig6"],
                                           "accuracy_vs_cost.scenes"),
    "horizon beyond the run": (("accuracy_vs_cost", "horizon"), 40.0,
                               "accuracy_vs_cost.horizon"),
    "energy dt not dividing the duration": (("energy_conservation", "dts"), [0.05, 0.3],
                                            "energy_conservation.dts.1"),
    "energy scene's dt not dividing the jump run": (("energy_conservation", "jump_duration"),
                                                    5.01, "energy_conservation.scene.dt"),
    "energy scene's stride not dividing its steps": (("energy_conservation", "scene",
                                                      "stride"), 300,
                                                     "energy_conservation.scene.stride"),
    "energy scene's box shorter than 2h": (("energy_conservation", "scene", "cells"), [3, 3],
                                           "energy_conservation.scene.cells"),
    "stability search of an unstable integrator": (("timestep_stability", "integrators"),
                                                   ["rk2"], "timestep_stability.integrators.0"),
    "stability search from a stressed start": (("timestep_stability", "scene", "rho0"), 1.1,
                                               "timestep_stability.scene.rho0"),
    "unknown potential label": (("timestep_stability", "potentials"), ["grad"],
                                "timestep_stability.potentials.0"),
    "cost box shorter than 2h": (("lattice_sum_convergence", "cost_h"), [2.0, 9.0],
                                 "lattice_sum_convergence.cost_cells"),
    "map cell shorter than 2h": (("stability_map", "cells", "few_k", "hexagonal"), [2, 2],
                                 "stability_map.cells.few_k.hexagonal"),
    "map MD of a kernel the map lacks": (("stability_map", "kernels"), ["lucy"],
                                         "stability_map.md.kernel"),
    "map MD off the h grid": (("stability_map", "md", "h"), 3.1, "stability_map.md.h"),
    "map MD a_curv not in the map": (("stability_map", "md", "a_curv"), [1.0, 2.0],
                                     "stability_map.md.a_curv"),
    "map MD stride not dividing its steps": (("stability_map", "md", "run", "stride"), 70,
                                             "stability_map.md.run.stride"),
    "map a_curv that label alike": (("stability_map", "a_curv"), [1.0, 1.0000001],
                                    "stability_map.a_curv"),
    "map grid of one value with max above min": (("stability_map", "h", "max"), 4.0,
                                                 "stability_map.h"),
    "reversed lattice-dynamics grid": (("lattice_dynamics", "h", "min"), 4.0,
                                       "lattice_dynamics.h"),
    "map cell label with a path": (("stability_map", "cells", "../up"),
                                   TINY_CONFIG["stability_map"]["cells"]["few_k"],
                                   "stability_map.cells"),
    "map cell label with a trailing newline": (("stability_map", "cells", "few_k\n"),
                                               TINY_CONFIG["stability_map"]["cells"]["few_k"],
                                               "stability_map.cells"),
    "lattice-dynamics cell label with a slash": (("lattice_dynamics", "cells", "a/b"),
                                                 TINY_CONFIG["lattice_dynamics"]["cells"]["few_k"],
                                                 "lattice_dynamics.cells"),
    "scene name with a trailing newline": (("scenes", "fig4x\n"), TINY_CONFIG["scenes"]["fig4"],
                                           "scenes"),
    "scene name too long": (("scenes", "s" * 65), TINY_CONFIG["scenes"]["fig4"], "scenes"),
    "scene named by a number": (("scenes", 123), TINY_CONFIG["scenes"]["fig4"], "scenes.123"),
    "cell labelled by a number": (("stability_map", "cells", 1),
                                  TINY_CONFIG["stability_map"]["cells"]["few_k"],
                                  "stability_map.cells.1"),
    "NaN": (("scenes", "fig4", "dt"), float("nan"), "scenes.fig4.dt"),
    "infinity": (("lattice_sums", "h", "max"), float("inf"), "lattice_sums.h.max"),
    "minus infinity in a list": (("accuracy_vs_cost", "dts"), [0.1, float("-inf")],
                                 "accuracy_vs_cost.dts.1"),
    "a whole-number float for an integer count": (("lattice_sums", "h", "count"), 31.0,
                                                  "lattice_sums.h.count"),
    "a whole-number float for steps": (("scenes", "fig4", "steps"), 400.0,
                                       "scenes.fig4.steps"),
    "a whole-number float for a stride": (("scenes", "fig5", "stride"), 100.0,
                                          "scenes.fig5.stride"),
    "a whole-number float in cells": (("scenes", "fig4", "cells"), [4.0, 3],
                                      "scenes.fig4.cells.0"),
    "a boolean for an integer": (("scenes", "fig4", "seed"), True, "scenes.fig4.seed"),
    "an integer beyond 64 bits": (("scenes", "fig4", "steps"), 2**64, "scenes.fig4.steps"),
    "drop margin below 2h": (("free_surfaces", "drops", "margin"), 5.0,
                             "free_surfaces.drops.margin"),
    "negative friction": (("free_surfaces", "drops", "friction"), -0.1,
                          "free_surfaces.drops.friction"),
    "drop stride not dividing the run": (("free_surfaces", "drops", "stride"), 300,
                                         "free_surfaces.drops.stride"),
    "one Laplace disc": (("free_surfaces", "laplace", "radii"), [8.0],
                         "free_surfaces.laplace.radii"),
    "Laplace margin below 2h": (("free_surfaces", "laplace", "margin"), 1.0,
                                "free_surfaces.laplace.margin"),
    "drops without the a_grad = 0 reference": (("free_surfaces", "drops", "a_grad"), [1.0],
                                               "free_surfaces.drops.a_grad"),
    "slabs without a gradient term": (("free_surfaces", "surface_tension", "a_grad"), [0.0],
                                      "free_surfaces.surface_tension.a_grad"),
    "a liquid case kernel not in the sweep": (("liquid_surface", "drops", "kernel"), "m6x",
                                              "liquid_surface.drops.kernel"),
    "a liquid convergence kernel outside the list": (
        ("liquid_surface", "kernels"), ["smooth"], "liquid_surface.convergence.kernel"),
    "a liquid slab box shorter than 2h": (("liquid_surface", "width"), 5, "liquid_surface.width"),
    "a liquid time that is no whole number of steps": (("liquid_surface", "production"), 4000.05,
                                                       "liquid_surface.production"),
    "a liquid run of one sample per block": (("liquid_surface", "blocks"), 2000,
                                             "liquid_surface.blocks"),
    "liquid slabs without the a_grad = 0 reference": (("liquid_surface", "a_grad"), [0.3, 1.0],
                                                      "liquid_surface.a_grad"),
    "a zero liquid temperature": (("liquid_surface", "temperatures"), [0.0],
                                  "liquid_surface.temperatures.0"),
    "a float number of liquid blocks": (("liquid_surface", "blocks"), 10.5,
                                        "liquid_surface.blocks"),
    "a drop range beyond the drops' margin": (("pairing_md", "drop_h"), [9.0],
                                              "pairing_md.drop_h"),
    "a box label the lattice has no default for": (
        ("lattice_dynamics", "cells"), {"odd": {"square": [5, 5], "triangular": [5, 3]}},
        "lattice_dynamics.cells.odd.hexagonal"),
    "a map box label the lattice has no default for": (
        ("stability_map", "cells"), {"mine": {"square": [7, 7]}},
        "stability_map.cells.mine.triangular"),
    "a box for a lattice that is not in the registry": (
        ("stability_map", "cells", "few_k", "kagome"), [5, 5], "stability_map.cells.few_k"),
    "a potential whose every term is 0": (("scenes", "fig4", "coefficients"),
                                          {"rho": 0.0, "grad": 0.0},
                                          "scenes.fig4.coefficients"),
    "a zero coefficient of a term the section sweeps": (
        ("timestep_stability", "coefficients"), {"rho": 0.0, "grad": 1.0, "curv": 1.0},
        "timestep_stability.coefficients.rho"),
    "a zero a_grad where every potential label is swept": (
        ("lattice_dynamics", "coefficients"), {"rho": 1.0, "grad": 0.0},
        "lattice_dynamics.coefficients.grad"),
    "a one-particle scene": (("scenes", "fig4"), {**TINY_CONFIG["scenes"]["fig4"],
                                                 "lattice": "square", "cells": [1, 1],
                                                 "h": 0.5}, "scenes.fig4.cells"),
    "a one-particle replica box": (("melting", "replicas", "cells"), [[1, 1]],
                                   "melting.replicas.cells"),
    "a time step twice in a list": (("energy_conservation", "dts"), [0.05, 0.05],
                                    "energy_conservation.dts"),
    "an h twice in cost_h": (("lattice_sum_convergence", "cost_h"), [2.0, 2.0],
                             "lattice_sum_convergence.cost_h"),
    "a kernel twice": (("lattice_sums", "kernels"), ["lucy", "lucy"], "lattice_sums.kernels"),
    "a replica box twice": (("melting", "replicas", "cells"), [[4, 3], [4, 3]],
                            "melting.replicas.cells"),
    "a reported threshold twice": (("melting", "report_thresholds"), [0.1, 0.1],
                                   "melting.report_thresholds"),
    "a replica scene twice": (("melting", "replicas", "scenes"), ["fig4", "fig4"],
                              "melting.replicas.scenes"),
    "an empty list of map MD a_curv": (("stability_map", "md", "a_curv"), [],
                                       "stability_map.md.a_curv"),
    "an h of 1e308": (("scenes", "fig4", "h"), 1e308, "scenes.fig4.cells"),
    "an h of 1e200": (("scenes", "fig4", "h"), 1e200, "scenes.fig4.cells"),
    "a denormal time step in a list": (("energy_conservation", "dts"), [5e-324, 0.1],
                                       "energy_conservation.dts.0"),
    "a denormal scene time step": (("energy_conservation", "scene", "dt"), 5e-324,
                                   "energy_conservation.scene.dt"),
    "a denormal reference time step": (("accuracy_vs_cost", "reference_dt"), 5e-324,
                                       "accuracy_vs_cost.reference_dt"),
    "a reference dt whose double does not divide the frame": (
        ("accuracy_vs_cost", "reference_dt"), 0.4, "accuracy_vs_cost.reference_dt"),
}


@pytest.mark.parametrize("case", list(BAD_CONFIGS))
def test_a_bad_config_is_refused_naming_the_key(case):
    keys, value, named = BAD_CONFIGS[case]
    with pytest.raises(config.ConfigError) as err:
        _study(_with(keys, value))
    message = str(err.value)
    assert message.startswith(f"config error at '{named}': ")
    assert "\n" not in message and len(message) < 400


def test_a_lattice_left_out_of_a_box_label_takes_its_registry_box():
    from spamcore.core import lattices

    study = _study(_with(("stability_map", "cells"), {"few_k": {"square": [9, 9]},
                                                     "all_k": {}}))
    assert study.stability_map.cells["few_k"] == {
        "square": (9, 9), "triangular": lattices.lattice("triangular").boxes["few_k"],
        "hexagonal": lattices.lattice("hexagonal").boxes["few_k"]}
    assert study.stability_map.cells["all_k"] == {
        lat: lattices.lattice(lat).boxes["all_k"] for lat in study.stability_map.lattices}
    only = _study(_with(("stability_map", "lattices"), ["hexagonal"]))
    assert {lat for boxes in only.stability_map.cells.values() for lat in boxes} == {"hexagonal"}


def test_the_refusal_says_what_is_allowed():
    allowed = re.escape(str(list(kernels.KERNELS)))
    with pytest.raises(config.ConfigError, match=rf"'gauss' is not one of {allowed}"):
        _study(_with(("lattice_sums", "kernels"), ["gauss"]))
    with pytest.raises(config.ConfigError, match="use at least 4 x 3 cells"):
        _study(_with(("scenes", "fig4", "cells"), [3, 3]))
    with pytest.raises(config.ConfigError, match="allowed: kernels, lattices, h, mass"):
        _study(_with(("lattice_sums", "hh"), 3))


def test_yaml_errors_and_missing_files_name_the_file(tmp_path):
    path = tmp_path / "config.yaml"
    path.write_text("lattice_sums:\n  kernels: [lucy, smooth\n  mass: 1\n")
    with pytest.raises(config.ConfigError, match=r"config.yaml' line 3, column \d+: not valid "
                                                 "YAML"):
        config.read_yaml(path)
    with pytest.raises(config.ConfigError, match="no such file"):
        config.read_yaml(tmp_path / "missing.yaml")


def test_a_key_given_twice_is_refused_but_a_merge_may_be_overridden(tmp_path):
    path = tmp_path / "config.yaml"
    path.write_text("scenes:\n  fig4: &fig4\n    dt: 0.05\n    steps: 10\n    dt: 0.1\n")
    with pytest.raises(config.ConfigError, match=r"config.yaml' line 5, column 5: not valid "
                                                 r"YAML \(the key 'dt' is given twice\)"):
        config.read_yaml(path)
    path.write_text("a: &a {dt: 0.05, steps: 10}\nb:\n  <<: *a\n  dt: 0.1\n")
    assert config.read_yaml(path)["b"] == {"dt": 0.1, "steps": 10}


@pytest.mark.parametrize("text, what", [("", "an empty file"), ("- 1\n- 2\n", "a list"),
                                        ("3\n", "a int")])
def test_a_config_file_that_is_not_a_mapping_is_refused(tmp_path, text, what):
    path = tmp_path / "overlay.yaml"
    path.write_text(text)
    with pytest.raises(config.ConfigError, match=f"overlay.yaml': must be a mapping of "
                                                 f"sections .*, got {what}"):
        config.read_yaml(path)


def test_json_nan_and_infinity_are_refused():
    import json

    raw = json.loads(json.dumps(TINY_CONFIG).replace('"dt": 0.05', '"dt": NaN', 1))
    with pytest.raises(config.ConfigError, match="must be a finite number, got nan"):
        _study(raw)
    raw = json.loads(json.dumps(TINY_CONFIG).replace('"mass": 1.0', '"mass": Infinity', 1))
    with pytest.raises(config.ConfigError, match="lattice_sums.mass': must be a finite"):
        _study(raw)


def test_jobs_of_hours_are_warned_of_and_jobs_beyond_the_memory_refused():
    from spamcore.studies import estimates

    study = _study(TINY_CONFIG)
    assert estimates.check(study) == []
    long = _with(("scenes", "fig5_long", "steps"), 400_000_000)
    lines = estimates.check(_study(long))
    assert len(lines) == 2 and all(ln.startswith("warning: job md_") for ln in lines)
    assert "md_scene fig5_long will take about" in lines[0] and "h on this machine" in lines[0]
    assert "config key scenes.fig5_long" in lines[0]
    memory = 24 * 2**30
    big = _with(("scenes", "fig4", "stride"), 1)
    big["scenes"]["fig4"]["steps"] = int(0.75 * memory / estimates.frame_bytes(48, 1))
    lines = estimates.check(_study(big), memory=memory)
    assert any("md_scene fig4 needs about" in ln and "more than half" in ln for ln in lines)
    big["scenes"]["fig4"]["steps"] *= 2
    with pytest.raises(config.ConfigError, match=r"^config error at 'scenes.fig4': job md_scene "
                                                 r"fig4 would need about .* GiB, more than"):
        estimates.check(_study(big), memory=memory)
    hot = _with(("liquid_surface", "production"), 4e7)
    hot["liquid_surface"]["sample_time"] = 4e5
    lines = estimates.check(_study(hot), memory=memory)
    assert any("job liquid_drops will take about" in ln for ln in lines)
    assert sum(ln.startswith("warning: job liquid_surface_kernel") and "will take" in ln
               for ln in lines) == 2  # one per kernel


def test_only_scenes_with_pair_lists_long_enough_for_the_parallel_passes_take_threads():
    from spamcore.core import potentials
    from spamcore.studies import estimates

    study = _study(TINY_CONFIG)
    assert {estimates.scene_threads(s) for s in study.scenes.values()} == {1}
    big = dataclasses.replace(study.scenes["fig4"], cells=(64, 48))  # 12 288 particles
    assert 0.5 * 12288 * np.pi * big.h**2 >= potentials.PARALLEL_PAIRS
    assert estimates.scene_threads(big) == min(potentials.CHUNKS, os.cpu_count())

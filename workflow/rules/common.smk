# Helpers shared by all rule files (configuration checks, paths, the list of outputs).

import re
import sys

import jsonschema
import yaml
from snakemake.utils import validate

from spamcore import lattices
from spamcore.validation import CaptionEntries

SCHEMA = workflow.source_path("../../config/schema.yaml")
CONFIG_FILE = "config/config.yaml"
LATTICE_FIGURES = ["fig1_density", "fig2_einstein", "fig3_bulk_modulus"]


def config_error(error):
    """One-line message naming the config key of a jsonschema error and what is allowed."""
    key = ".".join(str(p) for p in error.absolute_path) or "(top level)"
    message = error.message
    if error.validator == "additionalProperties":
        allowed = list(error.schema.get("properties", {}))
        allowed += [
            f"names matching {p}" for p in error.schema.get("patternProperties", {})
        ]
        message += f"; allowed: {', '.join(allowed)}"
    return f"config error at '{key}': {message}"


def refuse(message):
    """Stop before any job runs, with a one-line message."""
    sys.exit(message)


def check_yaml(path):
    """Refuse a config file that is missing or not valid YAML, naming the line and column."""
    try:
        with open(path) as f:
            yaml.safe_load(f)
    except FileNotFoundError:
        refuse(f"config error at '{path}': no such file")
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(err, "problem", None) or str(err).splitlines()[0]
        refuse(f"config error at '{path}'{where}: not valid YAML ({problem})")


check_yaml(CONFIG_FILE)


configfile: CONFIG_FILE


def check_config(config):
    """Refuse a bad config before any job runs: schema errors, then relations between keys."""
    with open(SCHEMA) as f:
        schema = yaml.safe_load(f)
    errors = sorted(
        jsonschema.Draft202012Validator(schema).iter_errors(config),
        key=lambda e: list(e.absolute_path),
    )
    if errors:
        refuse(config_error(errors[0]))
    validate(config, SCHEMA)  # fills in the schema's defaults
    grid = config["lattice_sums"]["h"]
    if not grid["max"] > grid["min"]:
        refuse(
            "config error at 'lattice_sums.h': max must be greater than min, "
            f"got min={grid['min']}, max={grid['max']}"
        )
    for name, scene in config.get("scenes", {}).items():
        check_scene(f"scenes.{name}", scene)
    replicas = config["melting"]["replicas"]
    check_scene_names("melting.replicas.scenes", replicas["scenes"], config)
    for name in replicas["scenes"]:
        for cells in replicas["cells"]:
            check_box(
                "melting.replicas.cells", {**config["scenes"][name], "cells": cells}
            )
    check_speed_accuracy(config)
    check_free_surfaces(config.get("free_surfaces"))
    smap = config["stability_map"]
    if "md" in smap:
        for label, per_lattice in smap["cells"].items():
            for lat, cells in per_lattice.items():
                scene = {**smap["md"]["scene"], "lattice": lat, "cells": cells}
                check_box(f"stability_map.cells.{label}.{lat}", scene)


def check_scene(key, scene):
    """Relations between a scene's keys: the stride divides the run, the box exceeds 2h."""
    check_stride(key, scene)
    check_box(f"{key}.cells", scene)


def check_stride(key, run):
    """A run's stride (steps between saved frames) must divide its steps."""
    if run["steps"] % run["stride"]:
        refuse(
            f"config error at '{key}.stride': must divide steps ({run['steps']}), "
            f"got {run['stride']}"
        )


def check_scene_names(key, names, config):
    """Every name listed under key must be a scene of the config."""
    for name in names:
        if name not in config.get("scenes", {}):
            refuse(
                f"config error at '{key}': {name!r} is not a scene; "
                f"scenes are {list(config.get('scenes', {}))}"
            )


def check_divides(key, step, total, total_name):
    """step must divide total (to round-off)."""
    n = round(total / step)
    if n < 1 or abs(n * step - total) > 1e-9 * total:
        refuse(
            f"config error at '{key}': {step:g} must divide {total_name} = {total:g}"
        )


def check_speed_accuracy(config):
    """The dt sweep's scenes exist and its time grid fits; the stability scene starts from
    the stress-free lattice; the cost box exceeds 2h."""
    study = config.get("accuracy_vs_cost")
    if study:
        check_scene_names("accuracy_vs_cost.scenes", study["scenes"], config)
        frame = study["frame_time"]
        for dt in [*study["dts"], study["reference_dt"], 2 * study["reference_dt"]]:
            check_divides("accuracy_vs_cost.dts", dt, frame, "frame_time")
        check_divides(
            "accuracy_vs_cost.frame_time", frame, study["duration"], "duration"
        )
        check_divides("accuracy_vs_cost.horizon", frame, study["horizon"], "horizon")
        if study["horizon"] > study["duration"]:
            refuse(
                "config error at 'accuracy_vs_cost.horizon': must not exceed duration"
            )
    stab = config.get("timestep_stability")
    if stab:
        check_scene("timestep_stability.scene", stab["scene"])
        if stab["scene"].get("rho0") is not None:
            refuse(
                "config error at 'timestep_stability.scene.rho0': must be null (the "
                "Hessian estimate holds for the stress-free lattice)"
            )
    conv = config.get("lattice_sum_convergence")
    if conv:
        scene = {"lattice": conv["cost_lattice"], "cells": conv["cost_cells"]}
        check_box(
            "lattice_sum_convergence.cost_cells", {**scene, "h": max(conv["cost_h"])}
        )


def check_free_surfaces(study):
    """The drops' stride divides their run; every margin leaves a gap of at least 2h; the
    a_grad lists hold what the claims compare (0 for the drops, and a value > 0)."""
    if not study:
        return
    check_stride("free_surfaces.drops", study["drops"])
    for key, need_zero in (("surface_tension", False), ("drops", True)):
        values = study[key]["a_grad"]
        if not any(a > 0 for a in values) or (need_zero and 0 not in values):
            refuse(
                f"config error at 'free_surfaces.{key}.a_grad': must hold "
                + ("0 and " if need_zero else "")
                + f"a value > 0 (the claims compare them), got {values}"
            )
    for part in ("drops", "laplace"):
        if study[part]["margin"] < 2 * study[part]["h"]:
            refuse(
                f"config error at 'free_surfaces.{part}.margin': must be at least 2h = "
                f"{2 * study[part]['h']:g}, got {study[part]['margin']:g}"
            )


def check_box(key, scene):
    """The periodic box of `cells` must be at least 2h long in both directions."""
    lx, ly = lattices.lattice(scene["lattice"]).cell
    nx, ny = scene["cells"]
    if min(nx * lx, ny * ly) < 2 * scene["h"]:
        need = lattices.cells_for_range(scene["lattice"], scene["h"])
        refuse(
            f"config error at '{key}': {nx} x {ny} {scene['lattice']} cells make a "
            f"{nx * lx:.3g} x {ny * ly:.3g} box, shorter than 2h = {2 * scene['h']:g}; "
            f"use at least {need[0]} x {need[1]} cells"
        )


check_config(config)
SCENES = config.get("scenes", {})
REPLICAS = config["melting"]["replicas"]
MD_FIGURES = ["fig4_trajectories", "fig5_trajectories", "fig5_long_trajectories"]
FIG8_SCENES = [
    f"fig8_{lat}{suffix}"
    for lat in ("square", "triangular", "hexagonal")
    for suffix in ("", "_nocurv")
]
FIG8 = ["fig8_curvature_md"] if all(n in SCENES for n in FIG8_SCENES) else []
FIG9 = ["fig9_energy_conservation"] if "energy_conservation" in config else []
SPEED_ACCURACY = {  # figure: its dataset (made when its config section is present)
    f: d
    for f, d in [
        ("fig10_accuracy_vs_cost", "accuracy_vs_cost"),
        ("fig11_timestep_stability", "timestep_stability"),
        ("fig12_lattice_sum_convergence", "lattice_sum_convergence"),
    ]
    if d in config
}
SPEED_ACCURACY_REPORTS = [
    f for f in SPEED_ACCURACY if f != "fig12_lattice_sum_convergence"
]
FREE_SURFACES = (  # figure: its dataset (made when free_surfaces is configured)
    {"fig13_surface_tension": "surface_tension", "fig14_drops": "drops"}
    if "free_surfaces" in config
    else {}
)


def alternatives(names):
    """Regex matching exactly one of names (for wildcard_constraints)."""
    return "|".join(re.escape(n) for n in names) or "(?!)"


def melting_thresholds():
    """Every threshold at which melting times are reported, the criterion included."""
    melting = config["melting"]
    return sorted({*melting["report_thresholds"], melting["threshold"]})


def replica_scene(wildcards):
    """A scene's parameters with the replica's cells and seed."""
    nx, ny = (int(v) for v in wildcards.cells.split("x"))
    return {**SCENES[wildcards.scene], "cells": [nx, ny], "seed": int(wildcards.seed)}


def replica_paths():
    """Replica datasets of the melting-time table."""
    return expand(
        "results/data/md/replicas/{scene}/{cells}_seed{seed}.nc",
        scene=REPLICAS["scenes"],
        cells=[f"{nx}x{ny}" for nx, ny in REPLICAS["cells"]],
        seed=REPLICAS["seeds"],
    )


def scene_paths(names):
    return [f"results/data/md/{n}.nc" for n in names if n in SCENES]


def map_md_points():
    """MD datasets of the map: lattice x (potential, a_c) x cell, at stability_map.md.h."""
    if "md" not in config["stability_map"]:
        return []
    combos = [
        (p, a)
        for p in ["rho", "rho_grad", "rho_curv", "rho_grad_curv"]
        for a in (config["stability_map"]["md"]["a_curv"] if "curv" in p else [0.0])
    ]
    return [
        f"results/data/stability_md/{lat}/{p}_ac{a:g}_{cell}.nc"
        for lat in ["square", "triangular", "hexagonal"]
        for p, a in combos
        for cell in config["stability_map"]["cells"]
    ]


def core(*modules):
    """Source files of the spamcore modules behind a rule, with the output and provenance
    modules every rule writes through (editing one reruns it)."""
    return [
        workflow.source_path(f"../../spamcore/{m}.py")
        for m in dict.fromkeys([*modules, "io", "provenance"])
    ]


def caption_entries(report):
    """Param of a plot rule: the validation entries of results/reports/<report>.json (a
    pattern of the rule's wildcards), which its report caption lists."""
    return lambda w: CaptionEntries(f"results/reports/{report.format(**w)}.json")


def log_path(name):
    return f"logs/{name}.log"


def benchmark_path(name):
    return f"logs/benchmarks/{name}.tsv"


def all_outputs():
    """Every figure, dataset and report of the study."""
    return (
        expand(
            "results/figures/{figure}.{ext}",
            figure=LATTICE_FIGURES
            + ["fig6_phonons", "fig7_stability_map"]
            + FIG8
            + FIG9
            + list(SPEED_ACCURACY)
            + list(FREE_SURFACES),
            ext=["png", "pdf"],
        )
        + expand(
            "results/figures/{scene}_trajectories.{ext}",
            scene=SCENES,
            ext=["png", "pdf"],
        )
        + report_paths()
        + ["results/reports/validation.md"]
        + (["results/reports/melting_times.md"] if REPLICAS["scenes"] else [])
    )


def report_paths():
    """Every validation report (JSON) gathered into validation.md."""
    md = MD_FIGURES if REPLICAS["scenes"] else []
    energy = ["energy_conservation"] if SCENES else []
    smap = ["fig7_stability_map"] if "md" in config["stability_map"] else []
    figures = LATTICE_FIGURES + md + energy + ["fig6_phonons"] + smap + FIG8 + FIG9
    figures += SPEED_ACCURACY_REPORTS + list(FREE_SURFACES)
    return expand("results/reports/{figure}.json", figure=figures)

"""The study's configuration as typed objects, and every check of it.

`study(raw, schema)` takes the config as Snakemake loaded it (a dict from
`config/config.yaml`) and the JSON Schema of `config/schema.yaml`; it checks the config
against the schema (filling in its defaults), builds the frozen dataclasses below once, and
checks the relations between keys that a schema cannot express (a box at least 2h long, a
stride dividing the steps, …).  Every refusal is a `ConfigError` with one line naming the
key and what is allowed:

    config error at 'scenes.fig4.cells': 3 x 3 hexagonal cells make a 4.56 x 7.9 box, …

The names the schema allows for weight functions, lattices, integrators and potentials are
taken from the core's registries, so that a new registry entry is accepted at once.  Before
the schema, every value is checked for what JSON Schema lets through: keys that are not
strings, numbers that are not finite, integers beyond 64 bits; YAML files are read refusing
a key given twice, and integers refuse whole-number floats (31.0).  Names that become parts
of file names (scenes, cells) must match NAME whole.
"""

import copy
import dataclasses
import math
import re
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path

import jsonschema
import numpy as np
import yaml

from spamcore.core import integrators, kernels, lattices
from spamcore.core.dynamics import whole_steps
from spamcore.core.potentials import POTENTIALS, Coefficients


class ConfigError(ValueError):
    """A config the study refuses; the message is one line naming the key."""


def refusal(key, message):
    """The ConfigError of `key`."""
    return ConfigError(f"config error at '{key}': {message}")


@dataclass(frozen=True, kw_only=True)
class Grid:
    """An evenly spaced grid (of the range h, or of ρ0/ρ_s): `count` values from `min` to `max`."""

    min: float
    max: float
    count: int

    @property
    def values(self):
        return np.linspace(self.min, self.max, self.count)

    def holds(self, value, atol=1e-9):
        """Whether value is one of the grid's values (to atol), without making the grid."""
        if self.count == 1:
            return abs(value - self.min) <= atol
        step = (self.max - self.min) / (self.count - 1)
        k = round((value - self.min) / step)
        return 0 <= k < self.count and abs(self.min + k * step - value) <= atol


@dataclass(frozen=True, kw_only=True)
class Scene:
    """One MD run of a perturbed lattice: `cells` rectangular cells, weight function `kernel`
    of range h, Φ's `coefficients`, target density rho0 (None: the perfect lattice's site
    density, a stress-free start), `steps` steps of dt with `integrator`, a frame every
    `stride` steps, displacements of rms `displacement_rms` drawn with `seed`, and the pair
    list's Verlet `skin`."""

    lattice: str
    cells: tuple[int, int]
    kernel: str
    h: float
    mass: float
    coefficients: Coefficients
    rho0: float | None = None
    integrator: str
    dt: float
    steps: int
    stride: int
    seed: int
    displacement_rms: float
    skin: float

    @property
    def duration(self):
        """Simulated time steps × dt."""
        return self.steps * self.dt

    def with_(self, **changes):
        """This scene with some keys replaced."""
        return dataclasses.replace(self, **changes)


@dataclass(frozen=True, kw_only=True)
class LatticeSums:
    """Figs 1–3: the lattice-sum sweep kernel × lattice × h."""

    kernels: tuple[str, ...]
    lattices: tuple[str, ...]
    h: Grid
    mass: float


@dataclass(frozen=True, kw_only=True)
class Replicas:
    """The replica runs behind the melting-time table: scenes × cells × seeds."""

    scenes: tuple[str, ...]
    seeds: tuple[int, ...]
    cells: tuple[tuple[int, int], ...]


@dataclass(frozen=True, kw_only=True)
class Melting:
    """The melting criterion δb ≥ threshold b, the thresholds the tables report, and the
    scenes whose own runs stop once melted (their verdict is then decided)."""

    threshold: float
    report_thresholds: tuple[float, ...]
    replicas: Replicas
    stop_when_melted: tuple[str, ...] = ()

    @property
    def thresholds(self):
        """Every threshold at which melting times are reported, the criterion included."""
        return tuple(sorted({*self.report_thresholds, self.threshold}))

    @property
    def stop_threshold(self):
        """δb/b at which a run that stops once melted stops (a replica, a scene of
        stop_when_melted): the largest threshold, so every melting time is known."""
        return max(self.thresholds)

    def scene_stop(self, name):
        """δb/b at which the scene's own run stops, or None when it runs its full length."""
        return self.stop_threshold if name in self.stop_when_melted else None


Cells = dict[str, dict[str, tuple[int, int]]]  # {label: {lattice: (nx, ny)}}


@dataclass(frozen=True, kw_only=True)
class LatticeDynamics:
    """Section IV without simulation (fig6): zero modes, phonons and elastic constants."""

    kernel: str
    lattices: tuple[str, ...]
    h: Grid
    dispersion_h: float
    points_per_segment: int
    coefficients: Coefficients
    cells: Cells


@dataclass(frozen=True, kw_only=True)
class MapRun:
    """How the stability map's MD runs are integrated (everything else is the map's, the
    amplitude the sweep's)."""

    integrator: str
    dt: float
    steps: int
    stride: int
    skin: float


@dataclass(frozen=True, kw_only=True)
class PerturbedRun(MapRun):
    """An MD run from the perfect lattice displaced at random with rms `displacement_rms`."""

    displacement_rms: float


@dataclass(frozen=True, kw_only=True)
class MapMD:
    """The stability map's MD: at each point, a run of `run` for every amplitude (the rms of
    the initial random displacements) and seed, with the weight function `kernel` (one of
    the map's) at the range h (on the map's h grid); the verdict follows from how the bond
    change scales with the amplitude (`studies.stability.md_verdict`)."""

    kernel: str
    h: float
    seeds: tuple[int, ...]
    amplitudes: tuple[float, ...]
    a_curv: tuple[float, ...]
    run: MapRun


@dataclass(frozen=True, kw_only=True)
class StabilityMap:
    """fig7: theory verdicts over kernel × lattice × potential × a_curv × h × cell, MD at one
    kernel and h.  One model on both sides: the same coefficients (a_ρ, a_∇; a_c per row),
    mass, kernel and h."""

    kernels: tuple[str, ...]
    lattices: tuple[str, ...]
    coefficients: Coefficients
    mass: float
    a_curv: tuple[float, ...]
    h: Grid
    cells: Cells
    md: MapMD | None = None

    def theory(self):
        """The map without its MD part: what the theory verdicts depend on."""
        return dataclasses.replace(self, md=None)


@dataclass(frozen=True, kw_only=True)
class EnergyConservation:
    """fig9: the energy error of `scene` with each kernel, over dts."""

    kernels: tuple[str, ...]
    dts: tuple[float, ...]
    duration: float
    jump_duration: float
    scene: Scene


@dataclass(frozen=True, kw_only=True)
class TimestepStability:
    """fig11: the largest stable dt of each integrator by bisection on runs of `steps`."""

    integrators: tuple[str, ...]
    potentials: tuple[str, ...]
    kernels: tuple[str, ...]
    coefficients: Coefficients
    steps: int
    blowup: float
    rtol: float
    linear_rms: float
    scene: Scene


@dataclass(frozen=True, kw_only=True)
class AccuracyVsCost:
    """fig10: each integrator's energy and position error over a dt sweep of named scenes."""

    scenes: tuple[str, ...]
    integrators: tuple[str, ...]
    dts: tuple[float, ...]
    duration: float
    frame_time: float
    horizon: float
    reference_dt: float
    required_energy_error: float


@dataclass(frozen=True, kw_only=True)
class Convergence:
    """fig12: what h buys (lattice-sum errors) and costs (force evaluations)."""

    cost_h: tuple[float, ...]
    cost_lattice: str
    cost_cells: tuple[int, int]
    coefficients: Coefficients


@dataclass(frozen=True, kw_only=True)
class Slabs:
    """fig13: slabs relaxed over lattice × kernel × h × a_grad."""

    lattices: tuple[str, ...]
    kernels: tuple[str, ...]
    h: tuple[float, ...]
    a_grad: tuple[float, ...]
    thickness: float
    ftol: float
    starts: int
    displacement_rms: float


@dataclass(frozen=True, kw_only=True)
class Drops:
    """fig14: a square patch, relaxed, given random velocities and run with friction."""

    lattice: str
    cells: tuple[int, int]
    kernel: str
    h: float
    a_grad: tuple[float, ...]
    margin: float
    kinetic_energy: float
    friction: float
    dt: float
    steps: int
    stride: int
    seed: int


@dataclass(frozen=True, kw_only=True)
class Laplace:
    """fig14: relaxed discs of several radii (Laplace's law)."""

    lattice: str
    kernel: str
    h: float
    a_grad: float
    radii: tuple[float, ...]
    margin: float


@dataclass(frozen=True, kw_only=True)
class FreeSurfaces:
    """Figs 13–14: slabs, drops and Laplace discs."""

    surface_tension: Slabs
    drops: Drops
    laplace: Laplace


@dataclass(frozen=True, kw_only=True)
class LiquidCase:
    """One kernel, a_grad and temperature of the liquid study: the box that convergence is
    shown on, or the drops'."""

    kernel: str
    a_grad: float
    temperature: float


@dataclass(frozen=True, kw_only=True)
class LiquidConvergence(LiquidCase):
    """fig20: the slab of this case again at each of `thicknesses` (in h) and `widths`
    (cells)."""

    thicknesses: tuple[float, ...]
    widths: tuple[int, ...]


@dataclass(frozen=True, kw_only=True)
class LiquidDrops(LiquidCase):
    """fig20: thermostatted drops cut at `radii`, in a box `margin` × h wider; the pressure
    inside is read more than `core_depth` × h inside the equimolar radius."""

    radii: tuple[float, ...]
    margin: float
    core_depth: float


@dataclass(frozen=True, kw_only=True)
class LiquidSurface:
    """fig20: thermostatted triangular slabs over kernel × a_grad × temperature (the
    surface tension from the pressure tensor), its convergence, and drops (Laplace)."""

    kernels: tuple[str, ...]
    a_grad: tuple[float, ...]
    temperatures: tuple[float, ...]
    h: float
    width: int
    thickness: float
    gap: float
    tau: float
    dt: float
    equilibration: float
    production: float
    sample_time: float
    blocks: int
    seed: int
    profile_bin: float
    bond: float
    running_fraction: float
    convergence: LiquidConvergence
    drops: LiquidDrops


@dataclass(frozen=True, kw_only=True)
class KernelTransforms:
    """fig15: the weight functions' 2D Fourier transforms over kh, with each lattice's
    shortest reciprocal vectors marked at the range h."""

    kernels: tuple[str, ...]
    kh_max: float
    count: int
    h: float


@dataclass(frozen=True, kw_only=True)
class PressureStability:
    """fig16: lattice dynamics away from the stress-free density, kernel × lattice ×
    potential × h × ρ0/ρ_s, on a zone grid of zone_points² wavevectors."""

    kernels: tuple[str, ...]
    lattices: tuple[str, ...]
    potentials: tuple[str, ...]
    coefficients: Coefficients
    h: Grid
    rho0_ratio: Grid
    zone_points: int


@dataclass(frozen=True, kw_only=True)
class PairingMD:
    """fig17: MD of compressed lattices (Φ_ρ at ρ0 = ratio ρ_s), kernel × ratio × seed,
    beside the lattice dynamics of the same model (zone grid of zone_points²); and, at
    drop_a_grad (None: not run), fig14's drop for each kernel, at its h and at each of
    drop_h."""

    kernels: tuple[str, ...]
    lattice: str
    cells: tuple[int, int]
    h: float
    a_rho: float
    rho0_ratio: tuple[float, ...]
    seeds: tuple[int, ...]
    zone_points: int
    run: PerturbedRun
    drop_a_grad: float | None = None
    drop_h: tuple[float, ...] = ()


@dataclass(frozen=True, kw_only=True)
class Study:
    """The whole configuration; an optional section is None when the config leaves it out."""

    lattice_sums: LatticeSums
    scenes: dict[str, Scene] = field(default_factory=dict)
    melting: Melting
    lattice_dynamics: LatticeDynamics
    stability_map: StabilityMap
    energy_conservation: EnergyConservation | None = None
    timestep_stability: TimestepStability | None = None
    accuracy_vs_cost: AccuracyVsCost | None = None
    lattice_sum_convergence: Convergence | None = None
    free_surfaces: FreeSurfaces | None = None
    liquid_surface: LiquidSurface | None = None
    kernel_transforms: KernelTransforms | None = None
    pressure_stability: PressureStability | None = None
    pairing_md: PairingMD | None = None

    def replica(self, scene, cells, seed):
        """A replica run: the scene with other cells and another seed."""
        return self.scenes[scene].with_(cells=tuple(cells), seed=int(seed))


# --- reading and schema ------------------------------------------------------------------

NAME = re.compile(r"[A-Za-z0-9_-]{1,64}")  # a scene or cell label: it becomes a file name
INT64 = 2**63 - 1
MIN_PARTICLES = 2  # of an MD box: random displacements of zero sum and given rms
MAX_CELLS = 1e6  # a side of a periodic box, in cells: beyond it a "use at least" means nothing
MAX_STEPS = 1e12  # steps of a duration: beyond it, a dt that cannot be meant


# YAML 1.2's core schema (https://yaml.org/spec/1.2.2/#1032-tag-resolution), what a user
# means: 1e-3 is a float, yes/no/on/off and 2001-12-14 are strings.  Two YAML 1.1 readings
# that a user does not mean are refused rather than read either way.
YAML12 = {
    "tag:yaml.org,2002:null": r"~|null|Null|NULL|",
    "tag:yaml.org,2002:bool": r"true|True|TRUE|false|False|FALSE",
    "tag:yaml.org,2002:int": r"[-+]?(?:0|[1-9][0-9]*)|0o[0-7]+|0x[0-9a-fA-F]+",
    "tag:yaml.org,2002:float": (r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                                r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN)"),
}
YAML11_ONLY = {
    "tag:spamcore,leading-zero": (
        r"[-+]?0[0-9]+", "a number with a leading zero (YAML 1.1 reads 0301 as the octal "
                         "193): write it without the zero, or quote it"),
    "tag:spamcore,sexagesimal": (
        r"[-+]?[0-9]+(?::[0-5]?[0-9])+(?:\.[0-9]*)?",
        "a sexagesimal number (YAML 1.1 reads 11:06:40 as 40000): write the number, or "
        "quote it"),
}
MAX_VALUES = 100_000  # values of a document, its aliases expanded (the default has ~1300)
MAX_DEPTH = 32  # nesting of a document, its aliases expanded (the default's is 6)


class StrictLoader(yaml.SafeLoader):
    """Safe YAML 1.2 (YAML12) that refuses what YAML 1.1 would read otherwise (YAML11_ONLY),
    a key given twice in one mapping (YAML keeps the last one silently; keys merged in with
    `<<:` may still be overridden), nesting deeper than MAX_DEPTH and a document whose
    aliases expand to more than MAX_VALUES values or into themselves (`get_single_node`:
    checked on the node graph, before anything is built)."""

    yaml_implicit_resolvers = {}
    depth = 0

    def compose_node(self, parent, index):
        self.depth += 1
        try:
            if self.depth > MAX_DEPTH:
                raise yaml.composer.ComposerError(
                    None, None, f"nested deeper than {MAX_DEPTH} levels",
                    self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1

    def get_single_node(self):
        node = super().get_single_node()
        if node is not None:
            expanded_size(node)
        return node

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge" or not isinstance(key_node,
                                                                           yaml.ScalarNode):
                continue
            if key_node.value in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"the key {key_node.value!r} is given twice",
                    key_node.start_mark)
            seen.add(key_node.value)
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node):
        """Decimal, 0o octal or 0x hexadecimal (YAML 1.2; the sign and zeros YAML12 allows)."""
        return int(self.construct_scalar(node), 0)

    def construct_yaml_float(self, node):
        value = self.construct_scalar(node).lower().replace(".inf", "inf").replace(".nan", "nan")
        return float(value)

    def construct_yaml11_only(self, node):
        raise yaml.constructor.ConstructorError(
            None, None, f"{node.value!r} is {YAML11_ONLY[node.tag][1]}", node.start_mark)


for _tag, (_pattern, _) in YAML11_ONLY.items():
    StrictLoader.add_implicit_resolver(_tag, re.compile(f"(?:{_pattern})$"), None)
    StrictLoader.add_constructor(_tag, StrictLoader.construct_yaml11_only)
for _tag, _pattern in YAML12.items():
    StrictLoader.add_implicit_resolver(_tag, re.compile(f"(?:{_pattern})$"), None)
StrictLoader.add_implicit_resolver("tag:yaml.org,2002:merge", re.compile(r"<<$"), ["<"])
StrictLoader.add_constructor("tag:yaml.org,2002:int", StrictLoader.construct_yaml_int)
StrictLoader.add_constructor("tag:yaml.org,2002:float", StrictLoader.construct_yaml_float)


def expanded_size(root):
    """The number of values of a composed YAML document with its aliases expanded (an alias
    is the node it names, reached again); a ComposerError past MAX_VALUES or MAX_DEPTH, or
    for an alias inside the value it names.  Each node is counted once and reused (aliases
    only name earlier nodes), so the cost is the document's length, not its expansion."""
    sizes, depths, open_nodes = {}, {}, set()

    def visit(node):
        if id(node) in sizes:
            return
        if id(node) in open_nodes:
            raise yaml.composer.ComposerError(None, None, "an alias inside the value it names",
                                              node.start_mark)
        open_nodes.add(id(node))
        children = [] if isinstance(node, yaml.ScalarNode) else (
            [part for pair in node.value for part in pair]
            if isinstance(node, yaml.MappingNode) else list(node.value))
        for child in children:
            visit(child)
        open_nodes.discard(id(node))
        sizes[id(node)] = 1 + sum(sizes[id(c)] for c in children)
        depths[id(node)] = 1 + max((depths[id(c)] for c in children), default=0)
        if sizes[id(node)] > MAX_VALUES or depths[id(node)] > MAX_DEPTH:
            what = (f"more than {MAX_VALUES} values" if sizes[id(node)] > MAX_VALUES
                    else f"deeper than {MAX_DEPTH} levels")
            raise yaml.composer.ComposerError(None, None, f"its aliases expand to {what}",
                                              node.start_mark)

    visit(root)
    return sizes[id(root)]


def yaml_problem(source, err):
    """The ConfigError of a YAMLError, naming the file's line and column."""
    mark = getattr(err, "problem_mark", None)
    where = f" line {mark.line + 1}, column {mark.column + 1}" if mark else ""
    problem = getattr(err, "problem", None) or str(err).splitlines()[0]
    return ConfigError(f"config error at '{source}'{where}: not valid YAML ({problem})")


def read_yaml(path):
    """The YAML mapping at path (StrictLoader); a ConfigError for a file that is missing, a
    folder, unreadable or not UTF-8, invalid YAML (with its line and column), or a document
    that is not a mapping."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise refusal(path, "no such file") from None
    except IsADirectoryError:
        raise refusal(path, "is a folder, not a YAML file") from None
    except UnicodeDecodeError as err:
        raise refusal(path, f"is not UTF-8 text (byte {err.start})") from None
    except OSError as err:
        raise refusal(path, f"cannot be read ({err.strerror})") from None
    try:
        document = yaml.load(text, Loader=StrictLoader)  # noqa: S506
    except yaml.YAMLError as err:
        raise yaml_problem(path, err) from None
    if not isinstance(document, dict):
        what = "an empty file" if document is None else f"a {type(document).__name__}"
        raise refusal(path, f"must be a mapping of sections (key: value), got {what}")
    return document


def scalar(text):
    """A scalar as StrictLoader reads it unquoted ('0.5' is 0.5, 'lucy' stays a string)."""
    loader = StrictLoader("")
    try:
        tag = loader.resolve(yaml.ScalarNode, text, (True, False))
        return loader.construct_object(yaml.ScalarNode(tag, text))
    finally:
        loader.dispose()


def command_line(values):
    """Snakemake's `--config` values as a config: every section a mapping, its values read
    as YAML scalars.  Snakemake reads `--config 'melting={threshold: 0.5}'` with YAML's
    base schema, every value a string ('0.5'); this reads each as StrictLoader would in a
    file.  A section that is not a mapping is refused, saying how to write one."""
    def read(node, key):
        if isinstance(node, dict):
            return {k: read(v, f"{key}.{k}") for k, v in node.items()}
        if isinstance(node, list):
            return [read(v, f"{key}.{n}") for n, v in enumerate(node)]
        if not isinstance(node, str):
            return node
        try:
            return scalar(node)
        except yaml.YAMLError as err:
            raise refusal(key, f"(from --config) {getattr(err, 'problem', err)}") from None

    out = {}
    for section, value in values.items():
        if not isinstance(value, dict):
            raise refusal(section, f"--config gives {value!r}, not a mapping: write "
                                   f"--config '{section}={{key: value, ...}}' (quoted)")
        out[section] = read(value, section)
    return out


def overlaid(base, *overlays):
    """base with each overlay laid over it in turn, mappings merged key by key and anything
    else replaced, as Snakemake lays --configfile and --config over the config file."""
    out = copy.deepcopy(base)
    for overlay in overlays:
        for key, value in overlay.items():
            if isinstance(value, dict) and isinstance(out.get(key), dict):
                out[key] = overlaid(out[key], value)
            else:
                out[key] = copy.deepcopy(value)
    return out


def layered(config_file, overlay_files=(), command_line_values=None):
    """The raw config of a run: the config file (None: none, as with Snakemake's
    --replace-workflow-config), each --configfile overlay and the --config values laid over
    it, every file read with `read_yaml`."""
    return overlaid({} if config_file is None else read_yaml(config_file),
                    *map(read_yaml, overlay_files),
                    command_line(dict(command_line_values or {})))


def check_values(node, key=None):
    """Refuse what JSON Schema lets through or crashes on: a key that is not a string, a
    number that is not finite (.nan, .inf), an integer beyond 64 bits."""
    where = key or "(top level)"
    if isinstance(node, dict):
        for name, value in node.items():
            path = f"{key}.{name}" if key else str(name)
            if not isinstance(name, str):
                raise refusal(path, f"a key must be a name, got the {type(name).__name__} "
                                    f"{name!r} (quote it)")
            check_values(value, path)
    elif isinstance(node, list):
        for k, value in enumerate(node):
            check_values(value, f"{key}.{k}" if key else str(k))
    elif isinstance(node, float) and not math.isfinite(node):
        raise refusal(where, f"must be a finite number, got {node}")
    elif isinstance(node, int) and not isinstance(node, bool) and abs(node) > INT64:
        raise refusal(where, f"must fit in 64 bits (at most 2^63 - 1), got {node}")


def with_registries(schema):
    """The schema with the names of the core's registries as the allowed values of
    `$defs`: kernel, lattice, integrator (the NVE ones), stable_integrator (those of
    them with a stable interval), thermostat_integrator (those that sample a temperature)
    and potential."""
    schema = copy.deepcopy(schema)
    nve = [i for i in integrators.INTEGRATORS.values() if not i.thermostat]
    names = {"kernel": list(kernels.KERNELS), "lattice": list(lattices.LATTICES),
             "integrator": [i.name for i in nve],
             "stable_integrator": [i.name for i in nve if i.stability_boundary is not None],
             "thermostat_integrator": [i.name for i in integrators.INTEGRATORS.values()
                                       if i.thermostat],
             "potential": list(POTENTIALS)}
    for name, allowed in names.items():
        schema["$defs"][name] = {**schema["$defs"].get(name, {}), "type": "string",
                                 "enum": allowed}
    return schema


def _schema_message(error):
    """One line naming the config key of a jsonschema error and what is allowed."""
    key = ".".join(str(p) for p in error.absolute_path) or "(top level)"
    message = error.message
    if error.validator == "additionalProperties":
        allowed = list(error.schema.get("properties", {}))
        allowed += [f"names matching {p}" for p in error.schema.get("patternProperties", {})]
        message += f"; allowed: {', '.join(allowed)}"
    return refusal(key, message)


def _validator(filling_defaults=False):
    """Draft 2020-12 with integers that are ints only (not 31.0), and, if asked, the schema's
    defaults set on missing keys as it descends."""
    base = jsonschema.Draft202012Validator
    checker = base.TYPE_CHECKER.redefine(
        "integer", lambda _, value: isinstance(value, int) and not isinstance(value, bool))
    validators = {}
    if filling_defaults:
        properties = base.VALIDATORS["properties"]

        def set_defaults(validator, props, instance, schema):
            if isinstance(instance, dict):
                for name, sub in props.items():
                    if "default" in sub:
                        instance.setdefault(name, copy.deepcopy(sub["default"]))
            yield from properties(validator, props, instance, schema)

        validators["properties"] = set_defaults
    return jsonschema.validators.extend(base, validators, type_checker=checker)


def validated(raw, schema):
    """A copy of the config checked value by value and against the schema, with its
    defaults filled in; the first error (by key) is refused."""
    check_values(raw)
    schema = with_registries(schema)
    errors = sorted(_validator()(schema).iter_errors(raw),
                    key=lambda e: [str(p) for p in e.absolute_path])
    if errors:
        raise _schema_message(errors[0])
    filled = copy.deepcopy(raw)
    _validator(filling_defaults=True)(schema).validate(filled)
    return filled


# --- typed objects -------------------------------------------------------------------------


def build(kind, value):
    """The typed object of a validated config value: dataclasses from dicts (missing keys
    take the dataclass's default), tuples from lists, numbers as the annotation says."""
    if dataclasses.is_dataclass(kind):
        hints = typing.get_type_hints(kind)
        return kind(**{f.name: build(hints[f.name], value[f.name])
                       for f in dataclasses.fields(kind) if f.name in value})
    origin, args = typing.get_origin(kind), typing.get_args(kind)
    if origin in (typing.Union, types.UnionType):
        if value is None:
            return None
        return build(next(a for a in args if a is not type(None)), value)
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(build(args[0], v) for v in value)
        return tuple(build(a, v) for a, v in zip(args, value, strict=True))
    if origin is dict:
        return {k: build(args[1], v) for k, v in value.items()}
    return kind(value)


BOXED_SECTIONS = ("lattice_dynamics", "stability_map")  # {label: {lattice: cells}} per section


def with_boxes(config):
    """The validated config with every box of the sections' periodic `cells` given for each of
    the section's lattices, in the order of its `lattices`: a lattice the config leaves out of
    a label takes its registry entry's box of that label (`Lattice.boxes`); one whose entry
    has none is refused, naming the key."""
    config = copy.deepcopy(config)
    for section in BOXED_SECTIONS:
        part = config[section]
        for label, given in part["cells"].items():
            boxes = {}
            for lat in part["lattices"]:
                default = lattices.lattice(lat).boxes.get(label)
                if lat not in given and default is None:
                    raise refusal(f"{section}.cells.{label}.{lat}",
                                  f"no box for the {lat} lattice: give [nx, ny] (its registry "
                                  f"entry has boxes for {', '.join(lattices.lattice(lat).boxes)} "
                                  "only)")
                boxes[lat] = list(given.get(lat, default))
            part["cells"][label] = boxes
    return config


def study(raw, schema):
    """The Study of a config (a dict as loaded from YAML): checked value by value, against
    the schema, given its default boxes, built, and checked key against key.  Raises
    ConfigError."""
    typed = build(Study, with_boxes(validated(raw, schema)))
    check(typed)
    return typed


# --- relations between keys ----------------------------------------------------------------


def check_name(key, name):
    """A label that becomes part of a file name: NAME, matched whole (a trailing newline or
    a path separator is refused)."""
    if not NAME.fullmatch(name):
        raise refusal(key, f"{name!r} is not a name: 1-64 letters, digits, _ and - (it "
                           "becomes part of a file name)")


def check_box(key, lattice, cells, h):
    """The periodic box of `cells` must be at least 2h long in both directions."""
    lx, ly = lattices.lattice(lattice).cell
    nx, ny = cells
    if min(nx * lx, ny * ly) < 2 * h:
        if 2 * h > MAX_CELLS * min(lx, ly):
            raise refusal(key, f"h = {h:g} needs a box over {2 * h:.3g} long, more than "
                               f"{MAX_CELLS:g} cells a side: no run holds that")
        need = lattices.cells_for_range(lattice, h)
        raise refusal(key, f"{nx} x {ny} {lattice} cells make a {nx * lx:.3g} x {ny * ly:.3g} "
                           f"box, shorter than 2h = {2 * h:g}; use at least {need[0]} x "
                           f"{need[1]} cells")


def check_particles(key, lattice, cells):
    """An MD box holds at least MIN_PARTICLES particles (random displacements of zero sum and
    given rms need two; a thermostat's 2N − 2 degrees of freedom, one)."""
    n = len(lattices.lattice(lattice).basis) * cells[0] * cells[1]
    if n < MIN_PARTICLES:
        raise refusal(key, f"{cells[0]} x {cells[1]} {lattice} cells hold {n} particle, fewer "
                           f"than the {MIN_PARTICLES} a run needs")


def check_stride(key, steps, stride):
    """A run's stride (steps between saved frames) must divide its steps."""
    if steps % stride:
        raise refusal(f"{key}.stride", f"must divide steps ({steps}), got {stride}")


def check_scene(key, scene):
    """Relations between a scene's keys: the stride divides the run, the box exceeds 2h."""
    check_stride(key, scene.steps, scene.stride)
    check_box(f"{key}.cells", scene.lattice, scene.cells, scene.h)
    check_particles(f"{key}.cells", scene.lattice, scene.cells)


def check_scene_names(key, names, scenes):
    """Every name listed under key must be a scene of the config (which may have none: then
    both keys are named)."""
    if names and not scenes:
        raise refusal("scenes", f"the config has no scenes, but {key} names {list(names)}: "
                                f"give them under scenes, or set {key}: []")
    for name in names:
        if name not in scenes:
            raise refusal(key, f"{name!r} is not a scene; scenes are {list(scenes)}")


def check_divides(key, step, total, total_name):
    """step must divide total (to round-off): `dynamics.whole_steps`, refused by key; a step
    making more than MAX_STEPS steps of total is refused as such."""
    if total / step > MAX_STEPS:
        raise refusal(key, f"{step:g} makes {total / step:.3g} steps of {total_name} = "
                           f"{total:g}, more than {MAX_STEPS:.0e}: no run takes that long")
    try:
        whole_steps(total, step, total_name)
    except ValueError as err:
        raise refusal(key, str(err)) from None


def check_grid(key, grid):
    """A grid of several values runs upwards (max above min); a grid of one value has
    max = min."""
    if grid.count > 1 and not grid.max > grid.min:
        raise refusal(key, f"max must be greater than min, got min={grid.min}, max={grid.max}")
    if grid.count == 1 and grid.max != grid.min:
        raise refusal(key, f"a grid of one value needs max = min, got min={grid.min}, "
                           f"max={grid.max}")


def check_subset(key, values, allowed, allowed_key):
    """Every value under key is one of `allowed` (the values of allowed_key)."""
    extra = [v for v in values if v not in allowed]
    if extra:
        raise refusal(key, f"{extra} not in {allowed_key} {list(allowed)}")


def check_cells(key, cells):
    """Cell labels are names (they become coordinate values and file names)."""
    for label in cells:
        check_name(key, label)


def check_replicas(study):
    """The replicas' scenes exist, and each of their boxes exceeds 2h; so do the scenes
    that stop once melted."""
    replicas = study.melting.replicas
    check_scene_names("melting.replicas.scenes", replicas.scenes, study.scenes)
    check_scene_names("melting.stop_when_melted", study.melting.stop_when_melted,
                      study.scenes)
    for name in replicas.scenes:
        for cells in replicas.cells:
            check_box("melting.replicas.cells", study.scenes[name].lattice, cells,
                      study.scenes[name].h)
            check_particles("melting.replicas.cells", study.scenes[name].lattice, cells)


def check_accuracy_vs_cost(sweep, scenes):
    """The dt sweep's scenes exist and its time grid fits."""
    check_scene_names("accuracy_vs_cost.scenes", sweep.scenes, scenes)
    frame = sweep.frame_time
    steps = {**{f"dts.{k}": dt for k, dt in enumerate(sweep.dts)},
             "reference_dt": sweep.reference_dt}
    for key, dt in steps.items():
        check_divides(f"accuracy_vs_cost.{key}", dt, frame, "frame_time")
    check_divides("accuracy_vs_cost.reference_dt", 2 * sweep.reference_dt, frame,
                  "frame_time (the reference's check runs at twice reference_dt)")
    check_divides("accuracy_vs_cost.frame_time", frame, sweep.duration, "duration")
    check_divides("accuracy_vs_cost.horizon", frame, sweep.horizon, "horizon")
    if sweep.horizon > sweep.duration:
        raise refusal("accuracy_vs_cost.horizon", "must not exceed duration")


def check_energy_conservation(study):
    """The scene is valid, and every dt (and the scene's) divides both durations."""
    check_scene("energy_conservation.scene", study.scene)
    for k, dt in enumerate(study.dts):
        check_divides(f"energy_conservation.dts.{k}", dt, study.duration, "duration")
    for name in ("duration", "jump_duration"):
        check_divides("energy_conservation.scene.dt", study.scene.dt, getattr(study, name),
                      name)


def check_timestep_stability(search):
    """The bisection's scene is a valid scene that starts from the stress-free lattice."""
    check_scene("timestep_stability.scene", search.scene)
    if search.scene.rho0 is not None:
        raise refusal("timestep_stability.scene.rho0", "must be null (the Hessian estimate "
                                                       "holds for the stress-free lattice)")


def check_free_surfaces(surfaces):
    """The drops' stride divides their run; every margin leaves a gap of at least 2h; the
    a_grad lists hold what the claims compare (0 for the drops, and a value > 0)."""
    check_stride("free_surfaces.drops", surfaces.drops.steps, surfaces.drops.stride)
    for key, need_zero in (("surface_tension", False), ("drops", True)):
        values = list(getattr(surfaces, key).a_grad)
        if not any(a > 0 for a in values) or (need_zero and 0 not in values):
            raise refusal(f"free_surfaces.{key}.a_grad",
                          "must hold " + ("0 and " if need_zero else "")
                          + f"a value > 0 (the claims compare them), got {values}")
    for part in ("drops", "laplace"):
        run = getattr(surfaces, part)
        if run.margin < 2 * run.h:
            raise refusal(f"free_surfaces.{part}.margin",
                          f"must be at least 2h = {2 * run.h:g}, got {run.margin:g}")


def check_liquid_surface(liquid):
    """The cases are the sweep's model (kernel of its list, same h); the slab's box is 2h
    long and its gap at least 2h; the times are whole steps and give each block a sample;
    a_grad holds 0 and a value > 0 (the string claims compare them); the convergence runs
    go beyond the sweep's box."""
    for part in ("convergence", "drops"):
        check_subset(f"liquid_surface.{part}.kernel", [getattr(liquid, part).kernel],
                     liquid.kernels, "liquid_surface.kernels")
    cell = lattices.lattice("triangular").cell[0]
    widths = {"width": liquid.width, **{f"convergence.widths.{k}": w for k, w in
                                       enumerate(liquid.convergence.widths)}}
    for key, cells in widths.items():
        if cells * cell <= 2 * liquid.h:
            raise refusal(f"liquid_surface.{key}", f"must make the box longer than 2h = "
                                                   f"{2 * liquid.h:g}, got {cells} cells")
    conv = liquid.convergence
    if max(conv.thicknesses) <= liquid.thickness or max(conv.widths) <= liquid.width:
        raise refusal("liquid_surface.convergence", "needs a thickness and a width above the "
                                                    "sweep's (the convergence claim compares "
                                                    "the largest with it)")
    for key, gap in (("gap", liquid.gap), ("drops.margin", liquid.drops.margin)):
        if gap < 2:
            raise refusal(f"liquid_surface.{key}", f"must be at least 2 (in h: no particle "
                                                   f"sees the far surface), got {gap:g}")
    for key in ("equilibration", "production", "sample_time"):  # as `liquid.thermostatted`
        check_divides(f"liquid_surface.{key}", liquid.dt, getattr(liquid, key), key)
    if liquid.production / liquid.sample_time < 2 * liquid.blocks:
        raise refusal("liquid_surface.blocks", f"needs at least two samples per block: "
                                               f"{liquid.blocks} blocks of "
                                               f"{liquid.production / liquid.sample_time:g}")
    values = list(liquid.a_grad)
    if 0 not in values or not any(a > 0 for a in values):
        raise refusal("liquid_surface.a_grad", f"must hold 0 and a value > 0 (the claims "
                                               f"compare them), got {values}")


def check_stability_map(smap):
    """Cell labels are names; the a_c values have distinct labels; the MD side is the same
    model: its kernel one of the map's, its h on the map's grid, its a_c among the map's;
    every cell is a box at least 2h long, and the run's stride divides its steps."""
    check_grid("stability_map.h", smap.h)
    check_cells("stability_map.cells", smap.cells)
    labels = [f"{a:g}" for a in smap.a_curv]
    if len(set(labels)) < len(labels):
        raise refusal("stability_map.a_curv", f"values must differ at 6 digits (they label "
                                              f"rows and files), got {list(smap.a_curv)}")
    md = smap.md
    if md is None:
        return
    if list(md.amplitudes) != sorted(md.amplitudes):
        raise refusal("stability_map.md.amplitudes", f"must increase (the verdict reads them "
                                                     f"in order), got {list(md.amplitudes)}")
    check_subset("stability_map.md.kernel", [md.kernel], smap.kernels, "stability_map.kernels")
    check_subset("stability_map.md.a_curv", md.a_curv, smap.a_curv, "stability_map.a_curv")
    if not smap.h.holds(md.h):
        raise refusal("stability_map.md.h", f"must be a value of the h grid (the theory "
                                            f"verdicts' h), got {md.h:g}; the grid holds "
                                            f"{smap.h.count} values from {smap.h.min:g} to "
                                            f"{smap.h.max:g}")
    check_stride("stability_map.md.run", md.run.steps, md.run.stride)
    for label, per_lattice in smap.cells.items():
        for lat, cells in per_lattice.items():
            check_box(f"stability_map.cells.{label}.{lat}", lat, cells, md.h)
            check_particles(f"stability_map.cells.{label}.{lat}", lat, cells)


def coefficient_sets(node, key=""):
    """(key, Coefficients) of every potential a Study's sections set, found by walking it."""
    if isinstance(node, Coefficients):
        yield key, node
    elif dataclasses.is_dataclass(node):
        for f in dataclasses.fields(node):
            yield from coefficient_sets(getattr(node, f.name), f"{key}.{f.name}".lstrip("."))
    elif isinstance(node, dict):
        for name, value in node.items():
            yield from coefficient_sets(value, f"{key}.{name}")


def check_swept_terms(key, coefficients, labels, labels_key):
    """Every term that one of the potential labels a study sweeps switches on has a nonzero
    coefficient (else that label is another's potential under its name)."""
    for label in labels:
        on = Coefficients(1.0, 1.0, 1.0).switched(label)
        for term in (t for t in ("rho", "grad", "curv") if getattr(on, t)):
            if getattr(coefficients, term) == 0:
                raise refusal(f"{key}.{term}", f"is 0, but {labels_key} sweeps {label}, which "
                                               f"switches it on")


def check_potentials(study):
    """No potential with every term zero; no zero coefficient of a term a sweep switches on
    (the map's and lattice dynamics' sweep every label; a_c the map's own list)."""
    for key, coefficients in coefficient_sets(study):
        if not any(coefficients.array()):
            raise refusal(key, "every term is 0: the particles would not interact")
    every = "every potential label (the section's sweep)"
    check_swept_terms("lattice_dynamics.coefficients", study.lattice_dynamics.coefficients,
                      POTENTIALS, every)
    smap = study.stability_map
    check_swept_terms("stability_map.coefficients", Coefficients(
        smap.coefficients.rho, smap.coefficients.grad, 1.0), POTENTIALS, every)
    for key in ("timestep_stability", "pressure_stability"):
        section = getattr(study, key)
        if section is not None:
            check_swept_terms(f"{key}.coefficients", section.coefficients,
                              section.potentials, f"{key}.potentials")


def check(study):
    """Every relation between keys of a built Study; the first broken one is refused."""
    check_potentials(study)
    check_grid("lattice_sums.h", study.lattice_sums.h)
    for name, scene in study.scenes.items():
        check_name("scenes", name)
        check_scene(f"scenes.{name}", scene)
    check_replicas(study)
    check_grid("lattice_dynamics.h", study.lattice_dynamics.h)
    check_cells("lattice_dynamics.cells", study.lattice_dynamics.cells)
    if study.accuracy_vs_cost is not None:
        check_accuracy_vs_cost(study.accuracy_vs_cost, study.scenes)
    if study.energy_conservation is not None:
        check_energy_conservation(study.energy_conservation)
    if study.timestep_stability is not None:
        check_timestep_stability(study.timestep_stability)
    conv = study.lattice_sum_convergence
    if conv is not None:
        check_box("lattice_sum_convergence.cost_cells", conv.cost_lattice, conv.cost_cells,
                  max(conv.cost_h))
    if study.free_surfaces is not None:
        check_free_surfaces(study.free_surfaces)
    if study.liquid_surface is not None:
        check_liquid_surface(study.liquid_surface)
    check_stability_map(study.stability_map)
    pairing = study.pairing_md
    if pairing is not None:
        check_box("pairing_md.cells", pairing.lattice, pairing.cells, pairing.h)
        check_particles("pairing_md.cells", pairing.lattice, pairing.cells)
        check_stride("pairing_md.run", pairing.run.steps, pairing.run.stride)
        surfaces = study.free_surfaces
        if pairing.drop_h and surfaces is not None and surfaces.drops.margin < 2 * max(
                pairing.drop_h):
            raise refusal("pairing_md.drop_h", f"must be at most half the drops' margin "
                                               f"{surfaces.drops.margin:g}, got "
                                               f"{max(pairing.drop_h):g}")
    if study.pressure_stability is not None:
        check_grid("pressure_stability.h", study.pressure_stability.h)
        check_grid("pressure_stability.rho0_ratio", study.pressure_stability.rho0_ratio)

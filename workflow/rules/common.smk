# Helpers shared by all rule files (configuration checks, paths, the list of outputs).

import sys

import jsonschema
import yaml
from snakemake.utils import validate

SCHEMA = workflow.source_path("../../config/schema.yaml")
LATTICE_FIGURES = ["fig1_density", "fig2_einstein", "fig3_bulk_modulus"]


def config_error(error):
    """One-line message naming the config key of a jsonschema error and what is allowed."""
    key = ".".join(str(p) for p in error.absolute_path) or "(top level)"
    message = error.message
    if error.validator == "additionalProperties":
        message += f"; allowed keys: {', '.join(error.schema['properties'])}"
    return f"config error at '{key}': {message}"


def refuse(message):
    """Stop before any job runs, with a one-line message."""
    sys.exit(message)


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


check_config(config)


def core(*modules):
    """Source files of the spamcore modules behind a rule (editing one reruns it)."""
    return [workflow.source_path(f"../../spamcore/{m}.py") for m in modules]


def log_path(name):
    return f"logs/{name}.log"


def benchmark_path(name):
    return f"logs/benchmarks/{name}.tsv"


def all_outputs():
    """Every figure, dataset and report of the study."""
    return (
        expand(
            "results/figures/{figure}.{ext}", figure=LATTICE_FIGURES, ext=["png", "pdf"]
        )
        + expand("results/reports/{figure}.json", figure=LATTICE_FIGURES)
        + ["results/reports/validation.md"]
    )

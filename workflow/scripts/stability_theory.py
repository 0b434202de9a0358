"""Lattice-dynamics and elastic verdicts of the stability map (no simulation)."""

from script_support import h_grid, setup_logging

from spamcore import io, lattice_dynamics, provenance, stability


def main(output, smap, kernel, rule="stability_theory", log=None):
    logger = setup_logging(log)
    ds = stability.theory_map(["square", "triangular", "hexagonal"],
                              lattice_dynamics.POTENTIALS, smap["a_curv"], h_grid(smap),
                              smap["cells"],
                              kernel)
    ds.attrs.update(provenance.provenance({**smap, "kernel": kernel}, rule))
    for label, per_lattice in smap["cells"].items():
        for lat, (nx, ny) in per_lattice.items():
            ds.attrs[f"cells_{label}_{lat}"] = f"{nx}x{ny}"
    ds.attrs["kernel"] = kernel
    io.write_dataset(ds, output)
    logger.info("stability theory map -> %s", output)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake.output[0], snakemake.params.smap, snakemake.params.kernel,  # noqa: F821
         snakemake.rule, snakemake.log[0])  # noqa: F821

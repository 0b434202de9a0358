"""Draw one figure of the registry (PNG and PDF) from its datasets."""

from spamcore import jobs, sources

log = jobs.setup_logging(snakemake.log[0])
args = snakemake.params.args
data = jobs.load_data(args["data"], snakemake.input.data)
fig = sources.resolve(args["function"])(data, **args["settings"])
outputs = [snakemake.output.png, snakemake.output.pdf]
jobs.save_figure(fig, outputs, jobs.data_provenance(data, args["settings"]), snakemake.rule)
log.info("%s -> %s", args["function"], ", ".join(outputs))

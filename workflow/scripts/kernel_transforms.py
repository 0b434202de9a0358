"""fig15: the weight functions' 2D Fourier transforms over kh."""

from spamcore import jobs
from spamcore.theory import transforms

log = jobs.setup_logging(snakemake.log[0])
t = snakemake.params.args["transforms"]
ds = transforms.sweep(t.kernels, t.kh_max, t.count, t.h)
jobs.save_dataset(ds, snakemake.output[0], snakemake.params.args, snakemake.rule)
log.info("transforms of %s -> %s", ", ".join(t.kernels), snakemake.output[0])

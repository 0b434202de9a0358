"""fig18: the last run's jobs from their Snakemake benchmarks, and each rule's total."""

from spamcore import jobs
from spamcore.studies import timeline

log = jobs.setup_logging(snakemake.log[0])
args = snakemake.params.args
run = timeline.last_run(timeline.read_benchmarks(args["benchmarks"], args["threads"]))
ds = timeline.timeline(run, args["cores"])
jobs.save_dataset(ds, snakemake.output.data, args, snakemake.rule)
timeline.write_rule_totals(timeline.rule_totals(ds), snakemake.output.csv)
log.info("%d jobs, %.0f s wall, %.0f job-s -> %s, %s", ds.sizes["job"], ds.attrs["wall_time"],
         ds.attrs["job_time"], snakemake.output.data, snakemake.output.csv)

# Local defaults, picked up by every `snakemake` run in this folder.
cores: 2
printshellcmds: true
show-failed-logs: true
rerun-incomplete: true
keep-going: false

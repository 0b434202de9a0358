# Local defaults, picked up by every `snakemake` run in this folder.
cores: 2
printshellcmds: true
show-failed-logs: true
rerun-incomplete: true
keep-going: false
# Each rule lists its script and every spamcore module the script imports as inputs (see
# workflow/rules/common.smk), which Snakemake checks by modification time and checksum; its
# own `code` trigger would compare the scripts' modification times alone and rerun a whole
# re-cloned checkout, so it is left out.
rerun-triggers: [mtime, params, input, software-env]

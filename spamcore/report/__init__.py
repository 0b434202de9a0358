"""The report: the figure registry (`figures`), the plots by study (`plots`), their shared
style (`style`) and the validation tables (`tables`)."""

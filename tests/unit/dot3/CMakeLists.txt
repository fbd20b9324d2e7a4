# Units of reference/dot3 and analysis/dot3 (and of helpers under cases/dot3).

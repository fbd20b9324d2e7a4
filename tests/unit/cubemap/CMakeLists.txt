# Units of reference/cubemap and analysis/cubemap (and of helpers under cases/cubemap).

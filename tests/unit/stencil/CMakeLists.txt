# Units of reference/stencil and analysis/stencil (and of helpers under cases/stencil).

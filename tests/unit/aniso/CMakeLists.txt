# Units of reference/aniso and analysis/aniso (and of helpers under cases/aniso).

// Entry points that only aniso cases use. An entry point is listed once in all of
// functions*.inc: check functions.inc and the other features' files first.

// Entry points that only the aniso faults wrap or call (same form as entry_points.inc). An entry
// point is listed once across entry_points*.inc: check the others first.

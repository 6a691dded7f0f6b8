"""The nonlinear rigid-body model (12 states), its longitudinal view in wind axes, the one Trim type and the numerics they share."""

"""Small-perturbation models of one flight condition and their analysis: derivatives, state-space models, modes, approximations, responses, sweeps, control design, flying qualities."""

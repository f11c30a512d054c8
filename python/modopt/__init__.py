"""modopt: structure configurations for flying modular robots (Gabrich et al., IROS 2021).

n quadrotor modules docked on a planar grid, each mounted parallel (k_i = 0) or perpendicular
(k_i = 1). A configuration is given as a bit string ("0101..."), a list of 0/1, or a numpy int or
bool array, and character/element i is k_i. Units are SI; wrenches are (Fx, Fy, Fz, Mx, My, Mz) in
the structure frame S (N, N m).

    import modopt
    s = modopt.Structure(modopt.load_form("rect:2x5"))
    modopt.rank(s, "0101010101")["rank"]
    run = modopt.simulate(s, "1111100000", trajectory="lissajous")
    best = modopt.search(s, method="subgroup")["best_config"]

Bad input raises ValueError with the command line's message; other failures RuntimeError.
Outcomes (an infeasible wrench, a diverged flight) are statuses in the returned dicts.
"""
from ._modopt import Experiment, Form, Structure, allocate, load_form, rank, search, simulate, subgroups

__all__ = ["Experiment", "Form", "Structure", "allocate", "load_form", "rank", "search", "simulate", "subgroups"]

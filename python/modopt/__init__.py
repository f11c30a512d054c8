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
import os as _os

# OpenBLAS, the system BLAS under Ipopt's MUMPS on many machines, starts a thread pool when it
# loads unless OPENBLAS_NUM_THREADS is set; under a memory limit that pool hangs the interpreter at
# exit. modopt's parallelism is its own, so the variable is 1 while the extension loads (an
# explicit value is kept, and a BLAS that numpy loaded earlier keeps its own setting).
_blas_threads_unset = "OPENBLAS_NUM_THREADS" not in _os.environ
if _blas_threads_unset:
    _os.environ["OPENBLAS_NUM_THREADS"] = "1"
try:
    from ._modopt import (Experiment, Form, Structure, allocate, design, load_form, rank, search, simulate,
                          subgroups)
finally:
    if _blas_threads_unset:
        del _os.environ["OPENBLAS_NUM_THREADS"]

__all__ = ["Experiment", "Form", "Structure", "allocate", "design", "load_form", "rank", "search", "simulate", "subgroups"]

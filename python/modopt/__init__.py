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
    for row in modopt.search(s, method="exhaustive", rows="iterator", out="rows.csv"): ...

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
    from ._modopt import Experiment, Form, Structure, allocate, load_form, rank, simulate, subgroups
    from ._modopt import search as _search
finally:
    if _blas_threads_unset:
        del _os.environ["OPENBLAS_NUM_THREADS"]
from ._rows import iterate_rows as _iterate_rows


def search(structure, *, rows=True, **kwargs):
    if rows == "iterator":
        return _iterate_rows(_search, structure, **kwargs)
    return _search(structure, rows=rows, **kwargs)


search.__doc__ = _search.__doc__

_experiment_search = Experiment.search


def _search_experiment(self, *, rows=True, **kwargs):
    if rows == "iterator":
        return _iterate_rows(_experiment_search, self, **kwargs)
    return _experiment_search(self, rows=rows, **kwargs)


_search_experiment.__doc__ = _experiment_search.__doc__
Experiment.search = _search_experiment

__all__ = ["Experiment", "Form", "Structure", "allocate", "load_form", "rank", "search", "simulate", "subgroups"]

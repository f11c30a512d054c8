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
    from ._modopt import Experiment, Form, Structure, allocate, load_form, loads, rank, subgroups
    from ._modopt import design as _design
    from ._modopt import search as _search
    from ._modopt import simulate as _simulate
finally:
    if _blas_threads_unset:
        del _os.environ["OPENBLAS_NUM_THREADS"]
from ._rows import iterate_rows as _iterate_rows
from ._trajectory import SampledFile as _SampledFile
from ._trajectory import as_arrays as _as_arrays
from ._trajectory import tabulate

# A trajectory may also be a callable, given as (function, duration_s[, rate_hz]) and tabulated by
# modopt.tabulate; a search or a design takes arrays too, through a CSV file of the samples.
_CALLABLE_NOTE = """
A trajectory may also be (function, duration_s[, rate_hz]): function(t) returns (p, v, a) or
(p, v, a, yaw), tabulated once by modopt.tabulate before anything flies."""


def simulate(structure, config, trajectory="lissajous", **kwargs):
    return _simulate(structure, config, _as_arrays(trajectory), **kwargs)


def search(structure, *, trajectory=None, rows=True, **kwargs):
    if rows == "iterator":
        return _search_rows(_search, structure, trajectory, kwargs)
    with _SampledFile(trajectory) as path:
        return _search(structure, trajectory=path, rows=rows, **kwargs)


def _search_rows(run, structure, trajectory, kwargs):
    with _SampledFile(trajectory) as path:  # kept until the last row
        return (yield from _iterate_rows(run, structure, trajectory=path, **kwargs))


def design(modules, *, trajectory=None, **kwargs):
    with _SampledFile(trajectory) as path:
        return _design(modules, trajectory=path, **kwargs)


simulate.__doc__ = _simulate.__doc__ + _CALLABLE_NOTE
search.__doc__ = _search.__doc__ + _CALLABLE_NOTE + " Arrays as in simulate() are accepted too."
design.__doc__ = _design.__doc__ + _CALLABLE_NOTE + " Arrays as in simulate() are accepted too."

_experiment_search = Experiment.search


def _search_experiment(self, *, rows=True, **kwargs):
    if rows == "iterator":
        return _iterate_rows(_experiment_search, self, **kwargs)
    return _experiment_search(self, rows=rows, **kwargs)


_search_experiment.__doc__ = _experiment_search.__doc__
Experiment.search = _search_experiment

__all__ = ["Experiment", "Form", "Structure", "allocate", "design", "load_form", "loads", "rank", "search", "simulate", "subgroups", "tabulate"]

# The SVG drawing (the extension is loaded above, under the BLAS setting).
from ._modopt import draw  # noqa: E402

__all__ += ["draw"]


def __getattr__(name):
    """modopt.plot (matplotlib helpers) on first use, so that `import modopt` does not import matplotlib."""
    if name == "plot":
        import importlib

        return importlib.import_module(".plot", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

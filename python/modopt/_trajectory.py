"""Trajectories from Python: a callable tabulated into the sampled-trajectory arrays, and arrays
written as the CSV file that a search or design reads (its stamp holds a hash of the samples,
not the file's name, so a resumed search matches whatever the file is called)."""
import os
import tempfile

import numpy as np

from ._modopt import MAX_TRAJECTORY_SAMPLES


def tabulate(function, duration_s, rate_hz=1000.0):
    """The arrays {"t", "p", "v", "a"[, "yaw"]} of function(t) -> (p, v, a) or (p, v, a, yaw) at
    rate_hz from 0 to duration_s (both included). Sampling once, before the flight, keeps Python
    out of the simulation loop (no GIL held per step, a threaded search stays parallel); with p, v
    and a the samples are joined by quintic Hermite segments, whose error shrinks as h^6."""
    duration_s, rate_hz = float(duration_s), float(rate_hz)
    if not (np.isfinite(duration_s) and duration_s > 0):
        raise ValueError(f"duration_s must be a positive number of seconds, got {duration_s}")
    if not (np.isfinite(rate_hz) and rate_hz >= 200):
        raise ValueError(f"rate_hz must be at least 200 Hz (the default control rate), got {rate_hz}")
    samples = duration_s * rate_hz + 1
    if samples > MAX_TRAJECTORY_SAMPLES:  # refused before sampling, not by the reader after it
        raise ValueError(f"{duration_s:g} s at {rate_hz:g} Hz is {samples:.6g} samples; a sampled task takes at most "
                         f"{MAX_TRAJECTORY_SAMPLES} (lower rate_hz, at least 200, or shorten the task)")
    times = np.linspace(0.0, duration_s, int(round(duration_s * rate_hz)) + 1)
    samples = [function(float(t)) for t in times]
    width = {len(s) for s in samples}
    if width not in ({3}, {4}):
        raise ValueError("a trajectory callable returns (p, v, a) or (p, v, a, yaw) at every t")
    arrays = {"t": times}
    for i, key in enumerate(("p", "v", "a")):
        block = np.array([np.asarray(s[i], dtype=float) for s in samples])
        if block.shape != (len(times), 3):
            raise ValueError(f"the callable's {key} must be 3 numbers (got shape {block.shape[1:]} at t = 0)")
        arrays[key] = block
    if width == {4}:
        arrays["yaw"] = np.array([float(s[3]) for s in samples])
    return arrays


def as_arrays(trajectory):
    """A (callable, duration_s) or (callable, duration_s, rate_hz) tuple tabulated; anything else as given."""
    if isinstance(trajectory, tuple) and trajectory and callable(trajectory[0]):
        return tabulate(*trajectory)
    return trajectory


class SampledFile:
    """Arrays as a CSV file for the length of a `with` block (the file is its name inside it)."""

    def __init__(self, trajectory):
        self.arrays = as_arrays(trajectory)
        self.path = None

    def __enter__(self):
        if not isinstance(self.arrays, dict):
            return self.arrays
        d = {k: np.asarray(v, dtype=float) for k, v in self.arrays.items()}
        columns = [("t", ["t"]), ("p", ["x", "y", "z"]), ("v", ["vx", "vy", "vz"]), ("a", ["ax", "ay", "az"]),
                   ("yaw", ["yaw"])]
        unknown = set(d) - {key for key, _ in columns}
        if unknown:
            raise ValueError(f"trajectory: unknown key '{sorted(unknown)[0]}' (known: t, p, v, a, yaw)")
        blocks, header = [], []
        for key, names in columns:
            if key in d:
                blocks.append(d[key].reshape(len(d["t"]), -1) if key != "t" else d[key].reshape(-1, 1))
                header += names
        fd, self.path = tempfile.mkstemp(prefix="modopt-trajectory-", suffix=".csv")
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            out.write(",".join(header) + "\n")
            for row in np.hstack(blocks):
                out.write(",".join(repr(float(x)) for x in row) + "\n")  # repr: the same double back
        return self.path

    def __exit__(self, *exc):
        if self.path:
            os.unlink(self.path)

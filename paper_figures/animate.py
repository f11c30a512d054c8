"""Animation of one flight from `modopt simulate --out run.csv`: the structure's outline (its module
cells, from `modopt form --json`) moving along the flown path with its attitude, over the
reference path. Writes a GIF (Pillow) or an MP4 (ffmpeg), chosen by the output's extension.
With --config BITS the modules are coloured by k_i (the colours of modopt.plot) and the title names
the configuration; each module's mast is its thrust axis tilted by its roll (columns roll_i_rad),
across the direction modopt draw's arrow shows (along y of S for k_i = 0, along x for k_i = 1).

The columns are found by name in the CSV header. t_s, ref_x_m, ref_y_m, ref_z_m, x_m, y_m and z_m
are required. When the attitude quaternion qw, qx, qy, qz (S to world, scalar first) is there,
the outline turns with it; otherwise it is drawn level and the title says so. The effort is
effort_n_s or, in older files, effort_ns."""
import argparse
import json
import math
import os
import subprocess
import sys

import plotting
from matplotlib import animation
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

REQUIRED = ["t_s", "ref_x_m", "ref_y_m", "ref_z_m", "x_m", "y_m", "z_m"]
QUATERNION = ["qw", "qx", "qy", "qz"]
EFFORT = ["effort_n_s", "effort_ns"]  # new name first
COLOURS = {"0": "#1f77b4", "1": "#d95f02", None: "#9ecae1"}  # k_i = 0, 1, and no configuration given
DEFAULT_MODOPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "cli", "modopt")


def form_cells(modopt, form):
    """Module cells [col, row] of FORM as modopt reads it (files, pictures and specs alike)."""
    try:
        done = subprocess.run([modopt, "form", "--form", form, "--json"], capture_output=True, text=True)
    except OSError as e:
        sys.exit(f"cannot run {modopt}: {e.strerror} (build it, or pass --modopt PATH)")
    if done.returncode != 0:
        sys.exit(done.stderr.strip() or f"{modopt} form failed")
    return json.loads(done.stdout)["cells"]


def outline(cells, spacing):
    """One square per module in S (metres about the centre of mass, z = 0)."""
    cx = sum(c[0] for c in cells) / len(cells)
    cy = sum(c[1] for c in cells) / len(cells)
    h = spacing / 2
    squares = []
    for col, row in cells:
        x, y = spacing * (col - cx), spacing * (row - cy)
        squares.append([(x - h, y - h, 0), (x + h, y - h, 0), (x + h, y + h, 0), (x - h, y + h, 0)])
    return squares


def thrust_axis(k, roll):
    """Unit thrust direction of a module in S: M_i's z axis turned by the roll about M_i's x axis
    (thrust (0, -sin, cos) in M_i), with M_i's y axis along y of S for k = 0 and along -x for k = 1."""
    s, c = math.sin(roll), math.cos(roll)
    return (s, 0.0, c) if k == "1" else (0.0, -s, c)


def rotation(qw, qx, qy, qz):
    """Rotation matrix of a unit quaternion (normalised here: the CSV rounds it)."""
    n = math.sqrt(qw * qw + qx * qx + qy * qy + qz * qz) or 1.0
    w, x, y, z = qw / n, qx / n, qy / n, qz / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def place(points, r, p):
    return [tuple(sum(r[i][j] * q[j] for j in range(3)) + p[i] for i in range(3)) for q in points]


def frame_indices(count, frames):
    """At most FRAMES of COUNT row indices, spread evenly over the run, first and last included."""
    if frames >= count:
        return list(range(count))
    return [round(i * (count - 1) / (frames - 1)) for i in range(frames)]


def writer(out, fps):
    if out.endswith(".gif"):
        try:
            import PIL  # noqa: F401
        except ImportError:
            sys.exit("writing a GIF needs Pillow: install the Debian package python3-pil")
        return animation.PillowWriter(fps=fps)
    if out.endswith(".mp4"):
        if not animation.writers.is_available("ffmpeg"):
            sys.exit("writing an MP4 needs ffmpeg: install the Debian package ffmpeg, or write a .gif")
        return animation.FFMpegWriter(fps=fps)
    sys.exit(f"{out}: the output must end in .gif or .mp4")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("csv", help="time series written by modopt simulate --out")
    parser.add_argument("out", help="OUT.gif or OUT.mp4")
    parser.add_argument("--form", required=True, help="the form that flew: a file or a spec, as given to modopt")
    parser.add_argument("--config", help="the configuration that flew (bit string, character i = k_i): colours by k_i")
    parser.add_argument("--modopt", default=DEFAULT_MODOPT, help="the modopt executable (default: build/cli/modopt)")
    parser.add_argument("--spacing", type=float, default=0.115,
                        help="grid pitch in metres (default: the module parameters' 0.115)")
    parser.add_argument("--frames", type=int, default=120, help="frames, spread evenly over the run")
    parser.add_argument("--fps", type=int, default=20)
    parser.add_argument("--dpi", type=plotting.positive_int, default=80)
    args = parser.parse_args()
    if args.frames < 2 or args.fps < 1 or not args.spacing > 0:
        sys.exit("--frames must be at least 2, --fps at least 1 and --spacing positive")
    movie_writer = writer(plotting.output(args.out), args.fps)
    table = plotting.Table(args.csv).require(REQUIRED, min_rows=2)
    has_attitude = all(c in table.columns for c in QUATERNION)
    effort = next((c for c in EFFORT if c in table.columns), None)
    cells = form_cells(args.modopt, args.form)
    squares = outline(cells, args.spacing)
    if args.config is not None and (len(args.config) != len(cells) or set(args.config) - {"0", "1"}):
        sys.exit(f"--config must have {len(cells)} bits 0 or 1 (one per module of {args.form}), got '{args.config}'")
    bits = args.config or [None] * len(cells)
    roll_columns = [f"roll_{i}_rad" for i in range(len(cells))]
    has_roll = all(c in table.columns for c in roll_columns)

    rows = table.rows
    ref = [[plotting.number(r[f"ref_{a}_m"]) for r in rows] for a in "xyz"]
    flown = [[plotting.number(r[f"{a}_m"]) for r in rows] for a in "xyz"]
    reach = max(math.hypot(*q[:2]) for s in squares for q in s)
    fig = plotting.plt.figure(figsize=(6.4, 5.4))
    ax = fig.add_subplot(projection="3d")
    # Equal scales on the three axes, so that the structure keeps its shape as it turns.
    spans = []
    for axis, set_lim in zip(range(3), (ax.set_xlim, ax.set_ylim, ax.set_zlim)):
        low, high = min(ref[axis] + flown[axis]) - reach, max(ref[axis] + flown[axis]) + reach
        set_lim(low, high)
        spans.append(high - low)
    ax.set_box_aspect(spans)
    ax.plot(*ref, "--", color="k", lw=1, label="reference")
    ax.plot(*flown, color="#d62728", lw=0.8, alpha=0.3)
    trail, = ax.plot([], [], [], color="#d62728", lw=1.6, label="flown")
    body = Poly3DCollection([], facecolor=[COLOURS[b] for b in bits], edgecolor="#333333", linewidths=0.6, alpha=0.85)
    ax.add_collection3d(body)
    masts = [ax.plot([], [], [], color=COLOURS[b] if b else "#08519c", lw=1.4)[0] for b in bits] if has_roll else []
    heading, = ax.plot([], [], [], color="#6a3d9a", lw=2, label="x axis of S")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    if args.config:
        for b in sorted(set(bits)):
            ax.plot([], [], [], color=COLOURS[b], lw=6, label=f"k = {b} ({'parallel' if b == '0' else 'perpendicular'})")
    ax.legend(fontsize=8, loc="upper left")
    level = "" if has_attitude else "\nattitude not in the CSV: drawn level"
    if not has_roll:
        level += "\nroll not in the CSV: no masts"
    name = plotting.short(args.form) + (f", configuration {args.config}" if args.config else ", configuration not given")
    centres = [[sum(q[j] for q in s) / 4 for j in range(3)] for s in squares]

    def draw(index):
        row = rows[index]
        p = [plotting.number(row[f"{a}_m"]) for a in "xyz"]
        r = rotation(*(plotting.number(row[c]) for c in QUATERNION)) if has_attitude else rotation(1, 0, 0, 0)
        body.set_verts([place(s, r, p) for s in squares])
        heading.set_data_3d(*zip(*place([(0, 0, 0), (reach, 0, 0)], r, p)))
        trail.set_data_3d(*(f[:index + 1] for f in flown))
        for mast, centre, b, column in zip(masts, centres, bits, roll_columns):
            axis = thrust_axis(b or "0", plotting.number(row[column]))
            tip = [centre[j] + 0.8 * args.spacing * axis[j] for j in range(3)]
            mast.set_data_3d(*zip(*place([centre, tip], r, p)))
        text = f"{name}\nt = {plotting.number(row['t_s']):.2f} s"
        if effort:
            text += f", effort {plotting.number(row[effort]):.3g} N s"
        ax.set_title(text + level, fontsize=9)
        return (body, heading, trail, *masts)

    movie = animation.FuncAnimation(fig, draw, frames=frame_indices(len(rows), args.frames), blit=False)
    movie.save(args.out, writer=movie_writer, dpi=args.dpi)
    plotting.plt.close(fig)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    plotting.run(main)

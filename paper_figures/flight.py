"""Figs. 10-11: a structure flying the trajectory with its SubGroup configuration: reference and
actual position per axis, and the position and attitude errors. Given a `modopt simulate --out`
file instead (docs/simulate_output.md), its flight: position against the reference, the position
error, each module's rotor use and roll against their limits."""
import math

import plotting

# The first line of a `modopt simulate --out` file, read by plotting.Table as a stamp key.
SIMULATE_MAGIC = "modopt simulate time series v1"
COMMON = ["t_s", "ref_x_m", "ref_y_m", "ref_z_m", "x_m", "y_m", "z_m"]
STUDY = ["instance", "n", "trajectory", "method", "outcome", "rms_position_error_m", "max_attitude_error_deg",
         "attitude_error_deg"]


def draw(table):
    if SIMULATE_MAGIC in table.stamp:
        return draw_simulate(table)
    table.require(STUDY)
    rows = table.where(instance=table.rows[0]["instance"])
    t = plotting.numbers(rows, "t_s")
    fig, axes = plotting.subplots(2, 2, row_height_in=1.9)
    for ax, axis in zip((axes[0][0], axes[0][1], axes[1][0]), "xyz"):
        ax.plot(t, plotting.numbers(rows, f"ref_{axis}_m"), "--", color="k", lw=1, label=f"{axis}* reference")
        ax.plot(t, plotting.numbers(rows, f"{axis}_m"), color="#d62728", lw=1.4, label=f"{axis} flown")
        plotting.label(ax, "t [s]", f"{axis} [m]", legend=plotting.MIN_PT if axis == "x" else 0)
    ax = axes[1][1]
    error_cm = [100 * sum((plotting.number(r[f"{a}_m"]) - plotting.number(r[f"ref_{a}_m"])) ** 2 for a in "xyz") ** 0.5
                for r in rows]
    ax.plot(t, error_cm, color="#d62728", label="position error")
    plotting.label(ax, "t [s]", "position error [cm]", legend=0)
    twin = ax.twinx()
    twin.plot(t, plotting.numbers(rows, "attitude_error_deg"), color="#1f77b4", lw=1)
    twin.set_ylabel("attitude error [deg]", color="#1f77b4")
    ax.set_ylabel("position error [cm]", color="#d62728")
    r = rows[0]
    fig.suptitle(f"{plotting.short(r['instance'])} (n = {r['n']}) along {r['trajectory']}\n{r['method']}: {r['outcome']}, "
                 f"RMS position error {100 * float(r['rms_position_error_m']):.3g} cm,\n"
                 f"max attitude error {float(r['max_attitude_error_deg']):.3g}°")
    return fig


def module_parameter(table, name):
    """A value of the stamp's module line ("mass_kg=0.04 ... rotor_force_max_n=0.149 ...")."""
    for item in table.stamp.get("module", "").split():
        key, _, value = item.partition("=")
        if key == name:
            return float(value)
    raise SystemExit(f"{table.path}: the stamp's module line has no {name}")


def draw_simulate(table):
    rows, n = table.rows, int(table.stamp.get("modules", "0"))
    table.require([f"thrust_{i}_n" for i in range(n)] + [f"roll_{i}_rad" for i in range(n)])
    module_thrust_max = 4 * module_parameter(table, "rotor_force_max_n")
    roll_limit_deg = math.degrees(module_parameter(table, "roll_limit_rad"))
    t = plotting.numbers(rows, "t_s")
    fig, axes = plotting.subplots(4, 1, row_height_in=1.5, sharex=True)  # one column wide, legible there
    ax = axes[0][0]
    for axis, color in zip("xyz", ("#1f77b4", "#2ca02c", "#d62728")):
        ax.plot(t, plotting.numbers(rows, f"ref_{axis}_m"), "--", color="k", lw=0.8)
        ax.plot(t, plotting.numbers(rows, f"{axis}_m"), color=color, lw=1.2, label=axis)
    plotting.label(ax, "", "position [m]\n(dashed: reference)", legend=plotting.MIN_PT)
    ax = axes[1][0]
    ax.plot(t, [100 * sum((plotting.number(r[f"{a}_m"]) - plotting.number(r[f"ref_{a}_m"])) ** 2 for a in "xyz") ** 0.5
                for r in rows], color="#d62728")
    plotting.label(ax, "", "position error [cm]", legend=0)
    ax = axes[2][0]
    for i in range(n):
        ax.plot(t, [v / module_thrust_max for v in plotting.numbers(rows, f"thrust_{i}_n")], lw=0.9)
    ax.axhline(1.0, color="k", lw=0.8, ls=":")
    plotting.label(ax, "", "thrust / 4 f_max\n(each module)", legend=0)
    ax = axes[3][0]
    for i in range(n):
        ax.plot(t, [math.degrees(v) for v in plotting.numbers(rows, f"roll_{i}_rad")], lw=0.9)
    for limit in (roll_limit_deg, -roll_limit_deg):
        ax.axhline(limit, color="k", lw=0.8, ls=":")
    plotting.label(ax, "t [s]", "roll [deg]\n(dotted: limit)", legend=0)
    fig.suptitle(f"{table.stamp.get('config', '?')} on {plotting.short(table.stamp.get('form', '?'))[:28]}\n"
                 f"along {table.stamp.get('trajectory', '?')[:36]}", fontsize=plotting.MIN_PT)
    fig.tight_layout()
    return fig


if __name__ == "__main__":
    plotting.main(__doc__, COMMON, draw)

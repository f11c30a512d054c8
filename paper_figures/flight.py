"""Figs. 10-11: a structure flying the trajectory with its SubGroup configuration: reference and
actual position per axis, and the position and attitude errors."""
import plotting


def draw(table):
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


if __name__ == "__main__":
    plotting.main(__doc__, ["instance", "n", "trajectory", "method", "outcome", "rms_position_error_m",
                            "max_attitude_error_deg", "t_s", "ref_x_m", "ref_y_m", "ref_z_m", "x_m", "y_m", "z_m",
                            "attitude_error_deg"], draw)

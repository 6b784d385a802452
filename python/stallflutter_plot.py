#!/usr/bin/env python3
"""The figures of USAAVLABS TR 70-2 from stallflutter output folders (matplotlib, Agg).

Usage: /usr/bin/python3 python/stallflutter_plot.py DIR [--refdata REFDATA] [-o OUT] [--data] [--dpi N]
                                                      [--only PATTERNS] [-j JOBS] [-q]
       (normally through `stallflutter plot DIR`)

DIR is one of
  a run folder (summary.json, blade_history.csv, disc_*.csv): root moment, alpha at 0.75R,
      the self-excited oscillation (Figure 29), modal coordinates, disc maps of alpha and of the
      data region;
  a trim folder (trim.json, and the run files when it converged): the Newton iterations, and
      the run figures at the trimmed state;
  a study folder (study.csv, figure36.csv, one run folder per case): Figures 27-29 per blade,
      design comparisons (33-35), amplitudes against C_L/sigma (36), disc maps; cases of several
      inflow models (summary key inflow_model, or sub-folders that are studies) add the
      constant- vs variable-inflow figures (30, 37-40);
  a sweep folder (sweep.csv, one run folder per case): the metrics against one swept key, an
      onset map over two, or, for a list of cases, the cases side by side with their root
      pitching moments (the Figure 32 kind);
  a manoeuvre folder (manoeuvre_steps.csv, manoeuvre_revolutions.csv): rotor lift and 1/2
      peak-to-peak root pitching moment against revolution (Figures 61, 63, 64), the moment's
      time history and single revolutions against azimuth (Figures 62, 65, 66), and every blade's
      and the hub's loads from manoeuvre_history.csv and manoeuvre_hub_loads.csv;
  an airfoil folder (as scripts/reference_study.sh writes it: loops/, damping_map_*.csv,
      validation/): loops (Figures 9-13, 15-16), damping maps (14, 25), validation errors, and
      with --refdata the McAlister et al. (1982) loops against the models;
  a modes folder (`stallflutter modes DECK -o DIR --fan`): fan diagram and mode shapes;
  a folder of such folders (the main job's results/): each one into OUT/<name>/ (a folder of
      studies, such as results/studies, also gets the inflow comparisons).
PNGs go to OUT (default DIR/figures). Independent figures are drawn in a pool of JOBS processes
(default: the number of cores). --data writes beside each PNG a JSON file of the plotted series
({"axes": [{"title", "xlabel", "ylabel", "series": [{"label", "x", "y", "scale"}],
"meshes": [{"label", "values"}], "bars": [{"label", "heights"}]}]}), in the data's own units (a
series drawn as value x scale, e.g. C_BPM x 10^6, is written unscaled with its scale) so that
tests can check them against the CSV files.
"""
import argparse
import concurrent.futures
import csv
import fnmatch
import json
import math
import multiprocessing
import os
import re
import subprocess
import sys
import textwrap

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:  # pragma: no cover - depends on the installation
    sys.stderr.write(f"stallflutter plot: {e}; install Debian's python3-matplotlib and python3-numpy "
                     f"for {sys.executable}\n")
    sys.exit(3)

DPI = 90


class BadInput(SystemExit):
    """A folder the script cannot draw: its message on stderr and exit code 2 (bad input), as
    every stallflutter command exits for bad input."""

    def __init__(self, message):
        sys.stderr.write(message + "\n")
        super().__init__(2)

# Axis numbers as they are: the scale goes into the axis label (C_BPM x 10^6), never an offset.
matplotlib.rcParams.update({"axes.formatter.useoffset": False, "axes.formatter.limits": (-6, 7),
                            "legend.fontsize": 7, "legend.framealpha": 0.9})

THETA = "θ.75"        # collective pitch at 0.75R (the report's theta_.75)
PSI_LABEL = "blade azimuth ψ, deg"
CBPM = "$C_{BPM}$"    # blade root pitching moment coefficient
AERO_LABEL = {"uac": "unsteady aerodynamics (UAC)", "steady": "steady aerodynamics", "lb": "Leishman-Beddoes",
              "lb89": "Leishman-Beddoes (deep stall, LB89)", "oye": "Oye", "gormont": "Boeing-Vertol (Gormont)",
              "onera": "ONERA EDLin", "sgc": "Sheng-Galbraith-Coton (low Mach)"}
AERO_SHORT = {"uac": "unsteady (UAC)", "steady": "steady", "lb": "Leishman-Beddoes", "lb89": "L-B deep stall",
              "oye": "Oye", "gormont": "Gormont", "onera": "ONERA", "sgc": "SGC"}
AERO_STYLE = {"uac": "-", "steady": "--", "lb": ":", "lb89": "-.", "oye": (0, (5, 1)), "gormont": (0, (3, 1, 1, 1)),
              "onera": (0, (1, 1)), "sgc": (0, (5, 2, 1, 2))}
REGION_NAMES = ("unsteady", "steady", "reversed")
SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")
# Inflow models and study variants in words.
INFLOW_WORDS = {"constant": "constant inflow", "constant_inflow": "constant inflow", "uniform": "uniform momentum inflow",
                "momentum": "momentum inflow", "prescribed": "prescribed inflow",
                "prescribed_wake": "variable inflow (prescribed wake)",
                "variable_inflow": "variable inflow (prescribed wake)", "drees": "Drees inflow",
                "pitt_peters": "Pitt-Peters inflow"}
# Deck keys (sweep axes) in words.
KEY_WORDS = {"controls.theta75_deg": f"collective {THETA}, deg", "flight.mu": "advance ratio μ",
             "flight.alpha_s_deg": "shaft angle α_s, deg", "controls.A1s_deg": "lateral cyclic A1s, deg",
             "controls.B1s_deg": "longitudinal cyclic B1s, deg", "aero.M1": "scaling limit Mach number M1",
             "aero.M2": "scaling limit Mach number M2", "aero.model": "section model",
             "inflow.model": "inflow model", "inflow.iterations": "inflow iterations",
             "aero.drop_pg_negative_A": "Prandtl-Glauert factor dropped where A < 0",
             "rotor.control_stiffness": "control stiffness", "flight.tip_speed": "tip speed"}


def words(text):
    """An identifier as words: 'constant_inflow' -> 'constant inflow', 'theta_.75' -> 'θ.75'."""
    t = str(text)
    if t in INFLOW_WORDS:
        return INFLOW_WORDS[t]
    return t.replace("theta_.75", THETA).replace("_", " ")


def key_words(key):
    return KEY_WORDS.get(key, key.split(".")[-1].replace("_deg", ", deg").replace("_", " "))


def power_label(label, exponent):
    """'C_BPM' x 10^6 written into the label."""
    return label if exponent == 0 else f"{label} × 10{str(exponent).translate(SUPERSCRIPT)}"


def scale_of(values):
    """A power of ten (multiple of 3) that brings the largest |value| into [0.01, 10000): (factor, exponent)."""
    v = np.asarray([x for x in np.ravel(np.asarray(values, dtype=float)) if np.isfinite(x)])
    top = float(np.max(np.abs(v))) if v.size else 0.0
    if top == 0.0 or 1e-2 <= top < 1e4:
        return 1.0, 0
    e = -3 * math.floor(math.log10(top) / 3)
    return 10.0 ** e, e


def plot_scaled(ax, x, y, *args, scale=1.0, **kw):
    """ax.plot(x, y * scale) remembering the scale (--data writes the unscaled values)."""
    (ln,) = ax.plot(x, np.asarray(y, dtype=float) * scale, *args, **kw)
    ln.sf_scale = scale
    return ln


# ------------------------------------------------------------------------------------------
# Files

def read_table(path):
    """CSV (lines starting with '#' skipped) -> {column: numpy array}; text columns stay lists."""
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    # Fast path (a fifth of the figures' time went here): a rectangular table is parsed by
    # column, numpy converting each numeric column at once; anything else (ragged rows) takes
    # the DictReader path below. Both give the same arrays.
    # Fastest: an all-numeric rectangular table in one call of numpy's C parser (the output
    # channels of a manoeuvre are ~100 columns x 25 000 rows: 0.4 s against 3.5 s by column).
    if len(lines) >= 2:
        names = next(csv.reader(lines[:1]))
        if len(set(names)) == len(names):
            try:
                data = np.loadtxt(lines[1:], delimiter=",", ndmin=2, dtype=float, comments=None)
            except ValueError:
                data = None
            if data is not None and data.shape[1] == len(names):
                return {n: data[:, i].copy() for i, n in enumerate(names)}
    table = list(csv.reader(lines))
    if table and len(set(table[0])) == len(table[0]) and all(len(r) == len(table[0]) for r in table[1:]):
        if len(table) == 1:
            return {}
        out = {}
        for name, vals in zip(table[0], zip(*table[1:])):
            try:
                out[name] = np.array(vals, dtype=float)
            except ValueError:
                try:
                    out[name] = np.array([float(v) for v in vals])
                except ValueError:
                    out[name] = list(vals)
        return out
    rows = list(csv.DictReader(lines))
    out = {}
    for name in rows[0].keys() if rows else []:
        vals = [r[name] for r in rows]
        try:
            out[name] = np.array([float(v) for v in vals])
        except ValueError:
            out[name] = vals
    return out


_tables = {}


def cached_table(path):
    """read_table once per process (and once for the pool when the parent read it before the
    workers were forked); callers must not change the arrays in place."""
    if path not in _tables:
        _tables[path] = read_table(path)
    return _tables[path]


def read_units(path):
    """{column: unit} from a channel CSV's first line "# units: u1,u2,..." (the output-channel
    registry's units; {} when the file has none)."""
    with open(path) as f:
        first = f.readline()
        header = f.readline()
    if not first.startswith("# units:"):
        return {}
    units = [u.strip() for u in first[len("# units:"):].split(",")]
    names = [n.strip() for n in header.split(",")]
    return dict(zip(names, units))


def channel_label(name, units):
    """Axis label of a registry channel: its name and its unit from the CSV."""
    u = units.get(name, "")
    return f"{name} ({u})" if u and u != "-" else name


def read_json(path):
    with open(path) as f:
        return json.load(f)


def azimuth(psi):
    """Azimuth for plotting: the last step of a revolution, written as 0, becomes 360."""
    psi = np.asarray(psi, dtype=float).copy()
    if len(psi) > 1:
        psi[psi == 0.0] = 360.0
    return psi


def by_azimuth(h, *names):
    """(psi, column, ...) sorted by azimuth."""
    psi = azimuth(h["psi_deg"])
    order = np.argsort(psi, kind="stable")
    return (psi[order],) + tuple(np.asarray(h[n])[order] for n in names)


class Output:
    """Saves figures (and their data with --data); `written` lists the PNGs of this process."""

    def __init__(self, out_dir, data, quiet, dpi=DPI, only=None):
        self.dir, self.data, self.quiet, self.dpi, self.only, self.written = out_dir, data, quiet, dpi, only, []

    def wants(self, name):
        return not self.only or any(fnmatch.fnmatch(name, p) for p in self.only)

    def sub(self, name):
        return Output(os.path.join(self.dir, name), self.data, self.quiet, self.dpi, self.only)

    def save(self, fig, name, crop=False):
        if not self.wants(name):
            plt.close(fig)
            return
        os.makedirs(self.dir, exist_ok=True)
        if fig.get_layout_engine() is None:
            fig.tight_layout()
        path = os.path.join(self.dir, name + ".png")
        # zlib level 1: a tenth of the drawing time saved, files ~15% larger.
        fig.savefig(path, dpi=self.dpi, bbox_inches="tight" if crop else None, pil_kwargs={"compress_level": 1})
        if self.data:
            with open(os.path.join(self.dir, name + ".json"), "w") as f:
                json.dump(figure_data(fig), f)
        plt.close(fig)
        self.written.append(path)


def figure_data(fig):
    """The labelled lines and colour meshes of every axes of a figure, unscaled."""
    axes = []
    for ax in fig.axes:
        if ax.get_label() == "<colorbar>":
            continue
        series = []
        for ln in ax.get_lines():
            if ln.get_label().startswith("_"):
                continue
            scale = getattr(ln, "sf_scale", 1.0)
            series.append({"label": ln.get_label(), "x": np.asarray(ln.get_xdata(), float).tolist(),
                           "y": (np.asarray(ln.get_ydata(), float) / scale).tolist(), "scale": scale})
        meshes = [{"label": c.get_label(), "values": (np.asarray(c.get_array(), float)
                                                      / getattr(c, "sf_scale", 1.0)).tolist()}
                  for c in ax.collections if hasattr(c, "get_array") and c.get_array() is not None
                  and not c.get_label().startswith("_")]
        bars = [{"label": b.get_label(),
                 "heights": [float(r.get_width() if getattr(b, "orientation", None) == "horizontal" else r.get_height())
                             / getattr(b, "sf_scale", 1.0) for r in b]}
                for b in ax.containers]
        axes.append({"title": ax.get_title(), "xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel(),
                     "series": series, "meshes": meshes, "bars": bars})
    return {"title": fig._suptitle.get_text() if fig._suptitle else "", "axes": axes}


def new_figure(w, h, rows=1, cols=1, layout=None, **kw):
    """A figure laid out by tight_layout when saved (titles, labels and the legends beside the
    axes never overlap); layout="constrained" for figures with colour bars (twice the cost)."""
    return plt.subplots(rows, cols, figsize=(w, h), layout=layout, **kw)


def suptitle(fig, text, fontsize=10):
    """Figure title wrapped to the figure's width."""
    width = int(fig.get_figwidth() * 125 / fontsize)
    fig.suptitle("\n".join(textwrap.fill(line, width) for line in text.split("\n")), fontsize=fontsize)


def legend_right(ax, handles=None, labels=None, **kw):
    """A legend beside the axes, off the curves; long labels wrapped so that it stays narrow."""
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    elif labels is None:
        labels = [h.get_label() for h in handles]
    labels = [textwrap.fill(str(t), 32) for t in labels]
    return ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, **kw)


def legend_below(ax, ncol=3, **kw):
    return ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=ncol, borderaxespad=0.0, **kw)


def psi_axis(ax, label=True):
    ax.set_xlim(0, 360)
    ax.set_xticks(range(0, 361, 45))
    ax.set_xlabel(PSI_LABEL if label else "")
    ax.grid(alpha=0.3)


def theta_text(theta):
    return f"{THETA} = {theta:g}°"


# ------------------------------------------------------------------------------------------
# One run

def case_title(s):
    return (f"{s.get('case', '')}: {theta_text(s.get('theta75_deg', float('nan')))}, μ = {s.get('mu', 0):g}, "
            f"{AERO_LABEL.get(s.get('aero_model'), s.get('aero_model', ''))}")


def run_jobs(run_dir, title=None):
    """The figures of one run folder, as jobs."""
    s = read_json(os.path.join(run_dir, "summary.json"))
    title = title or case_title(s)
    jobs = [(["root_moment", "alpha75"], run_moment_alpha, (run_dir, s, title)),
            (["self_excited"], run_self_excited, (run_dir, title)),
            (["modal_coordinates"], run_modal, (run_dir, title))]
    if os.path.exists(os.path.join(run_dir, "disc_alpha_deg.csv")):
        jobs.append((["disc_alpha", "disc_region"], plot_disc, (run_dir, title, "")))
    for mode in s.get("torsion_aero_work_modes", []):
        if os.path.exists(os.path.join(run_dir, f"disc_work_{mode}_J_per_m_rad.csv")):
            jobs.append(([f"disc_work_{mode}"], plot_work_disc, (run_dir, s, title, mode)))
    return jobs


def plot_work_disc(out, run_dir, s, title, mode):
    """Energy map of stall flutter: where on the disc the air does work on a torsion mode."""
    psi, rR, w = disc_grid(run_dir, f"work_{mode}_J_per_m_rad")
    fig = plt.figure(figsize=(7, 6.2), layout="constrained")
    ax = fig.add_subplot(projection="polar")
    ax.grid(False)
    lim = float(np.max(np.abs(w))) or 1.0
    mesh = ax.pcolormesh(np.radians(psi), rR, w.T, shading="nearest", cmap="RdBu_r", vmin=-lim, vmax=lim)
    disc_axes(ax)
    mesh.set_label(f"work_{mode}")
    fig.colorbar(mesh, ax=ax, pad=0.08, shrink=0.8,
                 label="aerodynamic work on the mode, J per m of span per rad of azimuth\n(red: the blade takes energy from the air)")
    net = dict(zip(s.get("torsion_aero_work_modes", []), s.get("torsion_aero_work_J", [])))
    ax.set_title(f"{words(mode)}: net work per revolution {net.get(mode, float('nan')):.4g} J", fontsize=9, pad=18)
    suptitle(fig, title, fontsize=9)
    out.save(fig, f"disc_work_{mode}")


def run_history(run_dir):
    return read_table(os.path.join(run_dir, "blade_history.csv"))


def run_moment_alpha(out, run_dir, s, title):
    h = run_history(run_dir)
    fig, ax = new_figure(8, 4.4)
    psi, m, mfs = by_azimuth(h, "root_moment_Nm", "root_moment_fs_Nm")
    ax.plot(psi, m, label="deflection method (k_c × root twist)")
    ax.plot(psi, mfs, "--", label="force summation")
    ax.set_ylabel("blade root pitching moment, N m (nose up)")
    psi_axis(ax)
    legend_below(ax, ncol=2)
    ax.set_title(f"½ peak-to-peak {CBPM} = {s['cbpm_half_ptp'] * 1e6:.3g} × 10⁻⁶, self-excited part "
                 f"{s['self_excited_half_ptp'] * 1e6:.3g} × 10⁻⁶", fontsize=9)
    suptitle(fig, title + "\nroot pitching moment (TR 70-2 Figure 27)", fontsize=10)
    out.save(fig, "root_moment")

    fig, ax = new_figure(8, 4)
    psi, a = by_azimuth(h, "alpha75_deg")
    ax.plot(psi, a, label="α at 0.75R")
    ax.set_ylabel("angle of attack at 0.75R, deg")
    psi_axis(ax)
    suptitle(fig, title + "\nangle of attack at 0.75R (TR 70-2 Figure 28)", fontsize=10)
    out.save(fig, "alpha75")


def run_self_excited(out, run_dir, title):
    out.save(self_excited_figure(run_history(run_dir), title), "self_excited")


def run_modal(out, run_dir, title):
    h = run_history(run_dir)
    qs = [n for n in h if n.startswith("q_")]
    if not qs:
        return
    # Rigid flap and lag on their own rows: a rigid lag of metres at the tip (a soft lag damper)
    # would otherwise flatten the elastic coordinates to lines.
    fams = [("rigid", ("q_rigid_",), "rigid flap and lag, m at the tip"),
            ("flatwise", ("q_flatwise",), "flatwise, m (unit tip deflection)"),
            ("edgewise", ("q_edgewise",), "edgewise, m (unit tip deflection)"),
            ("torsion", ("q_torsion",), "torsion, rad (unit tip twist)")]
    fams = [f for f in fams if any(n.startswith(f[1]) for n in qs)]
    fig, axes = new_figure(8.5, 2.1 * len(fams) + 0.9, len(fams), 1, sharex=True, squeeze=False)
    for ax, (fam, prefixes, ylabel) in zip(axes[:, 0], fams):
        names = [n for n in qs if n.startswith(prefixes)]
        k, e = scale_of([h[n] for n in names])
        for n in names:
            psi, q = by_azimuth(h, n)
            plot_scaled(ax, psi, q, scale=k, label=n[2:])
        ax.set_ylabel(power_label(ylabel, e), fontsize=8)
        legend_right(ax)
        psi_axis(ax, label=False)
    axes[-1, 0].set_xlabel(PSI_LABEL)
    suptitle(fig, title + "\nmodal coordinates", fontsize=10)
    out.save(fig, "modal_coordinates")


def self_excited_figure(h, title):
    """Figure 29: alpha, A, B, C_m and elastic twist at 0.75R over the revolution."""
    rows = [("alpha75_deg", "α, deg"), ("A75", "A = c α̇ / 2U"), ("B75", "B = (c/2U)² α̈"),
            ("cm75", "$C_{m\\,c/4}$"), ("twist75_deg", "elastic twist, deg")]
    fig, axes = new_figure(8, 9, len(rows), 1, sharex=True)
    for ax, (col, ylabel) in zip(axes, rows):
        psi, y = by_azimuth(h, col)
        k, e = scale_of(y)
        plot_scaled(ax, psi, y, scale=k, label=col)
        ax.set_ylabel(power_label(ylabel, e), fontsize=8)
        psi_axis(ax, label=False)
    axes[-1].set_xlabel(PSI_LABEL)
    suptitle(fig, title + "\nthe self-excited oscillation at 0.75R (TR 70-2 Figure 29)", fontsize=10)
    return fig


def disc_grid(run_dir, name):
    t = read_table(os.path.join(run_dir, f"disc_{name}.csv"))
    cols = [c for c in t if c.startswith("r")]
    psi = azimuth(t["psi_deg"])
    order = np.argsort(psi, kind="stable")
    rR = np.array([float(c[1:]) for c in cols])
    vals = np.array([t[c] for c in cols]).T[order]  # [psi x station]
    return psi[order], rR, vals


def disc_axes(ax):
    """psi = 0 downstream (bottom), counter-clockwise: the advancing side on the right, flight upward.
    Called after the colour mesh (pcolormesh removes grids drawn before it)."""
    ax.set_theta_zero_location("S")
    ax.set_theta_direction(1)
    ax.set_rlim(0, 1)
    ax.set_xticks(np.radians(range(0, 360, 45)))
    ax.set_xticklabels([f"ψ = {d}°" if d == 0 else f"{d}°" for d in range(0, 360, 45)], fontsize=8)
    ax.set_rticks([0.25, 0.5, 0.75, 1.0])
    ax.set_yticklabels(["", "r/R = 0.5", "", "1.0"], fontsize=7)
    ax.set_rlabel_position(112.5)  # between the 90 and 135 deg spokes, on the advancing side
    for t in ax.get_yticklabels():
        t.set_bbox({"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 1})
    ax.grid(True, alpha=0.3, color="k", lw=0.5)
    # In the corners of the axes box, outside the disc: the flight direction (toward psi = 180
    # deg) and the two sides.
    ax.annotate("", xy=(-0.03, 1.0), xytext=(-0.03, 0.82), xycoords="axes fraction",
                arrowprops={"arrowstyle": "-|>", "lw": 1.5, "color": "k"})
    ax.text(-0.03, 0.80, "flight\ndirection", transform=ax.transAxes, ha="center", va="top", fontsize=8)
    ax.text(1.0, 0.0, "advancing\nside", transform=ax.transAxes, ha="right", va="bottom", fontsize=8, color="0.3")
    ax.text(0.0, 0.0, "retreating\nside", transform=ax.transAxes, ha="left", va="bottom", fontsize=8, color="0.3")


def plot_disc(out, run_dir, title, prefix):
    psi, rR, a = disc_grid(run_dir, "alpha_deg")
    fig = plt.figure(figsize=(7, 6.2), layout="constrained")
    ax = fig.add_subplot(projection="polar")
    ax.grid(False)
    mesh = ax.pcolormesh(np.radians(psi), rR, a.T, shading="nearest", cmap="viridis",
                         vmin=max(-10.0, float(a.min())), vmax=min(30.0, float(a.max())))
    disc_axes(ax)
    mesh.set_label("alpha_deg")
    fig.colorbar(mesh, ax=ax, pad=0.08, shrink=0.8, label="angle of attack, deg (colours clipped to -10..30)")
    ax.set_title("angle of attack over the disc", fontsize=9, pad=18)
    suptitle(fig, title, fontsize=9)
    out.save(fig, prefix + "disc_alpha")

    fig = plt.figure(figsize=(12, 6.2), layout="constrained")
    cmap = matplotlib.colors.ListedColormap(["tab:orange", "tab:blue", "tab:gray"])
    axes = []
    for i, (name, what) in enumerate((("region_cn", "$C_n$, $C_l$"), ("region_cm", "$C_m$"))):
        psi, rR, reg = disc_grid(run_dir, name)
        ax = fig.add_subplot(1, 2, i + 1, projection="polar")
        axes.append(ax)
        ax.grid(False)
        mesh = ax.pcolormesh(np.radians(psi), rR, reg.T, shading="nearest", cmap=cmap, vmin=-0.5, vmax=2.5)
        disc_axes(ax)
        mesh.set_label(name)
        share = [100.0 * np.mean(reg == k) for k in range(3)]
        ax.set_title(f"data region of {what}:\n" + ", ".join(f"{n} {p:.0f}%" for n, p in zip(REGION_NAMES, share)),
                     fontsize=9, pad=18)
    cb = fig.colorbar(mesh, ax=axes, ticks=[0, 1, 2], shrink=0.6)
    cb.ax.set_yticklabels(["unsteady\n(Tables I-II)", "steady +\nquasi-steady", "reversed\nflow"], fontsize=8)
    suptitle(fig, title + "\ndata region used (TR 70-2 Figure 31 regions)", fontsize=10)
    out.save(fig, prefix + "disc_region")


# ------------------------------------------------------------------------------------------
# Trim

def trim_jobs(root):
    t = read_json(os.path.join(root, "trim.json"))
    jobs = [(["trim_convergence"], plot_trim, (root, t))]
    if os.path.exists(os.path.join(root, "summary.json")) and os.path.exists(os.path.join(root, "blade_history.csv")):
        s = read_json(os.path.join(root, "summary.json"))
        jobs += run_jobs(root, case_title(s) + ", trimmed")
    return jobs


def plot_trim(out, root, t):
    hist = t.get("history", [])
    it = [h["iteration"] for h in hist]
    fig, axes = new_figure(11, 4.2, 1, 2)
    axes[0].semilogy(it, [max(h["max_scaled_residual"], 1e-12) for h in hist], "o-", label="max scaled residual")
    axes[0].axhline(1.0, color="k", lw=0.8, ls="--", label="tolerance")
    axes[0].set_xlabel("Newton iteration")
    axes[0].set_ylabel("largest |residual| / tolerance")
    axes[0].set_title("residual of the targets", fontsize=9)
    axes[0].legend()
    axes[0].grid(alpha=0.3, which="both")
    names = t.get("unknowns", [])
    for j, n in enumerate(names):
        axes[1].plot(it, [h["unknowns_deg"][j] for h in hist], "o-", label=f"{n}, deg")
    axes[1].set_xlabel("Newton iteration")
    axes[1].set_ylabel("unknown, deg")
    axes[1].set_title("controls and shaft angle", fontsize=9)
    legend_right(axes[1])
    axes[1].grid(alpha=0.3)
    for ax in axes:
        ax.xaxis.get_major_locator().set_params(integer=True)
    targets = ", ".join(f"{x['name'].replace('_over_sigma', '/σ')} = {x['achieved']:.4g} (target {x['target']:.4g})"
                        for x in t.get("targets", []))
    suptitle(fig, f"Trim: {t.get('message', '')}\n{targets}", fontsize=9)
    out.save(fig, "trim_convergence")


# ------------------------------------------------------------------------------------------
# A study

def load_study(study_dir, variant_name=None):
    """Cases of a study folder: dicts blade, aero, theta, variant, dir, summary."""
    t = read_table(os.path.join(study_dir, "study.csv"))
    amp = {}  # the Figure 36 table, when written, gives the amplitudes
    p36 = os.path.join(study_dir, "figure36.csv")
    if os.path.exists(p36):
        f = read_table(p36)
        for i in range(len(f["blade"])):
            amp[(f["blade"][i], f["aero"][i], float(f["theta75_deg"][i]))] = (
                float(f["CL_over_sigma"][i]), float(f["half_ptp_total_cbpm"][i]), float(f["half_ptp_self_excited_cbpm"][i]))
    cases = []
    for i, cid in enumerate(t.get("case", [])):
        if t["status"][i] != "ok":
            continue
        d = os.path.join(study_dir, cid)
        s = read_json(os.path.join(d, "summary.json"))
        model = s.get("inflow_model", s.get("inflow"))  # the inflow model, where the summary names it
        # A study's sub-folder name (constant/, prescribed_wake/ ...) names the variant; inside one
        # study folder the summary's inflow model tells the variants apart.
        variant = variant_name or (str(model) if model else "constant")
        cases.append({"id": cid, "blade": t["blade"][i], "aero": t["aero"][i], "theta": float(t["theta75_deg"][i]),
                      "variant": variant, "dir": d, "summary": s,
                      "CL_over_sigma": float(t["CL_over_sigma"][i]),
                      "total": float(t["cbpm_half_ptp"][i]), "self_excited": float(t["self_excited_half_ptp"][i])})
        key = (cases[-1]["blade"], cases[-1]["aero"], cases[-1]["theta"])
        if key in amp:
            cases[-1]["CL_over_sigma"], cases[-1]["total"], cases[-1]["self_excited"] = amp[key]
    return cases


_histories = {}


def history(case):
    if case["dir"] not in _histories:
        _histories[case["dir"]] = run_history(case["dir"])
    return _histories[case["dir"]]


def ordered(values, first=None):
    seen = []
    for v in values:
        if v not in seen:
            seen.append(v)
    if first in seen:
        seen.remove(first)
        seen.insert(0, first)
    return seen


def blade_name(case):
    return case["summary"].get("case") or case["blade"]


def variant_label(v):
    """A study variant in words: 'prescribed_wake' -> 'variable inflow (prescribed wake)'."""
    return words(v)


def moment_panels(out, groups, thetas, title, name):
    """One panel per collective: root pitching moment against psi for each (label, style, cases);
    one legend for the figure, above the panels."""
    fig, axes = new_figure(9.5, 2.5 * len(thetas) + 1.3, len(thetas), 1, sharex=True, squeeze=False)
    handles = {}
    for ax, th in zip(axes[:, 0], thetas):
        for label, style, cases in groups:
            for c in cases:
                if c["theta"] == th:
                    psi, m = by_azimuth(history(c), "root_moment_Nm")
                    (ln,) = ax.plot(psi, m, style, label=f"{label}, {theta_text(th)}")
                    handles.setdefault(label, ln)
        ax.set_ylabel("root pitching\nmoment, N m", fontsize=8)
        ax.set_title(theta_text(th), fontsize=9)
        psi_axis(ax, label=False)
    axes[-1, 0].set_xlabel(PSI_LABEL)
    legend_right(axes[0, 0], handles=list(handles.values()), labels=list(handles.keys()))
    suptitle(fig, title, fontsize=10)
    out.save(fig, name)


def study_jobs(cases, variant, tag):
    """The figures of one study variant (one inflow model), as jobs."""
    blades = ordered([c["blade"] for c in cases], "reference")
    thetas = sorted({c["theta"] for c in cases})
    inflow = variant_label(variant)
    jobs = []
    for b in blades:
        bc = [c for c in cases if c["blade"] == b]
        jobs.append(([f"fig27_root_moment_{b}{tag}", f"fig28_alpha75_{b}{tag}", f"fig29_self_excited_{b}{tag}"],
                     study_blade, (bc, b, thetas, inflow, tag)))
    if "reference" in blades:
        ref = [c for c in cases if c["blade"] == "reference" and c["aero"] == "uac"]
        for b in blades[1:]:
            des = [c for c in cases if c["blade"] == b and c["aero"] == "uac"]
            if ref and des:
                jobs.append(([f"fig33-35_design_{b}{tag}"], moment_panels,
                             ([(blade_name(des[0]), "-", des), (blade_name(ref[0]), "--", ref)], thetas,
                              f"{blade_name(des[0])} against the Reference Blade, unsteady aerodynamics, {inflow} "
                              "(TR 70-2 Figures 33-35)", f"fig33-35_design_{b}{tag}")))
    groups = [(f"{words(b)}, {AERO_SHORT.get(a, a)}", AERO_STYLE.get(a, "-"),
               [c for c in cases if c["blade"] == b and c["aero"] == a])
              for b in blades for a in ordered([c["aero"] for c in cases], "uac")]
    jobs.append(([f"fig36_amplitudes{tag}"], amplitude_figure,
                 (groups, f"Root pitching moment against rotor lift, {inflow} (TR 70-2 Figure 36)",
                  f"fig36_amplitudes{tag}")))
    b0 = [c for c in cases if c["blade"] == blades[0] and c["aero"] == "uac"] or [c for c in cases if c["blade"] == blades[0]]
    deep = max(b0, key=lambda c: c["theta"])
    prefix = f"{deep['id']}{tag}_"
    jobs.append(([prefix + "disc_alpha", prefix + "disc_region"], plot_disc,
                 (deep["dir"], case_title(deep["summary"]) + f", {inflow}", prefix)))
    return jobs


def study_blade(out, bc, b, thetas, inflow, tag):
    bname = blade_name(bc[0])
    aeros = ordered([c["aero"] for c in bc], "uac")
    mu = bc[0]["summary"].get("mu", 0)
    moment_panels(out, [(AERO_LABEL.get(a, a), AERO_STYLE.get(a, "-"), [c for c in bc if c["aero"] == a]) for a in aeros],
                  thetas, f"{bname}, μ = {mu:g}, {inflow}: root pitching moment (TR 70-2 Figure 27)",
                  f"fig27_root_moment_{b}{tag}")

    fig, axes = new_figure(5.2 * len(aeros) + 1.6, 4.2, 1, len(aeros), squeeze=False, sharey=True)
    for ax, a in zip(axes[0], aeros):
        for c in sorted((c for c in bc if c["aero"] == a), key=lambda c: c["theta"]):
            psi, al = by_azimuth(history(c), "alpha75_deg")
            ax.plot(psi, al, label=theta_text(c["theta"]))
        ax.set_title(AERO_LABEL.get(a, a), fontsize=9)
        psi_axis(ax)
    axes[0, 0].set_ylabel("angle of attack at 0.75R, deg")
    legend_right(axes[0, -1])
    suptitle(fig, f"{bname}, μ = {mu:g}, {inflow}: angle of attack at 0.75R (TR 70-2 Figure 28)", fontsize=10)
    out.save(fig, f"fig28_alpha75_{b}{tag}")

    uac = [c for c in bc if c["aero"] == "uac"] or bc
    deep = max(uac, key=lambda c: c["theta"])
    out.save(self_excited_figure(history(deep), case_title(deep["summary"]) + f", {inflow}"),
             f"fig29_self_excited_{b}{tag}")


def amplitude_figure(out, groups, title, name):
    """Figure 36/40: 1/2 PTP total and self-excited C_BPM (x 10^6) against C_L/sigma."""
    fig, axes = new_figure(12, 4.8, 1, 2)
    colors = {}
    for label, style, cases in groups:
        if not cases:
            continue
        cases = sorted(cases, key=lambda c: c["CL_over_sigma"])
        key = label.split(",")[0]
        color = colors.setdefault(key, f"C{len(colors)}")
        x = [c["CL_over_sigma"] for c in cases]
        plot_scaled(axes[0], x, [c["total"] for c in cases], style, scale=1e6, marker="o", color=color, label=label)
        plot_scaled(axes[1], x, [c["self_excited"] for c in cases], style, scale=1e6, marker="s", color=color,
                    label=label)
    for ax, what in zip(axes, (f"½ peak-to-peak {CBPM} × 10⁶, total",
                               f"½ peak-to-peak {CBPM} × 10⁶, self-excited (ψ = 180-360°)")):
        ax.set_xlabel("rotor lift coefficient / solidity, $C_L/σ$")
        ax.set_ylabel(what)
        ax.grid(alpha=0.3)
    legend_right(axes[1])
    suptitle(fig, title, fontsize=10)
    out.save(fig, name)


def variants_jobs(cases):
    """Constant against variable inflow (Figures 30, 37-40) when the cases hold several inflow models."""
    variants = ordered([c["variant"] for c in cases], "constant")
    if len(variants) < 2:
        return []
    styles = ["-", "--", ":", "-."]
    thetas = sorted({c["theta"] for c in cases})
    jobs = []
    blades = ordered([c["blade"] for c in cases], "reference")
    for b in blades:
        groups = [(variant_label(v), styles[i % 4], [c for c in cases if c["blade"] == b and c["aero"] == "uac"
                                                  and c["variant"] == v]) for i, v in enumerate(variants)]
        if sum(len(g[2]) for g in groups) == 0:
            continue
        name = blade_name(next(c for g in groups for c in g[2]))
        jobs.append(([f"fig30_inflow_{b}"], moment_panels,
                     (groups, thetas, f"{name}: constant against variable inflow, unsteady aerodynamics "
                      "(TR 70-2 Figures 30, 37-39)", f"fig30_inflow_{b}")))
    groups = [(f"{words(b)}, {variant_label(v)}", styles[i % 4], [c for c in cases if c["blade"] == b and c["aero"] == "uac"
                                                         and c["variant"] == v])
              for b in blades for i, v in enumerate(variants)]
    jobs.append((["fig40_amplitudes_inflow"], amplitude_figure,
                 (groups, "Root pitching moment against rotor lift: constant and variable inflow, unsteady "
                  "aerodynamics (TR 70-2 Figure 40)", "fig40_amplitudes_inflow")))
    return jobs


def plot_study_jobs(study_dir):
    cases = load_study(study_dir)
    if not cases:
        raise BadInput(f"stallflutter plot: no successful case in {study_dir}/study.csv")
    variants = ordered([c["variant"] for c in cases], "constant")
    jobs = []
    for v in variants:
        jobs += study_jobs([c for c in cases if c["variant"] == v], v, "" if len(variants) == 1 else f"_{v}")
    return jobs + variants_jobs(cases)


def studies_jobs(parent, subdirs):
    """Sub-folders that are studies (e.g. constant_inflow/ and variable_inflow/): each study, then the comparison."""
    cases, jobs = [], []
    for d in subdirs:
        cs = load_study(os.path.join(parent, d), variant_name=d)
        for v in ordered([c["variant"] for c in cs]):
            jobs += study_jobs([c for c in cs if c["variant"] == v], v, f"_{v}")
        cases += cs
    return jobs + variants_jobs(cases)


# ------------------------------------------------------------------------------------------
# A sweep

METRICS = [("cbpm_half_ptp", f"½ peak-to-peak {CBPM} × 10⁶", 1e6, "total"),
           ("self_excited_half_ptp", f"½ peak-to-peak {CBPM} × 10⁶", 1e6, "self-excited"),
           ("CL_over_sigma", "$C_L/σ$", 1.0, None),
           ("onset_psi_deg", "onset azimuth ψ, deg", 1.0, None),
           ("self_excited_freq_per_rev", "self-excited frequency, per rev", 1.0, None)]


def as_float(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def load_sweep(root):
    """sweep.csv as a list of row dicts (ok rows) and the swept keys, in column order."""
    with open(os.path.join(root, "sweep.csv"), newline="") as f:
        reader = csv.DictReader(f)
        cols = reader.fieldnames or []
        rows = [r for r in reader if r.get("status") == "ok"]
    keys = []
    for c in cols[cols.index("message") + 1:] if "message" in cols else []:
        if "." not in c:
            break
        keys.append(c)
    return rows, keys


def sweep_title(root, rows):
    base = rows[0].get("case", "") if rows else ""
    return f"Sweep {os.path.basename(os.path.normpath(root))}" + (f": {base}" if base else "")


def sweep_jobs(root):
    rows, keys = load_sweep(root)
    if not rows:
        raise BadInput(f"stallflutter plot: no successful case in {root}/sweep.csv")
    title = sweep_title(root, rows)
    numeric = [k for k in keys if all(r[k] != "" and not math.isnan(as_float(r[k])) for r in rows)]
    varying = [k for k in numeric if len({as_float(r[k]) for r in rows}) > 1]
    jobs = []
    if len(keys) == len(varying) and len(varying) in (1, 2):
        jobs.append((["sweep_metrics"], sweep_metrics, (rows, varying, title)))
        if len(varying) == 2:
            jobs.append((["sweep_onset_map"], sweep_map, (rows, varying, title)))
    else:
        jobs.append((["sweep_cases"], sweep_cases, (root, rows, keys, title)))
    grid = len(keys) == len(varying) and len(varying) in (1, 2)
    if len(rows) <= 10 and all(os.path.exists(os.path.join(root, r["case_id"], "blade_history.csv")) for r in rows):
        jobs.append((["sweep_root_moment"], sweep_moments, (root, rows, keys, title, grid)))
    return jobs


def sweep_metrics(out, rows, keys, title):
    """Each metric against the first swept key, one line per value of the second."""
    x_key = keys[0]
    groups = [(None, rows)]
    if len(keys) == 2:
        vals = sorted({as_float(r[keys[1]]) for r in rows})
        groups = [(v, [r for r in rows if as_float(r[keys[1]]) == v]) for v in vals]
    fig, axes = new_figure(12, 7.5, 2, 2, sharex=True)
    panels = [(axes[0, 0], METRICS[0:2]), (axes[0, 1], METRICS[2:3]), (axes[1, 0], METRICS[3:4]),
              (axes[1, 1], METRICS[4:5])]
    for ax, metrics in panels:
        for i, (v, rs) in enumerate(groups):
            rs = sorted(rs, key=lambda r: as_float(r[x_key]))
            x = [as_float(r[x_key]) for r in rs]
            for j, (col, ylabel, scale, what) in enumerate(metrics):
                lab = ", ".join(s for s in (what, None if v is None else f"{key_words(keys[1])} = {v:g}") if s)
                plot_scaled(ax, x, [as_float(r.get(col)) for r in rs], "-o" if j == 0 else "--s", scale=scale,
                            color=f"C{i}", ms=4, label=lab or col)
        ax.set_ylabel(metrics[0][1])
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel(key_words(x_key))
    if len(groups) > 1:
        axes[0, 0].set_title("total (solid) and self-excited part (dashed)", fontsize=9)
        handles = [ln for ln in axes[0, 1].get_lines()]
        legend_right(axes[0, 1], handles=handles, labels=[ln.get_label() for ln in handles])
    else:
        axes[0, 0].legend()
    suptitle(fig, title + f"\nrotor lift, root pitching moment and stall-flutter onset against {key_words(x_key)}")
    out.save(fig, "sweep_metrics")


def sweep_map(out, rows, keys, title):
    """Onset map: the self-excited 1/2 PTP C_BPM over the two swept keys, C_L/sigma as contours."""
    xs = sorted({as_float(r[keys[0]]) for r in rows})
    ys = sorted({as_float(r[keys[1]]) for r in rows})
    z = np.full((len(ys), len(xs)), np.nan)
    cl = np.full_like(z, np.nan)
    for r in rows:
        i, j = ys.index(as_float(r[keys[1]])), xs.index(as_float(r[keys[0]]))
        z[i, j] = as_float(r.get("self_excited_half_ptp"))
        cl[i, j] = as_float(r.get("CL_over_sigma"))
    fig, ax = new_figure(8, 5.6, layout="constrained")
    shading = "gouraud" if len(xs) > 1 and len(ys) > 1 and np.all(np.isfinite(z)) else "nearest"
    mesh = ax.pcolormesh(xs, ys, z * 1e6, shading=shading, cmap="magma_r")
    mesh.set_label("self_excited_half_ptp")
    mesh.sf_scale = 1e6
    ax.plot(*np.meshgrid(xs, ys), "k.", ms=3, label="_cases")
    if shading == "gouraud" and np.all(np.isfinite(cl)):
        import matplotlib.patheffects as pe  # noqa: E402 - only the onset map needs it
        halo = [pe.withStroke(linewidth=2.5, foreground="k")]
        cs = ax.contour(xs, ys, cl, colors="w", linewidths=1.0)
        for c in cs.collections:
            c.set_path_effects(halo)
        for t in ax.clabel(cs, fmt=lambda v: f"$C_L/σ$ = {v:.3g}", fontsize=7):
            t.set_path_effects(halo)
    fig.colorbar(mesh, ax=ax, label=f"½ peak-to-peak self-excited {CBPM} × 10⁶")
    ax.set_xlabel(key_words(keys[0]))
    ax.set_ylabel(key_words(keys[1]))
    suptitle(fig, title + "\nstall-flutter onset map: self-excited root pitching moment (white: rotor lift $C_L/σ$)")
    out.save(fig, "sweep_onset_map")


def sweep_cases(out, root, rows, keys, title):
    """A list of cases side by side: amplitudes and rotor lift per case (Figure 32 kind)."""
    ids = [r["case_id"] for r in rows]
    y = np.arange(len(ids))
    fig, axes = new_figure(12, 1.0 + 0.45 * len(ids) + 1.6, 1, 2, sharey=True)
    h = 0.38
    for k, (col, _, scale, what) in enumerate(METRICS[0:2]):
        b = axes[0].barh(y + (k - 0.5) * h, [as_float(r.get(col)) * scale for r in rows], h, label=what)
        b.sf_scale = scale
    axes[0].set_xlabel(f"½ peak-to-peak {CBPM} × 10⁶")
    axes[0].legend(loc="lower right")
    b = axes[1].barh(y, [as_float(r.get("CL_over_sigma")) for r in rows], 0.6, color="C2", label="CL_over_sigma")
    axes[1].set_xlabel("rotor lift coefficient / solidity, $C_L/σ$")
    axes[0].set_yticks(y)
    axes[0].set_yticklabels([words(i) for i in ids])
    axes[0].invert_yaxis()
    for ax in axes:
        ax.grid(alpha=0.3, axis="x")
    suptitle(fig, title + "\nthe cases side by side")
    out.save(fig, "sweep_cases")


def nearest_earlier(rows, keys):
    """For each case after the first, the earlier case that differs from it in the fewest swept
    keys (the first such): the pairs of the report's Figure 32 panels (M1/M2 against the
    baseline, 2 against 1 inflow iterations ...)."""
    pairs = []
    for i in range(1, len(rows)):
        diff = [sum(rows[i][k] != rows[j][k] for k in keys) for j in range(i)]
        pairs.append((i, int(np.argmin(diff))))
    return pairs


def sweep_moments(out, root, rows, keys, title, grid):
    """Root pitching moment against azimuth: every case together (a small grid), or for a list of
    cases one panel per case against its nearest earlier case (TR 70-2 Figure 32)."""
    hist = {r["case_id"]: run_history(os.path.join(root, r["case_id"])) for r in rows}
    if grid or len(rows) < 2:
        panels = [(None, list(range(len(rows))))]
    else:
        panels = [(f"{words(rows[i]['case_id'])} against {words(rows[j]['case_id'])}", [j, i])
                  for i, j in nearest_earlier(rows, keys)]
    fig, axes = new_figure(10, 2.6 * len(panels) + 1.4 if len(panels) > 1 else 5, len(panels), 1, sharex=True,
                           squeeze=False)
    styles = ["-", "--", "-.", ":"]
    for ax, (what, idx) in zip(axes[:, 0], panels):
        for n, i in enumerate(idx):
            psi, m = by_azimuth(hist[rows[i]["case_id"]], "cbpm")
            plot_scaled(ax, psi, m, styles[n % 4], scale=1e6, color=f"C{i}", label=words(rows[i]["case_id"]))
        ax.set_ylabel(f"{CBPM} × 10⁶")
        if what:
            ax.set_title(what, fontsize=9)
        psi_axis(ax, label=False)
        legend_right(ax)
    axes[-1, 0].set_xlabel(PSI_LABEL)
    suptitle(fig, title + "\nroot pitching moment" + ("" if grid else " (TR 70-2 Figure 32 kind)"))
    out.save(fig, "sweep_root_moment")


# ------------------------------------------------------------------------------------------
# A manoeuvre

def manoeuvre_jobs(root):
    s = read_json(os.path.join(root, "manoeuvre_summary.json")) if os.path.exists(
        os.path.join(root, "manoeuvre_summary.json")) else {}
    title = f"Manoeuvre {os.path.basename(os.path.normpath(root)).replace('_', ' ')}" + (
        f": {s['case']}" if s.get("case") else "")
    return [(["manoeuvre_lift_moment"], manoeuvre_lift_moment, (root, title)),
            (["manoeuvre_moment_history"], manoeuvre_history, (root, title)),
            (["manoeuvre_revolutions"], manoeuvre_revolutions, (root, s, title))] + (
        [(["manoeuvre_loads"], manoeuvre_loads, (root, title))]
        if os.path.exists(os.path.join(root, "manoeuvre_history.csv"))
        and os.path.exists(os.path.join(root, "manoeuvre_hub_loads.csv")) else [])


def manoeuvre_tables(root):
    steps = read_table(os.path.join(root, "manoeuvre_steps.csv"))
    revs = read_table(os.path.join(root, "manoeuvre_revolutions.csv"))
    return steps, revs


def elapsed_revolutions(steps, revs):
    """Time -> revolution number: revolution k spans k - 1/2 .. k + 1/2 (its value drawn at k)."""
    edges = np.append(revs["t_begin_s"], revs["t_end_s"][-1])
    return np.interp(steps["time_s"], edges, np.arange(len(edges))) + 0.5


def manoeuvre_lift_moment(out, root, title):
    """Figures 61, 63, 64: rotor lift and the 1/2 PTP root pitching moment, revolution by revolution."""
    steps, revs = manoeuvre_tables(root)
    n = revs["revolution"]
    x = elapsed_revolutions(steps, revs)
    fig, axes = new_figure(10, 8, 3, 1, sharex=True)
    axes[0].plot(n, revs["CL"], "-o", ms=3, label="C_L (revolution mean)")
    axes[0].plot(n, revs["CT"], "--", label="C_T (revolution mean)")
    axes[0].set_ylabel("rotor lift and thrust\ncoefficients")
    axes[0].set_title("rotor lift (TR 70-2 Figures 61, 63)", fontsize=9)
    legend_right(axes[0])
    for col, style, lab in (("cbpm_half_ptp_blade0", "-o", "blade 1"), ("cbpm_half_ptp_max", "--", "largest over the blades"),
                            ("self_excited_half_ptp_blade0", ":s", "blade 1, self-excited part")):
        plot_scaled(axes[1], n, revs[col], style, scale=1e6, ms=3, label=lab)
    axes[1].set_ylabel(f"½ peak-to-peak\n{CBPM} × 10⁶")
    axes[1].set_title("push-rod (root pitching) moment amplitude (TR 70-2 Figures 61, 64)", fontsize=9)
    legend_right(axes[1])
    ax = axes[2]
    ax.plot(x, steps["theta75_deg"], color="C3", lw=2.0, label=f"collective {THETA}, deg")
    ax.set_ylabel(f"collective {THETA}, deg", color="C3")
    ax2 = ax.twinx()
    ax2.plot(x, steps["load_factor"], "--", color="C4", label="load factor n")
    ax2.set_ylabel("load factor n, g", color="C4")
    ax.set_title("prescribed collective and load factor", fontsize=9)
    ax.set_xlabel("rotor revolution")
    ax2.set_xlabel("rotor revolution")  # (its x axis is hidden; --data readers see the label)
    for a in axes:
        a.grid(alpha=0.3)
        a.set_xlim(0.5, n[-1] + 0.5)
    suptitle(fig, title)
    out.save(fig, "manoeuvre_lift_moment")


def manoeuvre_history(out, root, title):
    """The root pitching moment of blade 1 step by step through the manoeuvre."""
    steps, revs = manoeuvre_tables(root)
    x = elapsed_revolutions(steps, revs)
    fig, ax = new_figure(12, 4.2)
    plot_scaled(ax, x, steps["cbpm_blade0"], scale=1e6, lw=0.8, label="blade 1")
    ax.set_ylabel(f"root pitching moment {CBPM} × 10⁶")
    ax.set_xlabel("rotor revolution")
    ax.set_xlim(0.5, revs["revolution"][-1] + 0.5)
    ax.grid(alpha=0.3)
    suptitle(fig, title + "\nroot pitching moment history of blade 1")
    out.save(fig, "manoeuvre_moment_history")


def manoeuvre_loads(out, root, title):
    """The loads of every blade and of the hub through the manoeuvre, from the output-channel
    registry's files (manoeuvre_history.csv, manoeuvre_hub_loads.csv): names and units from
    their units lines. The pitch-link load when the deck has a pitch horn, else the root moment."""
    hist_path = os.path.join(root, "manoeuvre_history.csv")
    hub_path = os.path.join(root, "manoeuvre_hub_loads.csv")
    hist, hub = read_table(hist_path), read_table(hub_path)
    units = {**read_units(hist_path), **read_units(hub_path)}
    _, revs = manoeuvre_tables(root)
    steps = {"time_s": hist["time_s"]}
    x = elapsed_revolutions(steps, revs)
    base = next((c for c in ("pitch_link_load_N", "pitch_link_load_lbf", "root_moment_Nm", "root_moment_ftlbf")
                 if c in hist), None)
    fig, axes = new_figure(12, 9, 3, 1, sharex=True)
    if base:
        blades = [base] + sorted((c for c in hist if c.startswith(base + "_b")), key=lambda c: int(c.rsplit("_b", 1)[1]))
        for k, c in enumerate(blades):
            axes[0].plot(x, hist[c], lw=0.6, label=f"blade {k + 1}")
        axes[0].set_ylabel(channel_label(base, units))
        axes[0].set_title("every blade" + (" (pitch-link load)" if "pitch_link" in base else " (root pitching moment)"),
                          fontsize=9)
        legend_right(axes[0])
    thrust = next((c for c in ("Fz_N", "Fz_lbf") if c in hub), None)
    if thrust:
        axes[1].plot(x, hub[thrust], lw=0.8, label=channel_label(thrust, units))  # the two files share their rows
        axes[1].set_ylabel(channel_label(thrust, units))
        axes[1].set_title("hub thrust (force summation, all blades, shaft axes)", fontsize=9)
        for c in [c for c in ("Mx_Nm", "My_Nm", "Mx_ftlbf", "My_ftlbf") if c in hub]:
            axes[2].plot(x, hub[c], lw=0.8, label=channel_label(c, units))
        axes[2].set_ylabel("hub moment")
        axes[2].set_title("hub roll (Mx) and pitch (My) moments", fontsize=9)
        legend_right(axes[2])
    axes[-1].set_xlabel("rotor revolution")
    for a in axes:
        a.grid(alpha=0.3)
        a.set_xlim(0.5, revs["revolution"][-1] + 0.5)
    suptitle(fig, title + "\nloads through the manoeuvre (output channels)")
    out.save(fig, "manoeuvre_loads")


def manoeuvre_revolutions(out, root, s, title):
    """Figures 62, 65, 66: the moment of blade 1 against azimuth in single revolutions: the first,
    the one of the largest amplitude, and the last."""
    steps, revs = manoeuvre_tables(root)
    n = [int(v) for v in revs["revolution"]]
    peak = int(s.get("peak_revolution") or n[int(np.argmax(revs["cbpm_half_ptp_max"]))])
    picks = ordered([n[0], peak, n[-1]])
    fig, axes = new_figure(8.5, 2.4 * len(picks) + 1.0, len(picks), 1, sharex=True, squeeze=False)
    for ax, k in zip(axes[:, 0], picks):
        i = n.index(k)
        sel = (steps["time_s"] > revs["t_begin_s"][i] - 1e-9) & (steps["time_s"] <= revs["t_end_s"][i] + 1e-9)
        psi = np.asarray(steps["psi_deg"])[sel]
        order = np.argsort(azimuth(psi), kind="stable")
        plot_scaled(ax, azimuth(psi)[order], np.asarray(steps["cbpm_blade0"])[sel][order], scale=1e6,
                    label=f"revolution {k}")
        what = ", ".join(w for w, r in (("first", n[0]), ("largest amplitude", peak), ("last", n[-1])) if k == r)
        ax.set_title(f"revolution {k} ({what}): ½ peak-to-peak {revs['cbpm_half_ptp_blade0'][i] * 1e6:.3g} × 10⁻⁶",
                     fontsize=9)
        ax.set_ylabel(f"{CBPM} × 10⁶")
        psi_axis(ax, label=False)
    axes[-1, 0].set_xlabel(PSI_LABEL + " (blade 1)")
    suptitle(fig, title + "\nroot pitching moment in single revolutions (TR 70-2 Figures 62, 65, 66)")
    out.save(fig, "manoeuvre_revolutions")


# ------------------------------------------------------------------------------------------
# Airfoil results

MEANS = ("0", "6", "9", "12", "15", "18", "21", "24")


def closed(v):
    return np.append(v, v[0])


def airfoil_jobs(root, refdata):
    jobs = []
    loops = os.path.join(root, "loops")
    if os.path.isdir(loops):
        ks = sorted({n.rsplit("_k", 1)[1][:-4] for n in os.listdir(loops) if n.endswith(".csv") and "_k" in n},
                    key=float)
        for k in ks:
            for coef in ("cm", "cn"):
                jobs.append(([f"loops_{coef}_k{k}"], plot_loops_k, (loops, k, coef)))
        jobs.append((["loops_cm_over_k"], plot_loops_over_k, (loops, ks)))
    for name in sorted(os.listdir(root)):
        if name.startswith("damping_map") and name.endswith(".csv"):
            jobs.append(([f"{name[:-4]}*"], plot_damping, (os.path.join(root, name),)))
    if os.path.exists(os.path.join(root, "validation", "frames.csv")):
        jobs += validation_jobs(root)
    jobs += mcalister_jobs(root, refdata)
    return jobs


def plot_loops_k(out, loops, k, coef):
    label, fig_no = {"cm": ("$C_{m\\,c/4}$", "9-10"), "cn": ("$C_n$", "15-16")}[coef]
    fig, axes = new_figure(13, 6.6, 2, 4)
    drawn = False
    for ax, am in zip(axes.flat, MEANS):
        for model, style, lab in (("uac", "-", "Tables I-II (UAC)"), ("theory", "--", "theory (Eqs. 44-45)")):
            p = os.path.join(loops, f"{model}_am{am}_k{k}.csv")
            if os.path.exists(p):
                t = read_table(p)
                ax.plot(closed(t["alpha_deg"]), closed(t[coef]), style, label=f"{lab}, alpha_M = {am} deg")
                drawn = True
        ax.set_title(f"mean angle $α_M$ = {am}°", fontsize=9)
        ax.set_xlabel("α, deg")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    if not drawn:
        plt.close(fig)
        return
    first = max(axes.flat, key=lambda a: len(a.get_lines()))
    legend_right(axes[0, -1] if axes.ndim == 2 else axes[-1], handles=first.get_lines()[:2],
                 labels=[ln.get_label().split(", alpha_M")[0] for ln in first.get_lines()[:2]])
    suptitle(fig, f"Reconstructed {label} loops, α = $α_M$ + 8° cos ωt, reduced frequency k = {k}, M = 0 "
                  f"(TR 70-2 Figures {fig_no})", fontsize=10)
    out.save(fig, f"loops_{coef}_k{k}")


def plot_loops_over_k(out, loops, ks):
    """Figures 11-13: one mean angle, the reduced frequencies together."""
    fig, axes = new_figure(14, 4.6, 1, 3)
    drawn = False
    for ax, am in zip(axes, ("15", "18", "21")):
        for k in ks:
            p = os.path.join(loops, f"uac_am{am}_k{k}.csv")
            if os.path.exists(p):
                t = read_table(p)
                ax.plot(closed(t["alpha_deg"]), closed(t["cm"]), label=f"alpha_M = {am} deg, k = {k}")
                drawn = True
        ax.set_title(f"mean angle $α_M$ = {am}°", fontsize=9)
        ax.set_xlabel("α, deg")
        ax.set_ylabel("$C_{m\\,c/4}$")
        ax.grid(alpha=0.3)
    if not drawn:
        plt.close(fig)
        return
    handles = axes[0].get_legend_handles_labels()[0]
    legend_right(axes[-1], handles=handles, labels=[f"k = {k}" for k in ks][:len(handles)], title="reduced frequency")
    suptitle(fig, "Reconstructed moment loops (Tables I-II) against reduced frequency, ᾱ = 8°, M = 0 "
                  "(TR 70-2 Figures 11-13)", fontsize=10)
    out.save(fig, "loops_cm_over_k")


def damping_title(name, M):
    """'damping_map_uac_M0.4.csv' -> 'UAC tables (Tables I-II), M = 0.4'."""
    stem = name[len("damping_map_"):-4] if name.startswith("damping_map_") else name[:-4]
    model = stem.split("_M")[0] or "uac"
    return {"uac": "UAC tables (Tables I-II)", "lb": "Leishman-Beddoes", "steady": "steady tables",
            "theory": "theory"}.get(model, model.replace("_", " ")) + f", M = {M:g}"


def plot_damping(out, path):
    name = os.path.basename(path)
    t = read_table(path)
    machs = sorted(set(t["mach"].tolist()))
    for M in machs:
        sel = t["mach"] == M
        means = sorted(set(t["alpha_mean_deg"][sel].tolist()))
        ks = sorted(set(t["k"][sel].tolist()))
        fig, axes = new_figure(13, 5, 1, 2, layout="constrained")
        grid = np.full((len(means), len(ks)), np.nan)
        for i, am in enumerate(means):
            s = sel & (t["alpha_mean_deg"] == am)
            axes[0].plot(t["k"][s], t["damping"][s], label=f"alpha_M = {am:g} deg")
            for kk, xi in zip(t["k"][s], t["damping"][s]):
                grid[i, ks.index(kk)] = xi
        axes[0].axhline(0.0, color="k", lw=0.8)
        axes[0].set_xlabel("reduced frequency k = cω/2U")
        axes[0].set_ylabel("damping parameter Ξ (positive = stable)")
        axes[0].set_title("damping against k (TR 70-2 Figure 14)", fontsize=9)
        handles = axes[0].get_legend_handles_labels()[0]
        axes[0].legend(handles, [f"$α_M$ = {am:g}°" for am in means], ncol=2, loc="upper left",
                       bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, title="mean angle")
        axes[0].grid(alpha=0.3)
        lim = np.nanmax(np.abs(grid))
        # Filled contours and the Xi = 0 line interpolate the computed points alike, so the line
        # runs exactly where the colours change sign; the dots are the computed points, coloured
        # by their own value.
        complete = len(ks) > 1 and len(means) > 1 and np.all(np.isfinite(grid))
        kk, mm = np.meshgrid(ks, means)
        norm = matplotlib.colors.Normalize(-lim, lim)
        if complete:
            axes[1].contourf(ks, means, grid, levels=np.linspace(-lim, lim, 22), cmap="RdBu", norm=norm)
            if np.nanmin(grid) < 0 < np.nanmax(grid):
                axes[1].contour(ks, means, grid, levels=[0.0], colors="k", linewidths=1.5)
        mesh = axes[1].scatter(kk.ravel(), mm.ravel(), c=grid.ravel(), cmap="RdBu", norm=norm, s=9 if complete else 40,
                               edgecolors="0.4", linewidths=0.3, zorder=3, clip_on=False)
        mesh.set_label("damping")
        fig.colorbar(mesh, ax=axes[1], label="Ξ (blue stable, red unstable; black line: Ξ = 0; dots: computed)")
        axes[1].set_xlabel("reduced frequency k = cω/2U")
        axes[1].set_ylabel("mean angle $α_M$, deg")
        axes[1].set_title("stability map (TR 70-2 Figure 25)", fontsize=9)
        suptitle(fig, f"Aerodynamic damping in pitch, ᾱ = {t['alpha_amp_deg'][0]:g}°, {damping_title(name, M)}",
                 fontsize=10)
        out.save(fig, f"{name[:-4]}" + ("" if len(machs) == 1 else f"_M{M:g}"))


def plot_validation(out, root):
    """Section-model validation figures of ROOT/validation (the output of `airfoil validate -o`)."""
    vdir = os.path.join(root, "validation")
    t = read_table(os.path.join(vdir, "frames.csv"))
    src = np.asarray(t["source"]) if "source" in t else np.array(["mcalister1982"] * len(t["model"]))
    # Bars per McAlister frame (the other sources are too many for one figure: see the bands).
    dyn = (np.asarray(t["quasi_static"]) == 0) & (src == "mcalister1982")
    models = sorted(set(np.asarray(t["model"])[dyn]))
    frames = sorted({int(float(f)) for f in np.asarray(t["frame"])[dyn]})
    fig, axes = new_figure(13, 6.5, 2, 1, sharex=True)
    width = 0.8 / max(1, len(models))
    names = {"uac": "UAC tables", "lb": "Leishman-Beddoes", "steady": "steady tables"}
    for i, m in enumerate(models):
        d = {int(float(f)): (cn, cm) for f, mm, cn, cm, q in zip(t["frame"], t["model"], t["rms_cn"], t["rms_cm"], dyn)
             if mm == m and q}
        xs = [j + i * width for j in range(len(frames))]
        axes[0].bar(xs, [d[f][0] for f in frames], width, label=m)
        axes[1].bar(xs, [d[f][1] for f in frames], width, label=m)
    axes[0].set_ylabel("RMS error of $C_n$")
    axes[1].set_ylabel("RMS error of $C_m$")
    axes[1].set_xticks(range(len(frames)))
    axes[1].set_xticklabels(frames, rotation=90, fontsize=6)
    axes[1].set_xlabel("McAlister et al. (1982) frame")
    handles = axes[0].get_legend_handles_labels()[0]
    legend_right(axes[0], handles=handles, labels=[names.get(m, m) for m in models])
    for ax in axes:
        ax.grid(alpha=0.3, axis="y")
    suptitle(fig, "Section models against the McAlister et al. (1982) NACA 0012 dynamic-stall frames "
                  "(RMS error per branch)", fontsize=10)
    out.save(fig, "validation_rms_by_frame")


def validation_jobs(root):
    """The validation figures as separate jobs (the error bars, the Mach bands, and the loop pages
    of each source), so that the pool draws them side by side. loops.csv is read here, once: the
    workers inherit the table (fork)."""
    vdir = os.path.join(root, "validation")
    jobs = [(["validation_rms_by_frame"], plot_validation, (root,)),
            (["validation_bands"], plot_validation_bands, (vdir,))]
    p = os.path.join(vdir, "loops.csv")
    if os.path.exists(p):
        for source in dict.fromkeys(cached_table(p)["source"]):
            jobs.append(([f"validation_loops_{source}_*"], plot_validation_loops, (vdir, source)))
    return jobs


BAND_ORDER = ("M < 0.15", "0.15 <= M < 0.25", "M >= 0.25")


def plot_validation_bands(out, vdir):
    """Mean RMS C_n and C_m per model and Mach band over every source (bands.json)."""
    p = os.path.join(vdir, "bands.json")
    if not os.path.exists(p):
        return
    rows = [r for r in read_json(p) if r["source"] == "all"]
    models = list(dict.fromkeys(r["model"] for r in rows))
    bands = [b for b in BAND_ORDER if any(r["band"] == b for r in rows)]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    width = 0.8 / max(1, len(models))
    for i, m in enumerate(models):
        d = {r["band"]: r for r in rows if r["model"] == m}
        xs = [j + i * width for j in range(len(bands))]
        axes[0].bar(xs, [d[b]["cn"] if b in d else np.nan for b in bands], width, label=m)
        axes[1].bar(xs, [d[b]["cm"] if b in d and d[b]["frames_cm"] else np.nan for b in bands], width, label=m)
        axes[2].bar(xs, [d[b]["xi_strong_agree"] / d[b]["xi_strong"] if b in d and d[b]["xi_strong"] else np.nan
                         for b in bands], width, label=m)
    for ax, ylabel in zip(axes, ("mean RMS error C_n", "mean RMS error C_m",
                                 "damping sign right where |Xi_exp| > 0.1 (fraction)")):
        ax.set_xticks([j + 0.4 - width / 2 for j in range(len(bands))])
        ax.set_xticklabels([f"{b}\n({next(r['frames'] for r in rows if r['band'] == b)} frames)" for b in bands],
                           fontsize=7)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.grid(alpha=0.3, axis="y")
    axes[0].legend(fontsize=7, ncol=2)
    suptitle(fig, "Section models against every measured NACA 0012 loop (McAlister 1982, Glasgow, other sets), "
                  "by Mach band", fontsize=10)
    out.save(fig, "validation_bands")


def validation_loop_frames(t, source, dynamic, count=8):
    """Dynamic frames of a source spread over the peak angle, the deep-stall end first."""
    seen = {}
    for s, f, m, a in zip(t["source"], t["frame"], t["model"], t["alpha_deg"]):
        if s == source and m == "exp" and (s, f) in dynamic:
            lo, hi = seen.get(f, (1e9, -1e9))
            seen[f] = (min(lo, a), max(hi, a))
    frames = sorted(seen, key=lambda f: (-seen[f][1], str(f)))
    if len(frames) <= count:
        return frames
    return [frames[round(i * (len(frames) - 1) / (count - 1))] for i in range(count)]


def plot_validation_loops(out, vdir, only_source=None):
    """Each model's loops against the data (loops.csv), four frames per page per source (or of
    only_source)."""
    p = os.path.join(vdir, "loops.csv")
    if not os.path.exists(p):
        return
    t = dict(cached_table(p))
    t["frame"] = [str(f).split(".")[0] if not isinstance(f, str) else f for f in t["frame"]]
    key = list(zip(t["source"], t["frame"], t["model"], t["branch"]))
    index = {}
    for i, k in enumerate(key):
        index.setdefault(k, []).append(i)
    models = list(dict.fromkeys(m for m in t["model"] if m != "exp"))
    dynamic = None
    fr = os.path.join(vdir, "frames.csv")
    if os.path.exists(fr):
        ft = read_table(fr)
        fsrc = ft["source"] if "source" in ft else ["mcalister1982"] * len(ft["model"])
        fid = [str(f).split(".")[0] if not isinstance(f, str) else f for f in ft["frame"]]
        dynamic = {(s, f) for s, f, q in zip(fsrc, fid, ft["quasi_static"]) if q == 0}
    else:
        dynamic = set(zip(t["source"], t["frame"]))
    for source in dict.fromkeys(t["source"]):
        if only_source is not None and source != only_source:
            continue
        frames = validation_loop_frames(t, source, dynamic)
        for page in range(0, len(frames), 4):
            name = f"validation_loops_{source}_{page // 4 + 1}"
            if not out.wants(name):
                continue
            sel = frames[page:page + 4]
            fig, axes = plt.subplots(2, len(sel), figsize=(3.8 * len(sel), 6.8), squeeze=False)
            for j, f in enumerate(sel):
                for i, coef in enumerate(("cn", "cm")):
                    ax = axes[i, j]
                    for m in ["exp"] + models:
                        up, dn = index.get((source, f, m, "up"), []), index.get((source, f, m, "down"), [])
                        x = np.concatenate([np.asarray(t["alpha_deg"])[up], np.asarray(t["alpha_deg"])[dn][::-1]])
                        y = np.concatenate([np.asarray(t[coef])[up], np.asarray(t[coef])[dn][::-1]])
                        if m == "exp":
                            ax.plot(x, y, "o", ms=2.5, color="k", label=f"measured {source} {f}")
                        else:
                            ax.plot(x, y, linestyle=AERO_STYLE.get(m, "-"), lw=1.1, label=m)
                    ax.set_xlabel("alpha, deg")
                    ax.set_ylabel("C_n" if coef == "cn" else "C_m c/4")
                    ax.grid(alpha=0.3)
                axes[0, j].set_title(f"{source} {f}", fontsize=8)
            axes[0, 0].legend(fontsize=6)
            suptitle(fig, f"Section-model loops against the measured loops ({source}); both branches on the "
                          "validation grid", fontsize=10)
            out.save(fig, name)


def cli_path():
    p = os.environ.get("STALLFLUTTER_CLI")
    if p and os.access(p, os.X_OK):
        return p
    here = os.path.dirname(os.path.abspath(__file__))
    for p in (os.path.join(here, "..", "stallflutter"), os.path.join(here, "..", "build", "stallflutter")):
        if os.access(p, os.X_OK):
            return p
    return None


def mcalister_frames(refdata, count=8):
    """Dynamic-stall frames spread over the peak angle and k: the deep-stall end of the database."""
    idx = read_table(os.path.join(refdata, "mcalister1982_naca0012", "index.csv"))
    rows = [dict(zip(idx, vals)) for vals in zip(*idx.values())]
    dyn = [r for r in rows if r["k_semichord"] >= 0.005 and r["alpha0_deg"] + r["alpha1_deg"] >= 15]
    dyn.sort(key=lambda r: (r["alpha0_deg"] + r["alpha1_deg"], r["k_semichord"]))
    if len(dyn) <= count:
        return dyn
    return [dyn[round(i * (len(dyn) - 1) / (count - 1))] for i in range(count)]


def model_loop(cli, model, r, cache, c81):
    frame = str(r["frame"]).split(".")[0]
    path = os.path.join(cache, f"frame_{frame}_{model}.csv")
    if not os.path.exists(path):
        args = [cli, "airfoil", "loop", "--model", model, "--mach", f"{r['M']:g}", "--alpha-mean",
                f"{r['alpha0_deg']:g}", "--alpha-amp", f"{r['alpha1_deg']:g}", "--k", f"{r['k_semichord']:g}"]
        if model in ("lb", "steady") and c81:
            args += ["--c81", c81]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != 0:
            sys.stderr.write(f"stallflutter plot: {' '.join(args)}: {p.stderr}")
            return None
        tmp = f"{path}.{os.getpid()}.tmp"  # pages drawn in parallel never read half a file
        with open(tmp, "w") as f:
            f.write(p.stdout)
        os.replace(tmp, path)
    return read_table(path)


def mcalister_jobs(root, refdata):
    """Figures 9-16 against an experiment: the McAlister 1982 loops with the models' loops at the
    frames' conditions (run with the CLI; cached in ROOT/mcalister_loops/)."""
    if not refdata or not os.path.exists(os.path.join(refdata, "mcalister1982_naca0012", "index.csv")):
        return []
    cli = cli_path()
    if cli is None:
        sys.stderr.write("stallflutter plot: no stallflutter executable (set STALLFLUTTER_CLI): McAlister loops skipped\n")
        return []
    frames = mcalister_frames(refdata)
    return [([f"mcalister_loops_{page // 4 + 1}"], plot_mcalister_page,
             (root, refdata, cli, frames[page:page + 4], page // 4 + 1)) for page in range(0, len(frames), 4)]


def plot_mcalister_page(out, root, refdata, cli, sel, number):
    cache = os.path.join(root, "mcalister_loops")
    os.makedirs(cache, exist_ok=True)
    c81 = os.path.join(refdata, "c81_naca0012", "NACA0012.C81")
    c81 = c81 if os.path.exists(c81) else None
    names = {"uac": "UAC tables", "lb": "Leishman-Beddoes", "theory": "theory"}
    fig, axes = new_figure(3.6 * len(sel), 7, 2, len(sel), squeeze=False)
    for j, r in enumerate(sel):
        frame = str(r["frame"]).split(".")[0]
        exp = read_table(os.path.join(refdata, "mcalister1982_naca0012", "csv", f"frame_{frame}.csv"))
        series = np.asarray(exp["series"])
        for i, (coef, ename, ylabel) in enumerate((("cl", "CL_vs_alpha", "$C_l$"), ("cm", "CM_vs_alpha", "$C_{m\\,c/4}$"))):
            ax = axes[i, j]
            s = series == ename
            ax.plot(exp["x"][s], exp["y"][s], "o", ms=3, color="k", label=f"McAlister 1982 frame {frame}")
            for model, style in (("uac", "-"), ("lb", "--"), ("theory", ":")):
                t = model_loop(cli, model, r, cache, c81)
                if t is not None:
                    ax.plot(closed(t["alpha_deg"]), closed(t[coef]), style, label=f"{model} {frame}")
            ax.set_xlabel("α, deg")
            ax.set_ylabel(ylabel)
            ax.grid(alpha=0.3)
            if i == 0:
                ax.set_title(f"frame {frame}: M = {r['M']:g}, k = {r['k_semichord']:g},\nα = "
                             f"{r['alpha0_deg']:g}° + {r['alpha1_deg']:g}° sin ωt", fontsize=8)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    legend_right(axes[0, -1], handles=handles,
                 labels=["experiment (McAlister et al. 1982)"] + [names.get(lab.split()[0], lab) for lab in labels[1:]])
    suptitle(fig, "Reconstructed loops against the McAlister et al. (1982) NACA 0012 experiment "
                  "(cf. TR 70-2 Figures 9-16)", fontsize=10)
    out.save(fig, f"mcalister_loops_{number}")


# ------------------------------------------------------------------------------------------
# Modes

def modes_jobs(root):
    jobs = []
    if os.path.exists(os.path.join(root, "fan_diagram.csv")):
        jobs.append((["fan_diagram"], plot_fan, (root,)))
    jobs.append((["mode_shapes"], plot_mode_shapes, (root,)))
    return jobs


def plot_fan(out, root):
    summary = read_table(os.path.join(root, "modes.csv"))
    names = list(summary["name"])
    p = os.path.join(root, "fan_diagram.csv")
    with open(p) as f:
        head = f.readline()
    t = read_table(p)
    fig, ax = new_figure(9, 6.5)
    x = t["speed_fraction"]
    for n in names:
        col = f"{n}_per_rev_nominal"
        if col in t:
            ax.plot(x, t[col], "-o", ms=2.5, label=n.replace("_", " "))
    top = max(float(np.nanmax(t[c])) for c in t if c.endswith("_per_rev_nominal"))
    ymax = top * 1.08
    xmax = float(x.max())
    # The 1P, 2P ... rays, labelled where they leave the plot (the right edge or the top), inside
    # it, on a white ground so that a mode's curve never hides them.
    box = {"facecolor": "white", "edgecolor": "none", "alpha": 0.85, "pad": 0.8}
    for n in range(1, int(min(top, 24)) + 1):
        ax.plot([0, xmax], [0, n * xmax], color="0.75", lw=0.6, zorder=0)
        if n * xmax <= ymax * 0.97:
            ax.text(xmax * 0.995, n * xmax, f"{n}P", fontsize=7, color="0.35", ha="right", va="bottom", bbox=box, zorder=5)
        elif ymax / n <= xmax * 0.93 and (n == int(min(top, 24)) or ymax / n - ymax / (n + 1) > 0.05 * xmax):
            ax.text(ymax / n * 0.99, ymax * 0.985, f"{n}P", fontsize=7, color="0.35", ha="right", va="top", bbox=box, zorder=5)
    ax.axvline(1.0, color="k", lw=0.8, ls="--")
    ax.text(1.0, ymax * 0.5, " operating speed", rotation=90, fontsize=7, va="center", ha="right")
    ax.set_xlabel("rotor speed / operating speed, Ω/Ω₀")
    ax.set_ylabel("natural frequency / Ω₀ (per rev at the operating speed)")
    ax.set_xlim(0, xmax)
    ax.set_ylim(0, ymax)
    ax.grid(alpha=0.3)
    legend_right(ax, title="mode")
    head = re.sub(r"\d+\.\d{4,}", lambda m: f"{float(m.group()):.4g}", head.strip("# \n").replace("fan diagram: ", ""))
    suptitle(fig, "Fan diagram: " + head, fontsize=9)
    out.save(fig, "fan_diagram")


def hermite(r, w, s, per=12):
    """The FE mode shape between the nodes: cubic Hermite through the nodal values w and slopes s."""
    rr, ww = [], []
    for i in range(len(r) - 1):
        h = r[i + 1] - r[i]
        t = np.linspace(0.0, 1.0, per, endpoint=False)
        h00, h10, h01, h11 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t, -2 * t**3 + 3 * t**2, t**3 - t**2
        rr.append(r[i] + t * h)
        ww.append(h00 * w[i] + h10 * h * s[i] + h01 * w[i + 1] + h11 * h * s[i + 1])
    rr.append([r[-1]])
    ww.append([w[-1]])
    return np.concatenate(rr), np.concatenate(ww)


def plot_mode_shapes(out, root):
    summary = read_table(os.path.join(root, "modes.csv"))
    fig, axes = new_figure(15, 4.8, 1, 3)
    for ax, fam, ylabel in zip(axes, ("flatwise", "edgewise", "torsion"),
                               ("flatwise deflection (unit tip), -", "edgewise deflection (unit tip), -",
                                "twist (unit tip), -")):
        for i, (n, f, pr) in enumerate(zip(summary["name"], summary["family"], summary["per_rev"])):
            if f != fam:
                continue
            m = read_table(os.path.join(root, f"mode_{n}.csv"))
            rR, rm = np.asarray(m["r_R"]), np.asarray(m["r_m"])
            x, y = hermite(rm, m["shape"], m["slope_per_m"])
            ax.plot(x * (rR[-1] / rm[-1]), y, color=f"C{i}", label=f"{n.replace('_', ' ')}: {pr:.3f}/rev")
            ax.plot(rR, m["shape"], "o", ms=2.5, color=f"C{i}", label="_nodes")
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_xlabel("r/R")
        ax.set_ylabel(ylabel)
        ax.set_title(f"{fam} modes (dots: finite-element nodes)", fontsize=9)
        legend_below(ax, ncol=2)
        ax.grid(alpha=0.3)
    suptitle(fig, "Uncoupled blade mode shapes at the operating rotor speed", fontsize=10)
    out.save(fig, "mode_shapes")


# ------------------------------------------------------------------------------------------

def kind_of(d):
    """What an output folder holds, or None."""
    if not os.path.isdir(d):
        return None
    has = lambda *names: all(os.path.exists(os.path.join(d, n)) for n in names)  # noqa: E731
    if has("study.csv"):
        return "study"
    if has("sweep.csv"):
        return "sweep"
    if has("trim.json"):
        return "trim"
    if has("summary.json", "blade_history.csv"):
        return "run"
    if has("manoeuvre_steps.csv", "manoeuvre_revolutions.csv"):
        return "manoeuvre"
    if has("modes.csv"):
        return "modes"
    if has("loops") or has("validation") or any(n.startswith("damping_map") and n.endswith(".csv")
                                                  for n in os.listdir(d)):
        return "airfoil"
    return None


def folder_jobs(d, refdata):
    kind = kind_of(d)
    if kind == "study":
        return plot_study_jobs(d)
    if kind == "sweep":
        return sweep_jobs(d)
    if kind == "trim":
        return trim_jobs(d)
    if kind == "run":
        return run_jobs(d)
    if kind == "manoeuvre":
        return manoeuvre_jobs(d)
    if kind == "modes":
        return modes_jobs(d)
    if kind == "airfoil":
        return airfoil_jobs(d, refdata)
    studies = sorted(s for s in os.listdir(d) if kind_of(os.path.join(d, s)) == "study")
    if studies and len(studies) == len([s for s in os.listdir(d) if kind_of(os.path.join(d, s))]):
        return studies_jobs(d, studies)
    return None


def collect(dir_, refdata, out):
    """(out, names, function, args) for every figure group DIR supports."""
    jobs = folder_jobs(dir_, refdata)
    if jobs is not None:
        return [(out, *j) for j in jobs]
    # A folder of output folders (the main job's results/): each one into OUT/<name>.
    todo = []
    skip = os.path.abspath(out.dir)
    for name in sorted(os.listdir(dir_)):
        sub = os.path.join(dir_, name)
        if not os.path.isdir(sub) or os.path.abspath(sub) == skip or name == "figures":
            continue
        jobs = folder_jobs(sub, refdata)
        if jobs:
            todo += [(out.sub(name), *j) for j in jobs]
    if not todo:
        raise BadInput(f"stallflutter plot: {dir_} is not a run, trim, study, sweep, manoeuvre, airfoil or modes "
                         "output folder, nor a folder of them")
    return todo


def _run(job):
    out, _, fn, args = job
    out.written = []
    fn(out, *args)
    return out.written


# Relative drawing cost of a job (CPU seconds of one process on the main job's output, 2-core
# machine): the pool takes the costly jobs first, so that no worker is left with a long one at
# the end while the other idles. Jobs not listed count 0.3.
JOB_COST = {"study_blade": 1.0, "plot_mcalister_page": 0.8, "manoeuvre_loads": 0.7, "plot_disc": 0.8,
            "plot_validation_loops": 1.5, "plot_loops_k": 0.5, "manoeuvre_lift_moment": 0.4,
            "sweep_moments": 0.5, "amplitude_figure": 0.4, "plot_mode_shapes": 0.45, "plot_validation": 0.4,
            "moment_panels": 0.3, "plot_damping": 0.3, "plot_loops_over_k": 0.33, "manoeuvre_revolutions": 0.25,
            "sweep_cases": 0.18, "plot_fan": 0.17, "manoeuvre_history": 0.13}


def prepare(dpi):
    """Figures are made at the PNG's resolution (figure.dpi): the renderer of the layout pass
    (tight_layout) is then the one savefig draws with, and the text extents it measured are
    reused instead of measured again at another resolution (8 % less CPU on the study figures)."""
    matplotlib.rcParams["figure.dpi"] = dpi


def plot(dir_, refdata=None, out_dir=None, data=False, quiet=False, dpi=DPI, only=None, jobs=0):
    """Draws every figure DIR supports (or those whose names match a pattern of `only`) in a pool
    of `jobs` processes (0: one per core); returns the PNG paths, in a fixed order."""
    prepare(dpi)
    out = Output(out_dir or os.path.join(dir_, "figures"), data, quiet, dpi, only)
    todo = [j for j in collect(dir_, refdata, out) if any(j[0].wants(n) or "*" in n for n in j[1])]
    workers = jobs or os.cpu_count() or 1
    if workers > 1 and len(todo) > 1:
        # fork: the workers inherit matplotlib (imported once) and the tables read so far.
        # Costly jobs first (one at a time per worker); the results are put back in job order.
        ctx = multiprocessing.get_context("fork")
        order = sorted(range(len(todo)), key=lambda i: -JOB_COST.get(todo[i][2].__name__, 0.3))
        with concurrent.futures.ProcessPoolExecutor(min(workers, len(todo)), mp_context=ctx) as pool:
            futures = {i: pool.submit(_run, todo[i]) for i in order}
            written = [futures[i].result() for i in range(len(todo))]
    else:
        written = [_run(j) for j in todo]
    paths = [p for w in written for p in w]
    if not quiet:
        for p in paths:
            print("wrote", p)
    return paths


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--refdata", help="shared/refdata folder (McAlister overlay)")
    ap.add_argument("-o", "--output", help="folder for the PNGs (default DIR/figures)")
    ap.add_argument("--data", action="store_true", help="write the plotted series as JSON beside each PNG")
    ap.add_argument("--dpi", type=float, default=DPI, help=f"resolution (default {DPI})")
    ap.add_argument("--only", help="comma-separated name patterns (fig27*,disc_*): draw only these")
    ap.add_argument("-j", "--jobs", type=int, default=0, help="processes drawing figures (default: one per core)")
    ap.add_argument("-q", "--quiet", action="store_true")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.dir):
        sys.stderr.write(f"stallflutter plot: {a.dir} is not a folder\n")
        return 2
    made = plot(a.dir, a.refdata, a.output, a.data, a.quiet, a.dpi, a.only.split(",") if a.only else None, a.jobs)
    if not made:
        sys.stderr.write(f"stallflutter plot: nothing to plot in {a.dir}\n")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

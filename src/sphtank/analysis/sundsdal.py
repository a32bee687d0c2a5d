"""Validation case 3 (Sundsdal et al. 2025): a 2D section free in sway, heave and roll on
horizontal springs under regular waves from a flap, SPH against the laboratory's harmonic
fits (config/reference/sundsdal2025/, whose README says what each column is).

What is compared, per run (method.md 9 for the fits):
- the first-harmonic amplitude of sway, heave and roll of the centre of gravity over the
  laboratory's window (the same seconds after the ramp's start: the SPH paddle ramps from
  t = 0), as RAOs sway/a, heave/a and roll/(k a), with a the incident amplitude at the
  model's centre measured without the model (the empty-flume run) and k its linear
  wavenumber (8.1);
- their phases, in degrees, leading the incident crest at the model's centre (the
  laboratory's convention; the SPH crest from the empty run's gauge at the body centre);
- the mean offsets over the window, and the mean drift force (the rig's mean force, N/m),
  the theory's from the waves' momentum flux (method.md 9.7) with the theory's K_R and K_T,
  its mean sway that force over the sway spring;
- K_R from the gauges upstream of the model (Mansard & Funke, the laboratory's WP2-WP4)
  and K_T = the first-harmonic amplitude at WP6 over a, as the laboratory defines it;
- the laboratory's two estimates of each motion (the camera, and the accelerometer or the
  spring force), whose spread is the measurement's uncertainty, and the linear radiation
  theory of a rectangle of the section's beam and draft (theory.radiation: the bilges left
  out) on the rig's sway spring, its extra sway mass folded into that spring.

Units: SI; phases in degrees in the tables.  Sign conventions are the laboratory's and
run.nc's alike: sway downstream, heave up, roll anticlockwise (from the downstream axis
towards up).
"""
from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sphtank.analysis.harmonics import harmonic
from sphtank.analysis.reflection import mansard_funke
from sphtank.theory.linear_waves import mean_drift_force, wavenumber

DOFS = ("sway", "heave", "roll")
# the laboratory's columns of each dof's first harmonic: (camera, independent estimate)
AMPLITUDE_COLUMNS = {"sway": ("sway_amp_cam_m", "sway_amp_spring_m"),
                     "heave": ("heave_amp_cam_m", "heave_amp_acc_m"),
                     "roll": ("roll_amp_cam_rad", "roll_amp_acc_rad")}
PHASE_COLUMNS = {"sway": ("sway_phase_cam_deg", "sway_phase_spring_deg"),
                 "heave": ("heave_phase_cam_deg", "heave_phase_acc_deg"),
                 "roll": ("roll_phase_cam_deg", "roll_phase_acc_deg")}
# the mean offsets: (camera, independent estimate); the sway spring's is the drift force over its stiffness
MEAN_COLUMNS = {"sway": ("sway_mean_cam_m", "sway_mean_spring_m"), "heave": ("heave_mean_cam_m", None),
                "roll": ("roll_mean_cam_rad", None)}
DRIFT_COLUMN = "drift_force_per_m_N_m"  # the mean spring force per metre of the section, N/m


def read_csv(path) -> list[dict]:
    """The rows of one of the reference CSVs, numbers as floats, the rest (run names, flags,
    windows) as strings, empty fields as NaN."""
    rows = []
    with open(path, newline="") as fh:
        for row in csv.DictReader(fh):
            out = {}
            for k, v in row.items():
                if v == "":
                    out[k] = float("nan")
                    continue
                try:  # a run name such as 3012_1 stays a name (float() reads it as 30121)
                    out[k] = v if "_" in v else float(v)
                except ValueError:
                    out[k] = v
            rows.append(out)
    return rows


def reference_run(directory, run: str) -> dict:
    """The laboratory's row of body run `run` (body_runs.csv), e.g. "3101_3"."""
    for row in read_csv(Path(directory) / "body_runs.csv"):
        if row["run"] == run:
            return row
    raise KeyError(f"run {run!r} is not in {Path(directory) / 'body_runs.csv'}")


def _lead_deg(phase_reference, phase):
    """The lead (deg, in (-180, 180]) of a cos(w t - phase) signal over cos(w t - phase_reference)."""
    lead = 180.0 - (180.0 - np.degrees(phase_reference - phase)) % 360.0
    return float(lead)


@dataclass(frozen=True)
class Motion:
    """One dof's first harmonic over the window: amplitude (m or rad), phase lead over the
    incident crest at the model's centre (deg) and mean (m or rad)."""

    amplitude: float
    lead_deg: float
    mean: float


def incident_crest(empty_run, gauge: str, period: float, window) -> tuple[float, float]:
    """(a, phase): the incident wave's first-harmonic amplitude (m) and phase (rad, of
    a cos(w t - phase)) at a gauge of the empty-flume run over the window (s)."""
    t = empty_run.time.values
    fit = harmonic(t, empty_run.elevation.sel(gauge=gauge).values, period, window=window)
    return float(fit.amplitude[0]), float(fit.phase[0])


def body_motions(run, period: float, window, crest_phase: float, body: int = 0) -> dict:
    """{dof: Motion} of a free body's centre of gravity over the window (s), phases against
    the incident crest of phase crest_phase (rad, incident_crest)."""
    t = run.time.values
    out = {}
    for dof in DOFS:
        fit = harmonic(t, run[dof].isel(body=body).values, period, window=window)
        out[dof] = Motion(float(fit.amplitude[0]), _lead_deg(crest_phase, float(fit.phase[0])), float(fit.mean))
    return out


def sph_drift_force(run, window, body: int = 0) -> float:
    """The mean horizontal force (N/m, down-wave positive) the waves put on a body held by its
    rig over the window (s): minus the rig's mean horizontal force (`rig_force_x`); NaN
    for a run without a rig."""
    if "rig_force_x" not in run:
        return float("nan")
    t = run.time.values
    inside = (t >= window[0]) & (t <= window[1])
    return -float(np.mean(run.rig_force_x.isel(body=body).values[inside]))


def reflection_transmission(run, period: float, depth: float, window, a_incident: float,
                            upstream=("WP2", "WP3", "WP4"), downstream="WP6") -> tuple[float, float]:
    """(K_R, K_T): Mansard & Funke over the upstream gauges, and the first-harmonic amplitude
    at the downstream gauge over the incident amplitude a_incident (m), as the laboratory
    defines its K_T."""
    t = run.time.values
    xs = [float(run.gauge_x.sel(gauge=g)) for g in upstream]
    sep = mansard_funke(t, [run.elevation.sel(gauge=g).values for g in upstream], xs, period, depth,
                        window=window)
    a_t = harmonic(t, run.elevation.sel(gauge=downstream).values, period, window=window).amplitude[0]
    return float(sep.reflection_coefficient), float(a_t) / a_incident


def theory_raos(period: float, depth: float, beam: float, draft: float, mass: float, inertia: float,
                kg: float, sway_stiffness: float = 0.0, sway_extra_mass: float = 0.0) -> dict:
    """{dof: (RAO, lead_deg)}, and K_R, K_T, of the linear radiation theory for a rectangle of the section's
    beam and draft (m) floating in depth (m) with mass (kg/m), inertia about the centre of
    gravity (kg m2/m) and KG (m above the keel), on a sway spring (N/m per m) with an extra
    sway mass (kg/m, as the spring k - w^2 m_e); RAOs as sway/a, heave/a, roll/(k a)."""
    from sphtank.theory import radiation

    omega = 2.0 * np.pi / period
    k = float(wavenumber(period, depth))
    stiffness = np.zeros((3, 3))
    stiffness[0, 0] = sway_stiffness - omega**2 * sway_extra_mass
    r = radiation.response(depth, beam, draft, period, mass, inertia, kg - draft, stiffness=stiffness)
    out = {}
    for dof, x, scale in (("sway", r.sway, 1.0), ("heave", r.heave, 1.0), ("roll", r.roll, 1.0 / k)):
        # time factor exp(-i w t): a motion X is |X| cos(w t - arg X), the crest at the centre cos(w t)
        out[dof] = (abs(x) * scale, _lead_deg(0.0, float(np.angle(x))))
    out["K_R"] = (r.K_R, float("nan"))
    out["K_T"] = (r.K_T, float("nan"))
    return out


def compare(reference: dict, body_run, empty_run, depth: float, section: dict, centre_gauge: str = "centre") -> list:
    """The rows of the SPH-against-laboratory table of one body run: for each of sway/a,
    heave/a and roll/(k a) (RAO), their phase leads (deg), the mean offsets (m, rad), K_R
    and K_T, a dict with the quantity, SPH's value, the camera's, the independent
    estimate's, the theory's (RAOs and phases), and SPH's deviation from the mean of the two
    estimates against their spread.

    reference: the run's row of body_runs.csv (reference_run); body_run, empty_run: the SPH
    run.nc datasets with and without the model (the empty one with a gauge `centre_gauge`
    at the model's centre); section: beam, draft, mass, inertia, kg, sway_stiffness,
    sway_extra_mass of theory_raos."""
    period = float(reference["T_meas_s"])
    window = (float(reference["win_start_rel_t0_s"]), float(reference["win_end_rel_t0_s"]))
    a, crest = incident_crest(empty_run, centre_gauge, period, window)
    k = float(wavenumber(period, depth))
    motions = body_motions(body_run, period, window, crest)
    theory = theory_raos(period, depth, **section)
    scale = {"sway": 1.0 / a, "heave": 1.0 / a, "roll": 1.0 / (k * a)}
    label = {"sway": "sway/a", "heave": "heave/a", "roll": "roll/(k a)"}
    rows = []

    def row(quantity, unit, sph, camera, independent, theory_value=float("nan")):
        both = np.array([camera, independent], dtype=float)
        spread = float(np.nanmax(both) - np.nanmin(both)) if np.isfinite(both).any() else float("nan")
        centre = float(np.nanmean(both)) if np.isfinite(both).any() else float("nan")
        deviation = sph - centre
        if unit == "deg":  # phases: the shorter way round
            deviation = 180.0 - (180.0 - deviation) % 360.0
        rows.append({"run": reference["run"], "period_s": period, "height_m": 2.0 * a, "quantity": quantity,
                     "unit": unit, "sph": sph, "camera": camera, "independent": independent,
                     "theory": theory_value, "sph_minus_measured": deviation, "measured_spread": spread})

    for dof in DOFS:
        cam_a, ind_a = (float(reference[c]) for c in AMPLITUDE_COLUMNS[dof])
        # the laboratory's RAOs are over its own incident amplitude a_inc and k a_inc (= ka)
        lab = {"sway": 1.0 / reference["a_inc_m"], "heave": 1.0 / reference["a_inc_m"], "roll": 1.0 / reference["ka"]}
        row(label[dof], "-", motions[dof].amplitude * scale[dof], cam_a * lab[dof], ind_a * lab[dof], theory[dof][0])
    for dof in DOFS:
        cam_p, ind_p = (float(reference[c]) for c in PHASE_COLUMNS[dof])
        row(f"{dof} phase", "deg", motions[dof].lead_deg, cam_p, ind_p, theory[dof][1])
    drift = float(mean_drift_force(a, period, depth, theory["K_R"][0], theory["K_T"][0]))
    spring = section.get("sway_stiffness", 0.0)
    mean_theory = {"sway": drift / spring if spring > 0 else float("nan"), "heave": float("nan"), "roll": float("nan")}
    for dof, unit in zip(DOFS, ("m", "m", "rad")):
        cam, ind = (float(reference[c]) if c else float("nan") for c in MEAN_COLUMNS[dof])
        row(f"mean {dof}", unit, motions[dof].mean, cam, ind, mean_theory[dof])
    row("drift force", "N/m", sph_drift_force(body_run, window), float("nan"), float(reference[DRIFT_COLUMN]), drift)
    K_R, K_T = reflection_transmission(body_run, period, depth, window, a)
    row("K_R", "-", K_R, float(reference["Kr_MF_WP234"]), float("nan"), theory["K_R"][0])
    row("K_T", "-", K_T, float(reference["Kt_WP6"]), float("nan"), theory["K_T"][0])
    return rows


def theory_against_measurement(directory, depth: float, section: dict, config: str = "B_free_3dof") -> list:
    """For each body run of one configuration (series B: free in 3 dof): the period, and the
    rectangle theory's heave/a, roll/(k a) and sway/a beside the camera's and the independent
    estimate's, its K_R and mean drift force (N/m) beside the measured (the theory line of
    the comparison, before any SPH run)."""
    rows = []
    for ref in read_csv(Path(directory) / "body_runs.csv"):
        if ref["config"] != config:
            continue
        th = theory_raos(float(ref["T_meas_s"]), depth, **section)
        row = {"run": ref["run"], "period_s": float(ref["T_meas_s"]), "height_m": float(ref["H_inc_m"])}
        for dof, (cam, ind) in (("heave", ("heave_RAO_cam", "heave_RAO_acc")),
                                ("roll", ("roll_RAO_cam_over_ka", "roll_RAO_acc_over_ka")),
                                ("sway", ("sway_RAO_cam", "sway_RAO_spring"))):
            row.update({f"{dof}_theory": th[dof][0], f"{dof}_camera": float(ref[cam]),
                        f"{dof}_independent": float(ref[ind])})
        # the mean drift force (N/m) on the laboratory's incident amplitude, the theory's from
        # its own K_R and K_T (method.md 9.7), the measured from the springs' mean force
        row.update({"drift_theory": float(mean_drift_force(ref["a_inc_m"], row["period_s"], depth, th["K_R"][0],
                                                           th["K_T"][0])),
                    "drift_independent": float(ref[DRIFT_COLUMN]),
                    "K_R_theory": th["K_R"][0], "K_R_measured": float(ref["Kr_MF_WP234"])})
        rows.append(row)
    return rows


def section_of(scene, body: int = 0) -> dict:
    """The keyword arguments of theory_raos for a scene's body: its beam, draft (still water
    level less the keel, m), mass, inertia, KG (m above the keel) and its rig's sway spring and
    extra sway mass."""
    b = scene.bodies[body]
    keel = b.center[1] - 0.5 * b.height
    _, k, _, extra = b.rig_constants()
    return dict(beam=float(b.width), draft=float(scene.water.depth - keel), mass=float(b.mass),
                inertia=float(b.inertia), kg=float(b.center_of_gravity[1] - keel), sway_stiffness=k[0],
                sway_extra_mass=extra[0])


if __name__ == "__main__":  # python -m sphtank.analysis.sundsdal config/reference/sundsdal2025 config/cases/sundsdal2025.yaml
    import sys

    from sphtank.scenes import load

    scene = load(sys.argv[2])
    for r in theory_against_measurement(sys.argv[1], scene.water.depth, section_of(scene)):
        print(f"{r['run']}  T = {r['period_s']:.3f} s  H = {r['height_m']:.4f} m  "
              + "  ".join(f"{d} {r[d + '_theory']:.3f} ({r[d + '_camera']:.3f}, {r[d + '_independent']:.3f})"
                          for d in ("heave", "roll", "sway"))
              + f"  K_R {r['K_R_theory']:.2f} ({r['K_R_measured']:.2f})"
              + f"  drift {r['drift_theory']:.3f} ({r['drift_independent']:.3f}) N/m")

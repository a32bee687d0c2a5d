"""The study's tables, as CSV and Markdown, each stating where its numbers came from."""
from __future__ import annotations

import numpy as np
import pandas as pd

from sphtank.analysis import dam_break, still_water
from sphtank.analysis.fixed_box import clip_window, compare
from sphtank.output.netcdf import provenance_comment, provenance_details, write_text
from sphtank.reproduction.style import source_line


def fixed_box_pressure(run, scene, window, csv_path, md_path, face_gauges=(), face_decay=0.0):
    """Validation case 1: first-harmonic dynamic pressure at the Table 1 probes, SPH
    against Mei & Black, then the reflection and transmission coefficients (face_gauges,
    face_decay: see analysis.fixed_box.compare)."""
    window = clip_window(window, float(run.time[-1]), scene.wavemaker.wave_period)
    table, waves = compare(run, scene, window, face_gauges=face_gauges, face_decay=face_decay)
    table = table.assign(error_pct=100.0 * (table.ratio - 1.0),
                         error_face_incident_pct=100.0 * (table.ratio_face_incident - 1.0))
    lo, hi = waves["face_gauges_m"]
    span = (f"{waves['face_gauge_count']} gauges {lo:.2f}-{hi:.2f} m" if np.isfinite(lo)
            else "no face gauges in this run")
    waves_rows = pd.DataFrame([
        {"quantity": "K_R (two-point U1-U2)", "sph": waves["K_R_sph_two_point"], "theory": waves["K_R_theory"]},
        {"quantity": "K_R (three-gauge U1-U3)", "sph": waves["K_R_sph_three_gauge"], "theory": waves["K_R_theory"]},
        {"quantity": f"K_R at the seaward face ({span}, no decay)",
         "sph": waves["K_R_sph_at_face_no_decay"], "theory": waves["K_R_theory_at_face"]},
        {"quantity": f"K_R at the seaward face ({span}, decay {100 * waves['face_decay_per_m']:.1f} %/m)",
         "sph": waves["K_R_sph_at_face"], "theory": waves["K_R_theory_at_face"]},
        {"quantity": "K_T (T1 / incident)", "sph": waves["K_T_sph"], "theory": waves["K_T_theory"]},
        {"quantity": f"K_T at the faces (T1 at the leeward face / incident at the seaward face, decay "
                     f"{100 * waves['face_decay_per_m']:.1f} %/m)",
         "sph": waves["K_T_sph_at_faces"], "theory": waves["K_T_theory"]},
    ])
    waves_rows["difference"] = waves_rows.sph - waves_rows.theory
    at_face = (f", {200 * waves['incident_amplitude_at_face_m']:.2f} cm at the seaward face"
               if np.isfinite(waves["incident_amplitude_at_face_m"]) else "")
    src = source_line(run, f"steady window {window[0]:g}-{window[1]:g} s; incident H "
                      f"{100 * waves['incident_height_m']:.2f} cm (U1-U2){at_face}; "
                      f"probes {'with' if scene.output.probe_correction == 'hydrostatic' else 'without'} "
                      "the hydrostatic correction; theory for the represented box "
                      f"{waves['represented_width_m']:.3f} m wide, draft {waves['represented_draft_m']:.3f} m")
    csv = f"# {src}\n" + provenance_comment(run.attrs) + \
        table.to_csv(index=False, float_format="%.4g") + "\n" + \
        waves_rows.to_csv(index=False, float_format="%.4g")
    write_text(csv, csv_path)
    md = (f"# Validation case 1: fixed box, dynamic pressure against Mei & Black\n\n_{src}_\n\n"
          "The paper gives this comparison only as graphs (Fig. 3); the theory column is the linear "
          "solution (theory/mei_black.py, 80 modes) for the incident wave the SPH tank delivers: "
          "`ratio` for the incident separated at U1-U2 (0.8-1.2 m upstream of the face), "
          "`ratio_face_incident` for the incident that reaches the seaward face (the face rows' fit "
          "below, with the decay; the theory's surface through the same fit corrects its near-field "
          "bias), which is the wave the box responds to. "
          "Probes 1 and 9 sit at the still water level and dry in troughs (dry fraction column): "
          "their first harmonic is not comparable with linear theory. U1-U3 sit 0.5-1.2 m upstream "
          "of the box, and the SPH waves lose amplitude as they travel, so the reflection they "
          "separate is smaller than the face's. The 'at the seaward face' rows fit incident and "
          "reflected waves with the linear wavenumber to the gauges close in front of the face "
          "(analysis.reflection.separate_decaying), with no decay and with the empty tank's decay "
          "(config fixed_box.face_decay_per_m, an assumption measured here), and refer K_R to the "
          "face; their theory column is Mei & Black's surface at the same gauges put through the "
          "same fit, so that the evanescent modes near the box bias both alike. 'K_T at the faces' "
          "refers T1's wave back to the leeward face with the same decay and divides it by that "
          "incident.\n\n"
          + table.round(3).to_markdown(index=False) + "\n\n" + waves_rows.round(3).to_markdown(index=False) + "\n")
    md += provenance_details(provenance_comment(run.attrs, prefix="").splitlines(), code=True)
    write_text(md, md_path)
    return table, waves


def dam_break_front(run, scene, reference_path, csv_path, md_path):
    """The engine's dam break: the surge front (furthest fluid particle) at the
    experiment's times against Koshizuka & Oka (1996), with the mean and largest error."""
    t_ref, x_ref, source = dam_break.read_front_reference(reference_path)
    table = dam_break.front_errors(run, scene, t_ref, x_ref)
    stats = dam_break.summary(table)
    src = source_line(run, f"front = furthest fluid particle (run.nc fluid_x_max, every "
                      f"{float(run.time[1] - run.time[0]):g} s, linear between outputs); reference: {source}")
    head = (f"# {src}\n# compared points {stats['points']}: mean |error| {stats['mean_abs_error_pct']:.2f} %, "
            f"largest {stats['max_abs_error_pct']:.2f} % at {stats['max_at_s']:.3f} s "
            f"(engine issue: within 5 %)\n")
    write_text(head + provenance_comment(run.attrs) + table.to_csv(index=False, float_format="%.4g"), csv_path)
    md = (f"# Dam break: surge front against Koshizuka & Oka (1996)\n\n_{src}_\n\n"
          f"Compared points: {stats['points']}; mean |error| **{stats['mean_abs_error_pct']:.2f} %**, largest "
          f"**{stats['max_abs_error_pct']:.2f} %** at {stats['max_at_s']:.3f} s (the engine issue asks for 5 %). "
          "Points whose front lies within 2h of the end wall, or beyond the run, are listed but not compared. "
          "The SPH front leads the experiment at 0.2-0.4 s and the lead grows as dx falls "
          "(docs/validation.md).\n\n"
          + table.round({"reference_m": 3, "sph_m": 3, "error_pct": 2, "time_s": 4}).to_markdown(index=False)
          + "\n")
    md += provenance_details(provenance_comment(run.attrs, prefix="").splitlines(), code=True)
    write_text(md, md_path)
    return table, stats


def still_water_checks(run, scene, csv_path, md_path):
    """The engine's still-water case against the engine issue's bounds."""
    table = still_water.checks(run, scene)
    relax = scene.numerics.relaxation_time
    start = (f"after {relax:g} s of relaxation before t = 0" if relax > 0
             else "from the plain fluid lattice")
    src = source_line(run, f"{float(run.time[-1]):g} s {start}")
    write_text(f"# {src}\n" + provenance_comment(run.attrs) + table.to_csv(index=False, float_format="%.4g"),
               csv_path)
    md = (f"# Still water: hydrostatics against the engine issue's bounds\n\n_{src}_\n\n"
          f"{int(table.within.sum())} of {len(table)} checks within their bounds. Pressures and the speed are "
          "in % of their references (rho0 g (d - y) and sqrt(g d)); the mass must hold to round-off. "
          "From the plain lattice the bottom row slides into the bed's hollows at 1-2 s and the peak "
          "speed reaches 2.2 % of sqrt(g d) at dx = 0.02 (docs/validation.md).\n\n"
          + table.round({"sph": 4}).to_markdown(index=False) + "\n")
    md += provenance_details(provenance_comment(run.attrs, prefix="").splitlines(), code=True)
    write_text(md, md_path)
    return table


__all__ = ["fixed_box_pressure", "dam_break_front", "still_water_checks"]

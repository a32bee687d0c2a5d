"""conclusions.md: the paper's four conclusions (Sec. 5) turned into tests on the study
datasets and on the paper's own printed numbers, each with a verdict, the margin that
decides it and that margin set against the run-to-run spread.

The study tables (Tables 4-6, the length and density studies) are in table_study.py, which
this module reads the study's numbers through.

Why about 520 lines: each conclusion's test, its margin, and the sentences that state it
in conclusions.md belong together; conclusions() (about 90 lines) writes the document in
the order a reader reads it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from sphtank.output.netcdf import write_text
from sphtank.reproduction.table_study import (
    CM,
    NOT_REPRODUCED,
    REPRODUCED,
    UNDECIDED,
    _ATOL_M,
    _PAPER_WORDS,
    _floating,
    _mismatch_text,
    _spacing_text,
    density_frame,
    length_frame,
    paper_floating_mismatch,
    read_table4,
    study_cases,
    study_source_line,
    table4_frame,
    table6_frame,
    table6_long,
)


# --- the conclusions' checks --------------------------------------------------------------

@dataclass(frozen=True)
class Check:
    """A conclusion's test on one set of numbers: verdict, what the numbers showed, the
    outcome of each part of the test and, per part, its margin: the relative difference
    (a fraction) of the two numbers whose order decides that part, so the least change of
    one number that would turn it (NaN for the trend of conclusion 2)."""
    verdict: str
    found: str
    parts: dict = field(default_factory=dict)
    margins: dict = field(default_factory=dict)
    quantities: dict = field(default_factory=dict)  # part -> the study.spread column it compares
    scales: dict = field(default_factory=dict)  # part -> the larger magnitude of the two numbers compared

    def decisive_parts(self) -> list:
        """The parts whose margins the verdict turns on: every part of 'reproduced' (one
        turning turns it), the failed parts of 'not reproduced'; none when undecided."""
        if self.verdict == REPRODUCED:
            return list(self.parts)
        if self.verdict == NOT_REPRODUCED:
            return [k for k, ok in self.parts.items() if not ok]
        return []

    def settled(self, spreads: dict):
        """Whether one run a case settles the verdict, given the run-to-run spread (a fraction)
        of each part's numbers: 'reproduced' when every part's margin exceeds its spread, 'not
        reproduced' when one failed part's does (all of them would have to turn).  None when a
        decisive part has no margin or no measured spread."""
        known = {k: (self.margins.get(k, float("nan")), spreads.get(k, float("nan")))
                 for k in self.decisive_parts()}
        known = {k: ms for k, ms in known.items() if np.isfinite(ms[0])}
        if not known or not all(np.isfinite(s) for _, s in known.values()):
            return None
        beyond = [m > s for m, s in known.values()]
        return all(beyond) if self.verdict == REPRODUCED else any(beyond)

    @property
    def margin_part(self) -> str:
        """The part whose margin is the verdict's (see margin), or '' when there is none."""
        finite = {k: self.margins.get(k, float("nan")) for k in self.decisive_parts()}
        finite = {k: m for k, m in finite.items() if np.isfinite(m)}
        if not finite or (self.verdict == NOT_REPRODUCED and len(finite) < len(self.decisive_parts())):
            return ""
        pick = min if self.verdict == REPRODUCED else max
        return pick(finite, key=finite.get)

    @property
    def margin(self) -> float:
        """What the verdict turns on: for 'reproduced' the smallest part margin (one part
        turning turns the verdict), for 'not reproduced' the largest margin among the
        failed parts (all of them have to turn); NaN when undecided or unknown."""
        return self.margins[self.margin_part] if self.margin_part else float("nan")


def _gap(a, b):
    """|a - b| relative to the larger magnitude of the two."""
    scale = max(abs(float(a)), abs(float(b)))
    return abs(float(a) - float(b)) / scale if scale > 0 else 0.0


def _extreme_margin(y, target, largest=True):
    """The margin of 'the max (min) of y is at index target': y[target] against the best of
    the others where it holds, the extreme against y[target] where it does not; returned
    with its scale, the larger magnitude of the two numbers (the margin's denominator)."""
    y = np.asarray(y, dtype=float)
    others = np.delete(y, target)
    best = others.max() if largest else others.min()
    holds = y[target] >= best if largest else y[target] <= best
    return _margin_scale(y[target], best if holds else (y.max() if largest else y.min()))


def _monotone_margin(y, increasing):
    """The margin of 'y changes strictly in one direction': the smallest relative step
    where every step goes that way, else the largest relative step that goes the other;
    returned with its scale (as _extreme_margin)."""
    y = np.asarray(y, dtype=float)
    steps = np.diff(y)
    gaps = np.array([_gap(a, b) for a, b in zip(y[:-1], y[1:])])
    wrong = steps <= 0 if increasing else steps >= 0
    i = int(np.flatnonzero(wrong)[np.argmax(gaps[wrong])]) if wrong.any() else int(np.argmin(gaps))
    return _margin_scale(y[i], y[i + 1])


def _margin_scale(a, b):
    return _gap(a, b), max(abs(float(a)), abs(float(b)))


def _split(pairs):
    """{part: (margin, scale)} -> ({part: margin}, {part: scale})."""
    return {k: m for k, (m, _) in pairs.items()}, {k: sc for k, (_, sc) in pairs.items()}


def _sorted(x, *ys):
    x = np.asarray(x, dtype=float)
    order = np.argsort(x, kind="stable")
    return (x[order],) + tuple(np.asarray(y, dtype=float)[order] for y in ys)


def _undecided(x, *ys, need=()):
    """Reason the check cannot be decided (NaNs, too few points, a needed value absent), or ''."""
    if len(x) < 2:
        return "fewer than two points"
    if not all(np.all(np.isfinite(a)) for a in (x,) + ys):
        return "NaN among the numbers"
    missing = [v for v in need if not np.any(np.isclose(x, v, atol=_ATOL_M))]
    return f"no point at {', '.join(f'{v:g}' for v in missing)}" if missing else ""


def _decided(parts, found, pairs=None, quantities=None):
    """A decided Check; pairs: {part: (margin, scale)} (a margin NaN for a part without one)."""
    margins, scales = _split(pairs or {})
    return Check(REPRODUCED if all(parts.values()) else NOT_REPRODUCED, found, parts, margins,
                 dict(quantities or {}), scales)


def _rises(x, y, decreasing=True):
    """'a to b' for each step of x where y fails to decrease (or increase)."""
    bad = np.diff(y) >= 0 if decreasing else np.diff(y) <= 0
    return [f"{x[i]:g} to {x[i + 1]:g}" for i in np.flatnonzero(bad)]


def floating_immersion_check(d1, reflected_height, transmitted_height_1, at=0.10):
    """Conclusion 1: the argmax of the reflected height and the argmin of the transmitted
    fundamental over d1 (m) are both d1 = at (0.10 m)."""
    d1, hr, ht = _sorted(d1, reflected_height, transmitted_height_1)
    reason = _undecided(d1, hr, ht, need=(at,))
    if reason:
        return Check(UNDECIDED, reason)
    d_hr, d_ht = d1[np.argmax(hr)], d1[np.argmin(ht)]
    i = int(np.argmin(np.abs(d1 - at)))
    k_hr, k_ht = f"argmax Hr at d1 = {at:g} m", f"argmin Ht1 at d1 = {at:g} m"
    parts = {k_hr: bool(np.isclose(d_hr, at, atol=_ATOL_M)), k_ht: bool(np.isclose(d_ht, at, atol=_ATOL_M))}
    pairs = {k_hr: _extreme_margin(hr, i), k_ht: _extreme_margin(ht, i, largest=False)}
    return _decided(parts, f"argmax Hr at d1 = {d_hr:g} m, argmin Ht1 at d1 = {d_ht:g} m", pairs,
                    {k_hr: "Hr_cm", k_ht: "Ht1_cm"})


def _rank_correlation(x, y):
    """Spearman rank correlation of y against x (no ties expected)."""
    rx, ry = np.argsort(np.argsort(x)), np.argsort(np.argsort(y))
    return float(np.corrcoef(rx, ry)[0, 1])


def fixed_immersion_check(d1, reflected_height, transmitted_height_1, from_d1=0.02, at=0.0,
                          max_rank_correlation=-0.5):
    """Conclusion 2: for d1 >= from_d1 (0.02 m) the reflected height falls as d1 grows, and
    the argmin of the transmitted fundamental is d1 = at (0).

    "Falls" is read as a trend, as the paper states it ("with the increasing immersion
    depth, the reflected wave height decreases"): the Spearman rank correlation of Hr with
    d1 is at most max_rank_correlation (-0.5) and Hr at the deepest d1 is below Hr at
    from_d1.  The paper's own Table 6 is not strictly monotone (1.48 cm at 10 cm, 2.18 cm
    at 15 cm; rank correlation -0.8), so a strict reading would reject the paper itself."""
    d1, hr, ht = _sorted(d1, reflected_height, transmitted_height_1)
    reason = _undecided(d1, hr, ht, need=(at, from_d1))
    if reason:
        return Check(UNDECIDED, reason)
    deep = d1 >= from_d1 - _ATOL_M
    if deep.sum() < 3:
        return Check(UNDECIDED, f"fewer than three points at d1 >= {from_d1:g} m")
    rho = _rank_correlation(d1[deep], hr[deep])
    falls = rho <= max_rank_correlation and hr[deep][-1] < hr[deep][0]
    d_ht = d1[np.argmin(ht)]
    k_hr, k_ht = f"Hr falls with d1 for d1 >= {from_d1:g} m", f"argmin Ht1 at d1 = {at:g} m"
    parts = {k_hr: bool(falls), k_ht: bool(np.isclose(d_ht, at, atol=_ATOL_M))}
    pairs = {k_hr: (float("nan"), float("nan")),
             k_ht: _extreme_margin(ht, int(np.argmin(np.abs(d1 - at))), largest=False)}
    rises = _rises(d1[deep], hr[deep])
    steps = "strictly" if not rises else f"not strictly (rises from d1 = {'; '.join(rises)} m)"
    return _decided(parts, f"Hr for d1 >= {from_d1:g} m: rank correlation {rho:.2f} (trend needs <= "
                           f"{max_rank_correlation:g}), falls {steps}; argmin Ht1 at d1 = {d_ht:g} m", pairs,
                    {k_ht: "Ht1_cm"})  # the trend has no margin, so no spread to weigh it against


def relative_length_check(relative_length, reflected_height, transmitted_height_1, near=0.4, tol=0.05):
    """Conclusion 3: the argmin of the transmitted fundamental over lf/L is near `near`
    (the study's point closest to it, or within tol of it) and is also the argmax of the
    reflected height."""
    x, hr, ht = _sorted(relative_length, reflected_height, transmitted_height_1)
    reason = _undecided(x, hr, ht)
    if reason:
        return Check(UNDECIDED, reason)
    closest = x[np.argmin(np.abs(x - near))]
    x_ht, x_hr = x[np.argmin(ht)], x[np.argmax(hr)]
    k_ht, k_hr = f"argmin Ht1 near lf/L = {near:g}", "argmax Hr at the argmin of Ht1"
    parts = {k_ht: bool(np.isclose(x_ht, closest) or abs(x_ht - near) <= tol + 1e-12),
             k_hr: bool(np.isclose(x_hr, x_ht))}
    i_ht = int(np.argmin(ht)) if parts[k_ht] else int(np.argmin(np.abs(x - near)))
    pairs = {k_ht: _extreme_margin(ht, i_ht, largest=False), k_hr: _extreme_margin(hr, int(np.argmin(ht)))}
    return _decided(parts, f"argmin Ht1 at lf/L = {x_ht:.3g}, argmax Hr at lf/L = {x_hr:.3g} "
                           f"(study point closest to {near:g}: {closest:.3g})", pairs,
                    {k_ht: "Ht1_cm", k_hr: "Hr_cm"})


def density_check(density, transmitted_height_1, sway_range, roll_range):
    """Conclusion 4: with increasing density the transmitted fundamental decreases strictly
    and the motion ranges (sway_max - sway_min, roll_max - roll_min) increase strictly."""
    rho, ht, sway, roll = _sorted(density, transmitted_height_1, sway_range, roll_range)
    reason = _undecided(rho, ht, sway, roll)
    if reason:
        return Check(UNDECIDED, reason)
    bad = {"Ht1 decreases": _rises(rho, ht),
           "sway range increases": _rises(rho, sway, decreasing=False),
           "roll range increases": _rises(rho, roll, decreasing=False)}
    failed = [f"{k} fails from {', '.join(v)} kg/m3" for k, v in bad.items() if v]
    found = "; ".join(failed) if failed else "Ht1 decreases and both motion ranges increase with density"
    pairs = {"Ht1 decreases": _monotone_margin(ht, increasing=False),
             "sway range increases": _monotone_margin(sway, increasing=True),
             "roll range increases": _monotone_margin(roll, increasing=True)}
    return _decided({k: not v for k, v in bad.items()}, found, pairs,
                    {"Ht1 decreases": "Ht1_cm", "sway range increases": "sway_range_m",
                     "roll range increases": "roll_range_rad"})


# --- conclusions.md ------------------------------------------------------------------------

STATEMENTS = (
    "Floating body: the largest reflected height and the smallest transmitted fundamental occur at d1 = 10 cm.",
    "Fixed body: the reflected height decreases as d1 grows from 2 cm on; the transmitted fundamental "
    "is smallest at d1 = 0.",
    "The transmitted wave is smallest near lf/L = 0.4, where reflection is largest.",
    "The transmitted wave decreases as the body's density increases; motion amplitudes increase with density.",
)
TESTS = (
    "argmax over d1 of reflected_height is d1 = 0.10 m AND argmin over d1 of transmitted_height_1 "
    "is d1 = 0.10 m (floating).",
    "over d1 >= 0.02 m, reflected_height falls as a trend (Spearman rank correlation with d1 at most "
    "-0.5, and Hr at the deepest d1 below Hr at 0.02 m) AND argmin over d1 of transmitted_height_1 is "
    "d1 = 0 (fixed). A trend, not a strict decrease: the paper's own Table 6 rises from 1.48 cm at "
    "10 cm to 2.18 cm at 15 cm, so a strict reading would reject the paper's numbers themselves.",
    "argmin over lf/L of transmitted_height_1 is the study's point closest to 0.4 or lies within 0.05 "
    "of 0.4, AND it is also the argmax of reflected_height.",
    "over increasing density, transmitted_height_1 decreases strictly AND sway_max - sway_min and "
    "roll_max - roll_min increase strictly. The seaward extremes sway_max and roll_max are listed "
    "beside the ranges but do not enter the verdict: the paper does not say which amplitude it means.",
)


SPREAD_TABLE = "tables/run_to_run_spread"


@dataclass(frozen=True)
class PartSpread:
    """The run-to-run spread a part's margin is set against: the largest range (max - min,
    in the quantity's unit) of the part's numbers over the rerun cases of its study and the
    case it is at, and that range as a fraction of the margin's scale (the larger of the two
    numbers the part compares), so that margin and spread are on one scale: the margin
    exceeds the spread when the gap between the two numbers exceeds how far runs moved one."""
    spread: float
    range: float
    case: str
    unit: str


def part_spreads(check, spread, cases) -> dict:
    """part -> PartSpread for each part of a check with a quantity and a margin, from the
    spread frame (None: not measured)."""
    from sphtank.reproduction.spread import QUANTITIES, largest_range

    out = {}
    for part in check.parts:
        q, scale = check.quantities.get(part), check.scales.get(part, float("nan"))
        if not q or not np.isfinite(scale):
            continue
        rng, case = largest_range(spread, q, cases)
        out[part] = PartSpread(rng / scale if scale > 0 else float("nan"), rng, case, QUANTITIES[q][0])
    return out


def _parts_text(check, spreads=None):
    """'part: yes (margin 6.0 %; run-to-run spread 2.1 % at case).' for each part of a check."""
    spreads = spreads or {}

    def margin(k):
        m = check.margins.get(k, float("nan"))
        text = f"margin {100 * m:.1f} %" if np.isfinite(m) else ""
        ps = spreads.get(k)
        if ps is not None and np.isfinite(ps.spread):
            text += (("; " if text else "") + f"runs moved it by up to {ps.range:.3g} {ps.unit} at {ps.case}, "
                     f"{100 * ps.spread:.1f} % on the margin's scale")
        return f" ({text})" if text else ""
    return " ".join(f"{k}: {'yes' if v else 'no'}{margin(k)}." for k, v in check.parts.items())


def _settled_words(settled):
    return {True: "yes", False: "no", None: "not measured"}[settled]


def _settled(check, spreads):
    """check.settled on the parts' PartSpreads (part_spreads)."""
    return check.settled({k: ps.spread for k, ps in spreads.items()})


def _margin_text(check, spreads=None):
    if not np.isfinite(check.margin):
        return ""
    text = (f"**Margin.** The verdict turns on {100 * check.margin:.1f} %: the least relative change of "
            "one number above that would turn it. ")
    settled = _settled(check, spreads or {})
    if settled is None:
        return text + ("The run-to-run spread of the numbers it turns on was not measured for this "
                       f"study (config.yaml spread, {SPREAD_TABLE}), so whether one run a case settles "
                       "it is not known.")
    how = ("every part's margin exceeds" if check.verdict == REPRODUCED else "a failed part's margin exceeds")
    if settled:
        return text + f"One run a case settles it: {how} the run-to-run spread of its numbers ({SPREAD_TABLE})."
    return text + ("One run a case does not settle it: the margin lies within the run-to-run spread of "
                   f"the numbers it turns on ({SPREAD_TABLE}), so a rerun with a numerical change that "
                   "leaves the physics as it is can turn the verdict.")


def _spread_cases_text(spread):
    if spread is None or spread.empty:
        return "No run-to-run spread was measured for this profile (config.yaml spread lists no case)."
    from sphtank.reproduction.spread import run_labels

    runs = run_labels(spread)
    return (f"Rerun: {', '.join(dict.fromkeys(spread.case))} ({len(runs)} runs each: {', '.join(runs)}).")


def _verdict_block(n, check, numbers, paper_lines, spreads=None):
    lines = [f"## {n}. {STATEMENTS[n - 1]}", "", f"**Test.** {TESTS[n - 1]}", "",
             f"**Ours.** {check.found}."]
    if check.parts:
        lines.append(_parts_text(check, spreads))
    lines += ["", numbers.to_markdown(index=False, floatfmt=".4g"), "", "**Paper.** " + " ".join(paper_lines), "",
              f"**Verdict: {check.verdict}.**", ""]
    margin = _margin_text(check, spreads)
    if margin:
        lines += [margin, ""]
    return "\n".join(lines)


def _paper_result(label, check):
    parts = _parts_text(check)
    text = f"{label}: {check.found}. {parts} Under the same check: {_PAPER_WORDS[check.verdict]}."
    if check.verdict == NOT_REPRODUCED:
        text += (f" The paper's own numbers in {label} do not satisfy this test of its conclusion; "
                 "the test is applied to ours unchanged.")
    return text


def paper_checks():
    """The checks of conclusions 1 and 2 on the paper's own numbers: dict label -> Check for
    Table 4 (floating), Table 6 floating and Table 6 fixed."""
    t4, t6 = read_table4(), table6_long()
    fl6, fx6 = t6[t6.structure == "floating"], t6[t6.structure == "fixed"]
    return {
        "Table 4": floating_immersion_check(t4.d1_cm / CM, t4.Hr_cm, t4.Ht1_cm),
        "Table 6 floating": floating_immersion_check(fl6.d1_cm / CM, fl6.Hr_cm, fl6.Ht1_cm),
        "Table 6 fixed": fixed_immersion_check(fx6.d1_cm / CM, fx6.Hr_cm, fx6.Ht1_cm),
    }


def conclusions(immersion, length, density, md_path, spread=None):
    """Test the paper's four conclusions on our studies (and 1-2 on the paper's Tables 4 and 6)
    and write conclusions.md; returns one row per conclusion with both verdicts.  spread: the
    run-to-run spread frame (study.spread.spread_frame) each margin is set against, or None."""
    t4, t6, ln, dn = table4_frame(immersion), table6_frame(immersion), length_frame(length), density_frame(density)
    fx = t6[t6.structure == "fixed"]
    paper = paper_checks()
    checks = (
        floating_immersion_check(t4.d1_cm / CM, t4.sph_Hr_cm, t4.sph_Ht1_cm),
        fixed_immersion_check(fx.d1_cm / CM, fx.sph_Hr_cm, fx.sph_Ht1_cm),
        relative_length_check(ln.relative_length, ln.Hr_cm, ln.Ht1_cm),
        density_check(dn.density_kg_m3, dn.Ht1_cm, dn.sway_range_m, dn.roll_range_rad),
    )
    numbers = (
        t4[["d1_cm", "paper_Hr_cm", "sph_Hr_cm", "paper_Ht1_cm", "sph_Ht1_cm"]]
        .rename(columns=lambda c: c.replace("paper_", "paper_T4_")),
        fx[["d1_cm", "paper_Hr_cm", "sph_Hr_cm", "paper_Ht1_cm", "sph_Ht1_cm"]]
        .rename(columns=lambda c: c.replace("paper_", "paper_T6_fixed_")),
        ln[["relative_length", "body_length_m", "wave_period_s", "Hr_cm", "Ht1_cm"]],
        dn[["density_kg_m3", "Ht1_cm", "sway_range_m", "roll_range_rad", "sway_max_m", "roll_max_rad"]],
    )
    ours = pd.concat([t4[["sph_Hr_cm", "sph_Ht1_cm"]], fx[["sph_Hr_cm", "sph_Ht1_cm"]],
                      ln[["Hr_cm", "Ht1_cm"]].set_axis(["sph_Hr_cm", "sph_Ht1_cm"], axis=1)])
    unsteady = all("steady" in ds and not np.nanmax(np.asarray(ds["steady"].values, dtype=float)) > 0
                   for ds in (immersion, length, density))
    if unsteady or (all(c.verdict == UNDECIDED for c in checks) and not np.isfinite(ours.to_numpy(dtype=float)).any()):
        return _not_judged(immersion, length, density, md_path)
    study_members = (study_cases(_floating(immersion)), study_cases(immersion.sel(structure="fixed")),
                     study_cases(length), study_cases(density))
    spreads = [part_spreads(c, spread, cases) for c, cases in zip(checks, study_members)]

    def decisive_spread(check, ps):  # the spread of the numbers the margin compares
        return 100 * ps[check.margin_part].spread if check.margin_part in ps else float("nan")
    mismatch = paper_floating_mismatch()
    paper_text = (
        [_paper_result("Table 4", paper["Table 4"]), _paper_result("Table 6 floating", paper["Table 6 floating"]),
         _mismatch_text(mismatch) if mismatch else ""],
        [_paper_result("Table 6 fixed", paper["Table 6 fixed"])],
        ["Fig. 12 only; the paper prints no numbers for the relative-length study, so the check "
         "cannot be run on the paper's own results."],
        ["Figs. 14-15 only; the paper prints no numbers for the density study, so the check "
         "cannot be run on the paper's own results."],
    )
    paper_verdicts = (
        "; ".join(f"{k}: {_PAPER_WORDS[paper[k].verdict]}" for k in ("Table 4", "Table 6 floating")),
        f"Table 6 fixed: {_PAPER_WORDS[paper['Table 6 fixed'].verdict]}",
        "no printed numbers", "no printed numbers",
    )
    summary = pd.DataFrame({
        "conclusion": [1, 2, 3, 4],
        "statement": STATEMENTS,
        "test": TESTS,
        "sph_result": [c.found for c in checks],
        "verdict": [c.verdict for c in checks],
        "margin_pct": [100 * c.margin for c in checks],
        "spread_pct": [decisive_spread(c, ps) for c, ps in zip(checks, spreads)],
        "one_run_settles": [_settled_words(_settled(c, ps)) for c, ps in zip(checks, spreads)],
        "paper_result": [" ".join(t for t in p if t) for p in paper_text],
        "paper_verdict": paper_verdicts,
    })
    src = "; ".join(study_source_line(ds) for ds in (immersion, length, density))
    head = (
        "# The paper's conclusions, tested on this reproduction\n\n"
        + "\n\n".join(f"_{study_source_line(ds)}_" for ds in (immersion, length, density)) + "\n\n"
        "Each of the paper's four conclusions (Sec. 5, Conclusions) is turned into a test on the "
        "study datasets (three-gauge Hr, first-harmonic Ht1 at W3; heights in cm). The verdict is "
        f"'{REPRODUCED}' when every part of the test holds on our numbers, '{NOT_REPRODUCED}' when "
        f"one fails, and '{UNDECIDED}' when a number it needs is NaN or a study point is missing "
        "(e.g. a smoke run). Where the paper prints numbers (Tables 4 and 6, for conclusions 1 and 2) "
        "the same test is run on them to show what it demands of the paper itself (conclusion 2 is "
        "read as a trend because the paper's Table 6 is not strictly monotone; see its test). "
        + _spacing_text(immersion) + "\n\n"
        "margin_pct is what each verdict turns on: the gap between the two numbers that decide it, "
        "relative to the larger of them, in % (the least relative change of one of our numbers that "
        "would turn it; see each conclusion's Margin). spread_pct is, on the same scale, how far those "
        "numbers (Hr, Ht1 or a motion range) moved between runs: the largest range max - min measured "
        "by rerunning some of the study's cases with a numerical change that leaves the physics as it "
        f"is ({SPREAD_TABLE}, config.yaml spread; at the study's rerun case where it is largest), over "
        "the same larger number. one_run_settles weighs every part the verdict turns on against its "
        "own spread: yes where the gaps exceed the ranges (every part of 'reproduced', one failed "
        "part of 'not reproduced'), no where they do not (one run a case cannot settle the verdict), "
        "'not measured' where none of the study's cases was rerun. "
        + _spread_cases_text(spread) + "\n\n"
        + summary[["conclusion", "verdict", "margin_pct", "spread_pct", "one_run_settles", "paper_verdict",
                   "sph_result"]]
        .to_markdown(index=False, floatfmt=".3g") + "\n\n")
    body = "\n".join(_verdict_block(n, c, num, p, ps) for n, (c, num, p, ps)
                     in enumerate(zip(checks, numbers, paper_text, spreads), start=1))
    write_text(head + body, md_path)
    summary.attrs["source"] = src
    return summary


NOT_JUDGED = "not judged"


def _not_judged(immersion, length, density, md_path):
    """conclusions.md of a profile whose runs hold no steady waves at the gauges (the smoke
    profile): it says so instead of printing verdicts."""
    profile = immersion.attrs.get("profile", "?")
    duration = _run_duration(immersion)
    text = ("# The paper's conclusions, tested on this reproduction\n\n"
            + "\n\n".join(f"_{study_source_line(ds)}_" for ds in (immersion, length, density)) + "\n\n"
            f"The {profile} profile cannot judge the paper's conclusions: its runs"
            + (f" ({duration:g} s)" if np.isfinite(duration) else "")
            + " end before steady waves reach the gauges, so every reflected and transmitted height "
            "the tests need is missing. It tests the workflow's plumbing; run the quick or the paper "
            "profile to test the conclusions.\n")
    write_text(text, md_path)
    summary = pd.DataFrame({"conclusion": [1, 2, 3, 4], "statement": STATEMENTS, "test": TESTS,
                            "verdict": [NOT_JUDGED] * 4})
    summary.attrs["source"] = "; ".join(study_source_line(ds) for ds in (immersion, length, density))
    return summary


def _run_duration(ds) -> float:
    """The simulated duration of a study's runs from their scene YAML (NaN when unknown)."""
    import yaml

    try:
        text = str(np.atleast_1d(ds["run_scene_yaml"].values).ravel()[0])
        return float(yaml.safe_load(text)["run"]["duration"])
    except (KeyError, TypeError, ValueError, IndexError, AttributeError):
        return float("nan")


__all__ = ["Check", "REPRODUCED", "NOT_REPRODUCED", "UNDECIDED", "NOT_JUDGED", "conclusions",
           "floating_immersion_check", "fixed_immersion_check", "relative_length_check", "density_check",
           "paper_checks"]

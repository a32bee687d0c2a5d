"""REPORT.md (sphtank.reproduction.report) built from the committed outputs at dx = 0.02 m (results/quick, or
results/quick_paper_numerics) into
a temporary folder: every section and table is there, its numbers are the CSVs' numbers, the
run times are the run.nc attributes, no NaN is printed as 'nan' or left unexplained, and no
machine path or internal note gets in. A profile with most of its outputs missing (a smoke
run) still gets a report that names what is missing."""
from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from sphtank.reproduction import paper_tables, report

ROOT = Path(__file__).resolve().parents[2]
# the committed dx = 0.02 m profile: the default numerics' where committed, else the paper numerics'
PROFILE = next((p for p in ("quick", "quick_paper_numerics") if (ROOT / "results" / p / "conclusions.md").is_file()),
               "quick")
QUICK = ROOT / "results" / PROFILE
REPORT_COMMIT = "feedc0ffee0123456789"

pytestmark = pytest.mark.skipif(not (QUICK / "conclusions.md").is_file(), reason="no dx = 0.02 m profile committed here")

SECTIONS = (f"# Reproduction report: profile {PROFILE}", "## Summary", "## The paper's tables beside ours",
            "### Table 2: validation case 2, RMSE against the experiment",
            "### Table 4: floating body against immersion d1", "### Table 5: energy fluxes of the floating body",
            "### Table 6: fixed against floating body", "### Relative-length study", "### Density study",
            "## The paper's conclusions and our verdicts", "### Run-to-run spread", "## Validation errors",
            "### Validation case 1: fixed box against Mei & Black",
            "### Validation case 2: moored submerged box (Peng et al. 2013)",
            "### Dam break front (Koshizuka & Oka 1996)", "### Still water hydrostatics", "## Run times",
            "## Where we disagree with the paper: evidence", "### Resolution and numerics of the committed runs",
            "### The paper's own inconsistencies", "## Consistency of the committed outputs")

# written so that none matches its own source line
FORBIDDEN = (r"/wor[k]/", r"/tm[p]/", r"\.\./shar[e]d", r"NOTE[S]\.md", r"\bsession[s]? \d+")


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    mp = pytest.MonkeyPatch()
    mp.setattr(report, "git_commit", lambda: (REPORT_COMMIT, False))
    out = tmp_path_factory.mktemp("report") / "REPORT.md"
    report.write_report(QUICK, PROFILE, out)
    mp.undo()
    return out, out.read_text()


def section(text, heading):
    """The text under a heading, up to the next heading of the same or a higher level."""
    level = len(heading) - len(heading.lstrip("#"))
    start = text.index(heading)
    nxt = re.search(rf"^#{{1,{level}}} ", text[start + len(heading):], flags=re.MULTILINE)
    return text[start: start + len(heading) + (nxt.start() if nxt else len(text))]


def md_tables(text):
    """Every Markdown table of a text as a DataFrame (numbers parsed, the missing mark as NaN)."""
    tables, block = [], []
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            block.append(line)
        elif block:
            rows = [[c.strip() for c in ln.strip().strip("|").split("|")] for ln in block]
            rows = [r for r in rows if not all(re.fullmatch(r":?-+:?", c) for c in r)]
            frame = pd.DataFrame(rows[1:], columns=rows[0]).replace(report.MISSING, np.nan)
            for col in frame.columns:
                try:
                    frame[col] = pd.to_numeric(frame[col])
                except (ValueError, TypeError):
                    pass
            tables.append(frame)
            block = []
    return tables


def csv(stem, block=0):
    return report.read_csv_tables(QUICK / "tables" / f"{stem}.csv")[1][block]


def test_every_section_and_table_is_present(built):
    _, text = built
    positions = [text.index(h) for h in SECTIONS]
    assert positions == sorted(positions)
    for heading in SECTIONS[3:9]:
        assert md_tables(section(text, heading)), heading


def test_header_names_profile_dx_and_the_commits_of_the_runs_and_the_report(built):
    _, text = built
    head = text[: text.index("## Summary")]
    assert f"Profile: **{PROFILE}**" in head and "dx = 0.02 m" in head
    for run in QUICK.glob("cases/*/run.nc"):
        with xr.open_dataset(run) as ds:
            assert str(ds.attrs["git_commit"])[:10] in head, run.parent.name
            assert float(ds.attrs["dx_m"]) == 0.02
    assert f"This report: commit {REPORT_COMMIT[:10]}" in head
    drawn = re.search(r"table commit ([0-9a-f]{10})", (QUICK / "tables" / "table4_floating_immersion.md").read_text())
    assert drawn and drawn.group(1) in head  # the tables' drawing commit, from their source lines


@pytest.mark.parametrize("heading, stem, key, columns", [
    ("### Table 4", "table4_floating_immersion", "d1_cm", ["paper_Hr_cm", "sph_Hr_cm", "diff_Hr_cm", "sph_Ct1"]),
    ("### Table 5", "table5_energy_flux", "d1_cm", ["paper_E_loss", "sph_E_loss", "diff_E_reflected"]),
    ("### Table 6", "table6_fixed_vs_floating", None, ["sph_Ht1_cm", "diff_Ht2_cm", "theory_K_R", "sph_K_T"]),
    ("### Table 2", "case2_rmse", "quantity", ["paper_rmse", "sph_rmse"]),
    ("### Relative-length study", "table_length_study", "relative_length", ["Hr_cm", "Ht1_cm", "E_loss"]),
])
def test_a_paper_table_holds_the_numbers_of_its_csv(built, heading, stem, key, columns):
    _, text = built
    shown = md_tables(section(text, heading))[0]
    committed = csv(stem)
    assert len(shown) == len(committed)
    for col in columns:
        np.testing.assert_array_equal(shown[col].to_numpy(float), committed[col].to_numpy(float), err_msg=col)
    if key:
        assert list(shown[key]) == list(committed[key])


def test_table2_sets_the_papers_printed_rmse_beside_ours(built):
    _, text = built
    shown = md_tables(section(text, "### Table 2"))[0]
    paper = paper_tables.read("table2_rmse_validation")
    np.testing.assert_array_equal(shown.paper_rmse.to_numpy(float), paper.rmse.to_numpy(float))


def test_density_table_is_the_csv_transposed(built):
    _, text = built
    shown = md_tables(section(text, "### Density study"))[0].set_index("quantity")
    committed = csv("table_density_study")
    for _, row in committed.iterrows():
        col = f"{row.density_kg_m3:g} kg/m3"
        for q in ("Ht1_cm", "sway_range_m", "roll_range_rad", "tension_mean_seaward_N_m"):
            assert shown.loc[q, col] == row[q], (q, col)


def test_validation_tables_hold_the_numbers_of_their_csvs(built):
    _, text = built
    fb = md_tables(section(text, "### Validation case 1"))
    np.testing.assert_array_equal(fb[0].ratio_face_incident.to_numpy(float),
                                  csv("fixed_box_pressure").ratio_face_incident.to_numpy(float))
    np.testing.assert_array_equal(fb[1].sph.to_numpy(float), csv("fixed_box_pressure", 1).sph.to_numpy(float))
    db = md_tables(section(text, "### Dam break front"))[0]
    committed = csv("dam_break_front")
    np.testing.assert_array_equal(db.error_pct.to_numpy(float), committed.error_pct.to_numpy(float))
    mean = committed[committed.compared].error_pct.abs().mean()
    assert f"mean |error| {mean:.3g} %" in section(text, "### Dam break front")
    sw = md_tables(section(text, "### Still water"))[0]
    np.testing.assert_array_equal(sw.sph.to_numpy(float), csv("still_water_hydrostatics").sph.to_numpy(float))
    c2 = md_tables(section(text, "### Validation case 2"))[0]
    np.testing.assert_array_equal(c2.amplitude_1.to_numpy(float), csv("case2_rmse", 1).amplitude_1.to_numpy(float))


def test_run_times_are_the_run_nc_attributes_and_the_benchmarks(built):
    _, text = built
    times = md_tables(section(text, "## Run times"))[0].set_index("case")
    runs = sorted(QUICK.glob("cases/*/run.nc"))
    assert sorted(times.index) == sorted(r.parent.name for r in runs)
    for run in runs:
        with xr.open_dataset(run) as ds:
            attrs = dict(ds.attrs)
        row = times.loc[run.parent.name]
        assert row.wall_s == round(float(attrs["wall_time_s"]), 1), run.parent.name
        assert row.steps == int(attrs["steps"]) and row.particles == int(attrs["particles"])
        assert row.threads == int(attrs["numba_threads"]) and row.cpu == attrs["cpu"]
        bench = pd.read_csv(QUICK / "benchmarks" / "run_case" / f"{run.parent.name}.tsv", sep="\t")
        assert row.benchmark_s == round(float(bench.s.iloc[0]), 1)
    assert report.PAPER_RUN_TIME in text and "7 hours for one 20 s case of about 48k particles on 4 cores" in text


def test_no_nan_is_printed_and_every_missing_cell_is_explained(built):
    _, text = built
    assert not re.search(r"\bnan\b", text), "a NaN printed as 'nan'"
    for line in text.splitlines():
        if re.search(r"\bNaN\b", line):
            assert not line.startswith("|"), line  # only in the prose that explains it
    # every table with a missing mark is followed, before the next table or heading, by its reason
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("|") and f" {report.MISSING} " in line:
            j = i
            while j < len(lines) and lines[j].startswith("|"):
                j += 1
            after = "\n".join(lines[j: j + 3])
            assert after.strip().startswith(report.MISSING) or "no such value" in after or "no benchmark" in after, \
                (line, after)


def test_the_verdicts_are_those_of_conclusions_md(built):
    _, text = built
    part = section(text, "## The paper's conclusions and our verdicts")
    source = (QUICK / "conclusions.md").read_text()
    verdicts = re.findall(r"\*\*Verdict: (.+?)\.\*\*", source)
    statements = re.findall(r"^## \d+\. (.+)$", source, flags=re.MULTILINE)
    assert len(verdicts) == len(statements) == 4
    for number, (verdict, statement) in enumerate(zip(verdicts, statements), start=1):
        block = section(part, f"### Conclusion {number}")
        assert f"Verdict: **{verdict}**" in block and statement in block
    assert "not reproduced" in section(text, "## Where we disagree with the paper: evidence")


def test_evidence_names_the_docs_the_resolution_and_the_numerics_of_the_runs(built):
    import yaml

    _, text = built
    evidence = section(text, "## Where we disagree with the paper: evidence")
    assert "docs/validation.md" in evidence
    numerics = md_tables(section(evidence, "### Resolution and numerics"))[0]
    assert set(numerics.dx_m) == {0.02}
    scene = yaml.safe_load((QUICK / "cases" / "peng2013" / "case.yaml").read_text())
    assert scene["numerics"]["integrator"] in set(numerics.integrator)
    ctrl = scene["wavemaker"]["absorption"].get("controller")
    assert (f"controller {ctrl}" if ctrl else "no `controller` key") in evidence
    assert "5.52, 3.77, 0.42, 0.47" in section(evidence, "### The paper's own inconsistencies")


def test_no_machine_path_or_internal_note(built):
    out, text = built
    for pattern in FORBIDDEN:
        assert not re.search(pattern, text, flags=re.IGNORECASE), pattern
    assert str(out.parent) not in text and str(ROOT) not in text


def test_a_forbidden_string_stops_the_report():
    r = report.Report(QUICK, PROFILE)
    r.add("see " + "NOTES" + ".md")
    with pytest.raises(ValueError, match="must not"):
        r.text()


def test_a_profile_with_most_outputs_missing_still_gets_a_report(tmp_path, monkeypatch):
    monkeypatch.setattr(report, "git_commit", lambda: (REPORT_COMMIT, True))
    results = tmp_path / "results" / "smoke"
    (results / "tables").mkdir(parents=True)
    for stem in ("table4_floating_immersion", "still_water_hydrostatics"):
        shutil.copy(QUICK / "tables" / f"{stem}.csv", results / "tables")
    # a table whose numbers are all missing, as a run without steady waves gives
    text = (QUICK / "tables" / "dam_break_front.csv").read_text()
    (results / "tables" / "dam_break_front.csv").write_text(re.sub(r",[-0-9.]+,(True|False)\n", r",NaN,\1\n", text))
    (results / "conclusions.md").write_text("# The paper's conclusions, tested on this reproduction\n\n"
                                           "The smoke profile's runs hold no steady waves: it cannot judge the "
                                           "paper's conclusions.\n")
    out = report.write_report(results, "smoke", tmp_path / "REPORT.md")
    body = out.read_text()
    assert "cannot judge the paper's conclusions" in body
    assert "`results/smoke/tables/table6_fixed_vs_floating.csv` is missing" in body
    assert "`results/smoke/studies/immersion.nc` is missing" in body
    assert not re.search(r"\bnan\b", body) and str(tmp_path) not in body


def test_the_rule_is_wired_into_the_default_target():
    snakefile = (ROOT / "Snakefile").read_text()
    assert 'include: "workflow/rules/report.smk"' in snakefile
    assert 'f"results/{PROFILE}/REPORT.md"' in snakefile.split("rule all:")[1]
    rule = (ROOT / "workflow" / "rules" / "report.smk").read_text()
    assert "rule write_report:" in rule and "../scripts/write_report.py" in rule

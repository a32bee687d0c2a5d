"""results/<profile>/REPORT.md: the reproduction of one profile against the paper, written
from that profile's committed outputs alone (rule write_report).

What it reads, all under the results directory the rule names (never the repository):

- tables/*.csv, the workflow's tables ('#' lines are their provenance: case, dx, commits;
  blocks separated by a blank line are separate tables);
- tables/*.md, only for the notes under each table (what the paper itself gets wrong);
- conclusions.md, the paper's conclusions tested on the study datasets, and its verdicts;
- studies/*.nc, the study datasets (whether each case held steady waves, its run's wall time);
- cases/<case>/run.nc attributes (commit, dx, wall time, steps, particles, threads, CPU) and
  cases/<case>/case.yaml (the integrator and the absorbing paddle the run stepped with);
- spread/<case>/<replica>/run.nc attributes, the run-to-run spread's reruns;
- benchmarks/**/*.tsv, Snakemake's benchmark of each job (column ``s``), and
  logs/run_case/<case>.log, only for whether a run was resumed from a checkpoint;

and the paper's own tables, package data (sphtank.reproduction.paper_tables).

Every number of the report is one of those files' numbers or is computed from them here
(a mean, a largest value, a ratio). A missing file is named, not fatal: the smoke profile,
whose runs hold no steady waves, gets a report too. The report names files relative to the
repository (results/<profile>/...), never the directory it was read from.

Why one file of about 990 lines: REPORT.md is one document whose sections share the readers of
the committed outputs, the number formatting and the lists of disagreements they fill.
"""
from __future__ import annotations

import io
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from sphtank.output.netcdf import write_text
from sphtank.provenance import git_commit
from sphtank.reproduction import paper_tables

# The paper's run time (its Sec. 4): about 7 hours for one 20 s case of about 48k particles
# on 4 cores.
PAPER_HOURS = 7.0
PAPER_SIMULATED_S = 20.0
PAPER_PARTICLES = 48_000
PAPER_CORES = 4
PAPER_RUN_TIME = (f"{PAPER_HOURS:g} hours for one {PAPER_SIMULATED_S:g} s case of about "
                  f"{PAPER_PARTICLES // 1000}k particles on {PAPER_CORES} cores")

MISSING = "—"  # what a table cell shows where its CSV holds NaN (each such table says why)
DOCS = "docs/validation.md"

# Text the report must never carry: machine paths, paths outside the repository, notes that
# stayed outside it, development sessions (written so that none matches its own source line).
FORBIDDEN = (
    re.compile(r"/wor[k]/"), re.compile(r"/tm[p]/"), re.compile(r"/chec[k]/"),
    re.compile(r"\.\./shar[e]d"), re.compile(r"NOTE[S]\.md"), re.compile(r"stack-note[s]"),
    re.compile(r"\bsession[s]? \d+", re.IGNORECASE),
)

# Sentences of conclusions.md and of the tables' notes that state the paper's own problems.
PAPER_PROBLEM_WORDS = ("inconsistent", "not strictly monotone", "strict reading", "twice",
                       "does not say", "does not state")

TABLE_SPECS = (
    # key, CSV stem, heading, the paper's table it sets beside ours
    ("table2", "case2_rmse", "Table 2: validation case 2, RMSE against the experiment", "table2_rmse_validation"),
    ("table4", "table4_floating_immersion", "Table 4: floating body against immersion d1", "table4_floating_immersion"),
    ("table5", "table5_energy_flux", "Table 5: energy fluxes of the floating body", "table5_energy_flux"),
    ("table6", "table6_fixed_vs_floating", "Table 6: fixed against floating body", "table6_fixed_vs_floating"),
    ("length", "table_length_study", "Relative-length study (Fig. 12; no printed numbers)", "table3_bodies"),
    ("density", "table_density_study", "Density study (Figs. 14-15; no printed numbers)", "table3_bodies"),
)

# Why a table's CSV holds NaN where it does (the report shows MISSING there).
NAN_REASONS = {
    "case2_rmse": "the CSV holds NaN: the RMSE needs the experiment's time series of Peng et al. "
                  "(2013), which are not public (the note column says so)",
    "case2_series": "the CSV holds NaN where a row has no such quantity: a pretension, slack fraction "
                    "or mean less the pretension only for a line, height_1_over_H only for an elevation "
                    "or a motion in m",
    "table6_fixed_vs_floating": "the CSV holds NaN: linear theory (Mei & Black) is for the fixed box "
                                "only, so theory_K_R and theory_K_T of the floating rows are empty",
    "fixed_box_pressure": "the CSV holds NaN: probes 1 and 9 sit at the still water level and dry in "
                          "troughs (dry_fraction), so they are not compared with linear theory",
    "dam_break_front": "the CSV holds NaN: a point outside the run",
}
NAN_DEFAULT = "the CSV holds NaN: no value for this row"

SECTION_DOCS = {
    "case1": f'{DOCS}, "Validation case 1: fixed box against Mei & Black"',
    "case2": f'{DOCS}, "Validation case 2: the moored submerged box of Peng et al. (2013)"',
    "dam_break": f'{DOCS}, "Engine: dam break"',
    "still_water": f'{DOCS}, "Engine: still water"',
    "study": f'{DOCS}, "The parameter study"',
    "conclusions": f'{DOCS}, "The paper\'s conclusions"',
    "spread": f'{DOCS}, "Run-to-run spread"',
}


# ---------------------------------------------------------------------------- reading
def sanitize(text: str) -> str:
    """Text quoted from a committed file, without what the report must not carry (a
    reference to notes kept outside the repository is dropped with its parentheses)."""
    text = re.sub(r"\s*\(\s*NOTE[S]\.md[^)]*\)", "", text)
    text = re.sub(r"NOTE[S]\.md", "the project's notes", text)
    text = re.sub(r"\b[Ss]ession[s]? \d+", "an earlier run", text)
    return text


def read_csv_tables(path: Path) -> tuple[list[str], list[pd.DataFrame]]:
    """('#' comment lines without the '# ', the tables) of a workflow CSV: blocks separated
    by a blank line are separate tables; '# scene:' lines (the run's scene YAML) are left out."""
    comments, body = [], []
    for line in Path(path).read_text().splitlines():
        if line.startswith("#"):
            if not line.startswith("# scene:"):
                comments.append(line[1:].strip())
        else:
            body.append(line)
    blocks = [b for b in re.split(r"\n\s*\n", "\n".join(body)) if b.strip()]
    return comments, [pd.read_csv(io.StringIO(b), comment="#") for b in blocks]


def commits_in(comments) -> dict:
    """{'run': [...], 'table': [...]} commits named in a CSV's source lines."""
    text = " ".join(comments)
    run = sorted(set(m.group(1) + (m.group(2) or "") for m in
                     re.finditer(r"run commit ([0-9a-f]{7,40})( \(dirty\))?", text)))
    table = sorted(set(m.group(2) + (m.group(3) or "") for m in
                       re.finditer(r"(table|figure) commit ([0-9a-f]{7,40})( \(dirty\))?", text)))
    return {"run": run, "table": table}


def markdown_notes(md_path: Path) -> list[str]:
    """The note paragraphs of a workflow table's .md: not its title, source line, tables or
    provenance."""
    if not Path(md_path).is_file():
        return []
    text = Path(md_path).read_text().split("<details>")[0]
    notes = []
    for para in re.split(r"\n\s*\n", text):
        para = para.strip()
        if not para or para.startswith(("#", "|", "_", "<", "```")):
            continue
        notes.append(sanitize(" ".join(para.split())))
    return notes


ABBREVIATIONS = ("Fig.", "Figs.", "Sec.", "Eq.", "e.g.", "i.e.", "cf.", "et al.", "vs.")


def sentences(text: str) -> list[str]:
    """Sentences and, outside parentheses, semicolon-separated clauses, each starting with a
    capital (a full stop after an abbreviation or inside parentheses does not end one)."""
    out, start, depth = [], 0, 0
    for i, ch in enumerate(text):
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth = max(0, depth - 1)
        elif ch in ".;" and depth == 0 and (i + 1 == len(text) or text[i + 1].isspace()):
            if ch == "." and any(text[:i + 1].endswith(a) for a in ABBREVIATIONS):
                continue
            out.append(text[start:i + 1])
            start = i + 1
    out.append(text[start:])
    clean = []
    for s in out:
        s = s.strip()
        if s:
            s = s[0].upper() + s[1:]
            clean.append(s[:-1] + "." if s.endswith(";") else s)
    return clean


def paper_problems(paragraphs) -> list[str]:
    """The sentences that state a problem of the paper itself (PAPER_PROBLEM_WORDS)."""
    out = []
    for para in paragraphs:
        for s in sentences(para):
            if any(w in s for w in PAPER_PROBLEM_WORDS) and s not in out:
                out.append(s)
    return out


def parse_markdown_table(lines) -> pd.DataFrame:
    rows = [[c.strip() for c in line.strip().strip("|").split("|")] for line in lines]
    rows = [r for r in rows if not all(re.fullmatch(r":?-+:?", c) for c in r)]
    frame = pd.DataFrame(rows[1:], columns=rows[0])
    for col in frame.columns:
        try:
            frame[col] = pd.to_numeric(frame[col])
        except (ValueError, TypeError):
            pass
    return frame


def read_conclusions(path: Path) -> dict:
    """conclusions.md as {'summary': DataFrame or None, 'intro': [paragraphs],
    'items': [{number, statement, test, ours, paper, verdict, margin}]}."""
    text = Path(path).read_text()
    parts = re.split(r"^## ", text, flags=re.MULTILINE)
    head, sections = parts[0], parts[1:]
    table_lines, intro = [], []
    for para in re.split(r"\n\s*\n", head):
        para = para.strip()
        if para.startswith("|"):
            table_lines = para.splitlines()
        elif para and not para.startswith(("#", "_")):
            intro.append(sanitize(" ".join(para.split())))
    items = []
    for sec in sections:
        title, _, body = sec.partition("\n")
        m = re.match(r"(\d+)\.\s*(.+)", title.strip())
        item = {"number": int(m.group(1)) if m else None,
                "statement": sanitize(m.group(2) if m else title.strip())}
        for key, label in (("test", "Test"), ("ours", "Ours"), ("paper", "Paper"), ("margin", "Margin")):
            mm = re.search(rf"\*\*{label}\.\*\*\s*(.+?)(?:\n\s*\n|\Z)", body, flags=re.S)
            item[key] = sanitize(" ".join(mm.group(1).split())) if mm else None
        mm = re.search(r"\*\*Verdict: (.+?)\.?\*\*", body)
        item["verdict"] = mm.group(1).strip() if mm else None
        items.append(item)
    return {"summary": parse_markdown_table(table_lines) if table_lines else None,
            "intro": intro, "items": items, "text": text}


def run_attrs(path: Path) -> dict:
    import xarray as xr

    with xr.open_dataset(path, engine="netcdf4") as ds:
        return dict(ds.attrs)


def benchmark_seconds(path: Path) -> float:
    frame = pd.read_csv(path, sep="\t")
    return float(frame["s"].iloc[0]) if "s" in frame and len(frame) else float("nan")


def resumed_at(log: Path) -> float | None:
    """The simulated time a run job resumed from a checkpoint at (its log), or None."""
    if not Path(log).is_file():
        return None
    m = re.search(r"resumed from \S+ at t = ([0-9.]+) s", Path(log).read_text())
    return float(m.group(1)) if m else None


# ---------------------------------------------------------------------------- writing
def table_md(frame: pd.DataFrame, **kwargs) -> str:
    """A DataFrame as a Markdown table, NaN shown as MISSING (never 'nan')."""
    obj = frame.astype(object).where(frame.notna(), None)
    return obj.to_markdown(index=False, missingval=MISSING, **kwargs)


def g(value, digits=3) -> str:
    """A number for the prose (MISSING for NaN)."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        return str(value)
    return MISSING if not math.isfinite(v) else f"{v:.{digits}g}"


def commit_tag(commit, dirty) -> str:
    return f"{str(commit)[:10]}{' (dirty)' if int(dirty or 0) else ''}"


def nan_note(stem: str, frame: pd.DataFrame) -> list[str]:
    if not frame.isna().to_numpy().any():
        return []
    cols = [c for c in frame.columns if frame[c].isna().any()]
    return ["", f"{MISSING} in {', '.join(f'`{c}`' for c in cols)}: {NAN_REASONS.get(stem, NAN_DEFAULT)}."]


class Report:
    """Collects the report's lines and what it found wrong in the committed outputs."""

    def __init__(self, results_dir: Path, profile: str):
        self.dir = Path(results_dir)
        self.profile = profile
        self.rel = f"results/{profile}"
        self.lines: list[str] = []
        self.issues: list[str] = []
        self.paper_problems: list[str] = []
        self.disagreements: list[str] = []
        self.tables: dict = {}
        self.table_comments: dict = {}
        self.passed: list[str] = []

    # helpers
    def add(self, *lines):
        self.lines.extend(lines)

    def para(self, text):
        self.lines.extend([text, ""])

    def path(self, *parts) -> Path:
        return self.dir.joinpath(*parts)

    def name(self, *parts) -> str:
        return "/".join([self.rel, *parts])

    def csv(self, stem):
        """The tables and comments of tables/<stem>.csv (cached), or None where it is missing."""
        if stem not in self.tables:
            p = self.path("tables", f"{stem}.csv")
            if not p.is_file():
                self.tables[stem] = None
                self.issues.append(f"`{self.name('tables', stem + '.csv')}` is missing.")
            else:
                self.table_comments[stem], self.tables[stem] = read_csv_tables(p)
        return self.tables[stem]

    def source(self, stem) -> str:
        c = commits_in(self.table_comments.get(stem, []))
        bits = [f"`{self.name('tables', stem + '.csv')}`"]
        if c["run"]:
            bits.append(f"runs at commit {', '.join(c['run'])}")
        if c["table"]:
            bits.append(f"drawn at commit {', '.join(c['table'])}")
        return "Source: " + "; ".join(bits) + "."

    def missing(self, what):
        self.para(f"_{what} is missing: this profile's workflow has not written it._")

    def notes(self, stem):
        notes = markdown_notes(self.path("tables", f"{stem}.md"))
        self.paper_problems.extend(s for s in paper_problems(notes) if s not in self.paper_problems)
        if notes:
            self.add("<details><summary>The table's notes (tables/" + stem + ".md)</summary>", "")
            for n in notes:
                self.para(n)
            self.add("</details>", "")

    # ------------------------------------------------------------------ the runs
    def collect_runs(self):
        self.runs = {}
        cases = self.path("cases")
        for run in sorted(cases.glob("*/run.nc")) if cases.is_dir() else []:
            case = run.parent.name
            attrs = run_attrs(run)
            yml = run.parent / "case.yaml"
            scene = yaml.safe_load(yml.read_text()) if yml.is_file() else None
            bench = self.path("benchmarks", "run_case", f"{case}.tsv")
            self.runs[case] = {
                "attrs": attrs, "scene": scene,
                "benchmark_s": benchmark_seconds(bench) if bench.is_file() else float("nan"),
                "resumed_at": resumed_at(self.path("logs", "run_case", f"{case}.log")),
            }
            if scene is None:
                self.issues.append(f"`{self.name('cases', case, 'case.yaml')}` is missing.")
            if not bench.is_file():
                self.issues.append(f"`{self.name('benchmarks', 'run_case', case + '.tsv')}` is missing "
                                   "(no Snakemake benchmark of the run).")
        self.replicas = {}
        spread = self.path("spread")
        for run in sorted(spread.glob("*/*/run.nc")) if spread.is_dir() else []:
            case, replica = run.parent.parent.name, run.parent.name
            bench = self.path("benchmarks", "run_replica", case, f"{replica}.tsv")
            self.replicas[(case, replica)] = {
                "attrs": run_attrs(run),
                "benchmark_s": benchmark_seconds(bench) if bench.is_file() else float("nan"),
            }
        if self.replicas and not any(np.isfinite(r["benchmark_s"]) for r in self.replicas.values()):
            self.issues.append(f"The {len(self.replicas)} run-to-run spread reruns under `{self.name('spread')}` "
                               f"have no Snakemake benchmark files (`{self.name('benchmarks', 'run_replica')}/` "
                               "is missing); their run.nc wall times are listed.")
        self.studies = {}
        for study in ("immersion", "length", "density"):
            p = self.path("studies", f"{study}.nc")
            if not p.is_file():
                self.issues.append(f"`{self.name('studies', study + '.nc')}` is missing.")
                continue
            import xarray as xr

            with xr.open_dataset(p, engine="netcdf4") as ds:
                keep = [v for v in ("case", "steady", "run_wall_time_s", "run_git_commit") if v in ds]
                self.studies[study] = {"attrs": dict(ds.attrs),
                                       "frame": ds[keep].to_dataframe().reset_index() if keep else None}

    # ------------------------------------------------------------------ sections
    def header(self):
        runs = self.runs
        self.add(f"# Reproduction report: profile {self.profile}", "")
        self.para(f"Written by the workflow's rule `write_report` (`sphtank.reproduction.report`) from the "
                  f"committed outputs under `{self.rel}/` alone, beside the paper's own tables (package data "
                  "`sphtank/reproduction/paper/*.csv`). Every number below is read from those files or "
                  "computed from them here; the file it comes from is named under each table.")
        dxs = sorted({float(r["attrs"].get("dx_m", float("nan"))) for r in runs.values()})
        by_commit: dict = {}
        for case, r in runs.items():
            by_commit.setdefault(commit_tag(r["attrs"].get("git_commit", "unknown"),
                                            r["attrs"].get("git_dirty", 0)), []).append(case)
        tables = sorted({c for stem in self.table_comments for c in commits_in(self.table_comments[stem])["table"]})
        report_commit, report_dirty = git_commit()
        cpus: dict = {}
        for case, r in runs.items():
            cpus.setdefault(str(r["attrs"].get("cpu", "unknown")), []).append(case)
        table_dx = {stem: sorted({float(m) for m in re.findall(r"dx = ([0-9.]+) m", " ".join(c))})
                    for stem, c in self.table_comments.items()}
        self.add(f"- Profile: **{self.profile}**")
        if dxs:
            self.add(f"- Resolution: dx = {', '.join(f'{d:g}' for d in dxs)} m (the `dx_m` of every run.nc under "
                     f"`{self.rel}/cases/`, {len(runs)} runs)")
        else:
            named = sorted({d for v in table_dx.values() for d in v})
            self.add(f"- Resolution: dx = {', '.join(f'{d:g}' for d in named) or MISSING} m (the tables' source "
                     f"lines; no run.nc under `{self.rel}/cases/`)")
        for stem, values in table_dx.items():
            if dxs and values and set(values) - set(dxs):
                self.issues.append(f"tables/{stem}.csv names dx = {values} m, the runs {dxs} m.")
        if by_commit:
            self.add("- Commits of the runs (run.nc `git_commit`; dirty: the sources differed from it):")
            for tag, cases in sorted(by_commit.items(), key=lambda kv: -len(kv[1])):
                self.add(f"  - {tag}: {len(cases)} run{'s' if len(cases) > 1 else ''} ({self._case_list(cases)})")
        else:
            self.add(f"- Commits of the runs: none (no run.nc under `{self.rel}/cases/`)")
        if tables:
            self.add(f"- Tables drawn at commit {', '.join(tables)} (the tables' source lines)")
        self.add(f"- This report: commit {commit_tag(report_commit, report_dirty)}")
        if cpus:
            self.add("- CPUs of the runs: " + "; ".join(f"{cpu} ({len(c)} runs)" for cpu, c in cpus.items()))
        self.add("")
        if len(dxs) > 1:
            self.issues.append(f"The runs of the profile have different dx: {dxs}.")
        if len(by_commit) > 1:
            self.issues.append(f"The runs come from {len(by_commit)} commits of the solver "
                               f"({', '.join(sorted(by_commit))}); a run is not bit-identical across them.")
        dirty = [tag for tag in by_commit if "dirty" in tag]
        if dirty:
            n = sum(len(by_commit[t]) for t in dirty)
            self.issues.append(f"{n} runs come from a dirty checkout ({', '.join(dirty)}): the sources they ran "
                               "are not exactly a commit.")
        if len(cpus) > 1:
            self.issues.append("The runs were made on different CPUs (" + ", ".join(cpus) + "), so their wall "
                               "times are not strictly comparable with one another.")

    @staticmethod
    def _case_list(cases) -> str:
        study = [c for c in cases if c.startswith("study_")]
        other = [c for c in cases if not c.startswith("study_")]
        bits = other + ([f"{len(study)} study case{'s' if len(study) > 1 else ''}"] if study else [])
        return ", ".join(bits)

    def summary(self, conclusions):
        self.add("## Summary", "")
        items = conclusions["items"] if conclusions else []
        verdicts = [(i["number"], i["verdict"]) for i in items if i["verdict"]]
        if verdicts:
            self.add("- The paper's conclusions: " + "; ".join(f"{n}: {v}" for n, v in verdicts)
                     + " (conclusions.md).")
        elif conclusions:
            self.add("- The paper's conclusions: conclusions.md gives no verdict for this profile "
                     "(see its text below).")
        fb = self.csv("fixed_box_pressure")
        if fb and len(fb) > 1:
            row = _face_row(fb[1])
            if row is not None:
                self.add(f"- Validation case 1: K_R at the seaward face {g(row.sph)} against Mei & Black's "
                         f"{g(row.theory)} (difference {g(row.difference, 2)}); K_T "
                         f"{g(fb[1].sph.iloc[-1])} against {g(fb[1].theory.iloc[-1])}.")
        c2 = self.csv("case2_rmse")
        if c2:
            n = int(c2[0].sph_rmse.notna().sum())
            self.add(f"- Validation case 2: {n} of {len(c2[0])} RMSE values of Table 2 computed"
                     + (" (the experiment's series are not public)." if n == 0 else "."))
        db = self.csv("dam_break_front")
        if db:
            mean, worst, t = _dam_break_errors(db[0])
            self.add(f"- Dam break: mean |error| of the front {g(mean)} %, largest {g(worst)} % at {g(t)} s.")
        sw = self.csv("still_water_hydrostatics")
        if sw:
            t = sw[0]
            self.add(f"- Still water: {int(t.within.astype(bool).sum())} of {len(t)} checks within their bounds.")
        if self.runs:
            wall = np.array([float(r["attrs"].get("wall_time_s", np.nan)) for r in self.runs.values()])
            self.add(f"- Run time: {len(wall)} runs, {g(np.nansum(wall) / 3600)} h of wall time in all; the paper: "
                     f"{PAPER_RUN_TIME}.")
        self.add("")

    def paper_tables(self):
        self.add("## The paper's tables beside ours", "")
        self.para("The paper's numbers (`paper_` columns, or the paper's table beside) are as printed; ours are the "
                  "`sph_` columns; `diff_` = ours - paper. The workflow's CSV is shown as written, less its "
                  "`case` column (the case names are in the provenance lines of the CSV).")
        for key, stem, heading, paper_name in TABLE_SPECS:
            self.add(f"### {heading}", "")
            blocks = self.csv(stem)
            if not blocks:
                self.missing(f"`{self.name('tables', stem + '.csv')}`")
                continue
            frame = blocks[0]
            shown = frame.drop(columns=[c for c in ("case",) if c in frame.columns])
            self.para(self.source(stem))
            if key == "density":  # 25 columns: one row a quantity, one column a density
                t = shown.set_index("density_kg_m3").T.reset_index()
                t.columns = ["quantity"] + [f"{d:g} kg/m3" for d in shown.density_kg_m3]
                self.add(table_md(t))
            else:
                self.add(table_md(shown))
            self.add(*nan_note(stem, shown), "")
            diffs = _diff_summary(frame)
            if diffs is not None:
                self.para("Differences, ours - paper, over the table's rows:")
                self.add(table_md(diffs), "")
            self._check_paper_columns(key, frame, paper_name)
            self.notes(stem)

    def _check_paper_columns(self, key, frame, paper_name):
        """The committed table's paper_ columns against the paper's table shipped with the package."""
        try:
            paper = paper_tables.read(paper_name)
        except (ValueError, FileNotFoundError, OSError) as exc:
            self.issues.append(f"The paper's table {paper_name} cannot be read ({exc}).")
            return
        bad = []
        if key == "table2":
            merged = frame.merge(paper, on="quantity", how="left")
            bad = list(merged.quantity[~np.isclose(merged.paper_rmse, merged.rmse)])
        elif key in ("table4", "table5"):
            merged = frame.merge(paper, on="d1_cm", how="left")
            for col in [c for c in frame.columns if c.startswith("paper_")]:
                q = col[len("paper_"):]
                if q in merged:
                    bad += [f"{col} at d1 = {d:g} cm" for d in merged.d1_cm[~np.isclose(merged[col], merged[q])]]
        elif key == "table6":
            for _, row in frame.iterrows():
                prow = paper[paper.d1_cm == row.d1_cm]
                for col in [c for c in frame.columns if c.startswith("paper_")]:
                    q = f"{row.structure}_{col[len('paper_'):]}"
                    if q in prow and len(prow) and not np.isclose(row[col], prow[q].iloc[0]):
                        bad.append(f"{row.structure} {col} at d1 = {row.d1_cm:g} cm")
        elif key in ("length", "density") and "paper_mass_kg" in frame:
            for _, row in frame.iterrows():
                lf = row.get("body_length_m", 0.63)
                rho = row.get("density_kg_m3", 700)
                prow = paper[np.isclose(paper.length_m, lf) & np.isclose(paper.density_kg_m3, rho)]
                if len(prow) and not np.isclose(row.paper_mass_kg, prow.mass_kg.iloc[0]):
                    bad.append(f"paper_mass_kg at lf = {lf:g} m, {rho:g} kg/m3")
        if bad:
            self.issues.append(f"`{self.name('tables')}` {key}: the paper_ values differ from the paper's table "
                               f"shipped with the package at {', '.join(bad)}.")
        else:
            self.passed.append(f"{key}: the paper's numbers in the committed table equal the paper's table shipped "
                               f"with the package ({paper_name}).")

    def conclusions(self, conclusions):
        self.add("## The paper's conclusions and our verdicts", "")
        if conclusions is None:
            self.missing(f"`{self.name('conclusions.md')}`")
            return
        self.para(f"Source: `{self.name('conclusions.md')}`, which turns each of the paper's conclusions into a test "
                  "on the study datasets and applies the same test to the paper's own tables where it prints "
                  "numbers.")
        self.paper_problems.extend(s for s in paper_problems(conclusions["intro"]) if s not in self.paper_problems)
        summary = conclusions["summary"]
        if summary is not None:
            self.add(table_md(summary), "")
        if not conclusions["items"]:
            for para in conclusions["intro"]:
                self.para("> " + para)
        for item in conclusions["items"]:
            self.add(f"### Conclusion {item['number']}", "", f"> {item['statement']}", "")
            row = None
            if summary is not None and "conclusion" in summary:
                match = summary[summary.conclusion == item["number"]]
                row = match.iloc[0] if len(match) else None
            verdict = item["verdict"] or MISSING
            extra = ""
            if row is not None:
                extra = (f" (margin {g(row.get('margin_pct'))} %, run-to-run spread {g(row.get('spread_pct'))} %, "
                         f"one run a case settles it: {row.get('one_run_settles', MISSING)})")
            self.add(f"- Verdict: **{verdict}**{extra}")
            if item["ours"]:
                self.add(f"- Ours: {item['ours']}")
            if row is not None and "paper_verdict" in row:
                self.add(f"- The paper's own numbers under the same test: {row['paper_verdict']}")
            if item["margin"]:
                self.add(f"- Margin: {item['margin']}")
            self.add("")
            for text in (item["paper"], item["test"]):
                if text:
                    self.paper_problems.extend(s for s in paper_problems([text]) if s not in self.paper_problems)
            if item["verdict"] and item["verdict"] != "reproduced":
                settles = row.get("one_run_settles") if row is not None else None
                self.disagreements.append(
                    f"Conclusion {item['number']} ({item['statement']}): **{item['verdict']}**. Ours: {item['ours']}"
                    + (f" One run a case settles it: {settles}." if settles is not None else "")
                    + f" Evidence: {SECTION_DOCS['conclusions']}.")
        spread = self.csv("run_to_run_spread")
        if spread:
            s = spread[0]
            agg = (s.groupby("quantity", sort=False).spread_pct.agg(["min", "max"]).reset_index()
                   .rename(columns={"min": "smallest_spread_pct", "max": "largest_spread_pct"}))
            self.add("### Run-to-run spread", "")
            self.para(self.source("run_to_run_spread") + f" {s.case.nunique()} cases rerun; spread_pct = "
                      "(max - min) / max |value| over each case's runs. Per quantity, over the cases:")
            self.add(table_md(agg), "")

    def numerics_comparison(self):
        """tables/numerics_comparison (where the profile has a paper-numerics twin): ours with
        the profile's numerics set, ours with the paper's numerics, and the reference."""
        if not self.path("tables", "numerics_comparison.csv").is_file():
            return
        self.add("## Ours with the default numerics, with the paper's numerics, and the paper's", "")
        blocks = self.csv("numerics_comparison")
        self.para(self.source("numerics_comparison") + " `ours`: this profile's runs; `ours_paper_numerics`: the "
                  "same cases at the same resolution with the paper's numerics (empty where that profile has "
                  "no results here); `reference_value`: the paper's, the theory's or the experiment's, as "
                  "`reference` says.")
        if blocks:
            self.add(table_md(blocks[0]), "")

    def validation(self):
        self.add("## Validation errors", "")
        self._validation_case1()
        self._validation_case2()
        self._validation_dam_break()
        self._validation_still_water()

    def _validation_case1(self):
        self.add("### Validation case 1: fixed box against Mei & Black", "")
        fb = self.csv("fixed_box_pressure")
        if not fb:
            self.missing(f"`{self.name('tables', 'fixed_box_pressure.csv')}`")
        else:
            probes = fb[0]
            first = self.table_comments["fixed_box_pressure"][0] if self.table_comments["fixed_box_pressure"] else ""
            self.para(self.source("fixed_box_pressure") + (" " + sanitize(first.split(";", 1)[1].strip()) + "."
                                                           if ";" in first else ""))
            cols = [c for c in ("probe", "sph_amplitude_Pa", "theory_amplitude_Pa", "ratio", "ratio_face_incident",
                                "phase_error_rad", "dry_fraction", "error_pct", "error_face_incident_pct")
                    if c in probes]
            self.add(table_md(probes[cols]), *nan_note("fixed_box_pressure", probes[cols]), "")
            below = probes.y_rel_m < 0 if "y_rel_m" in probes else probes.dry_fraction == 0
            wet = probes[below & probes.error_face_incident_pct.notna()]
            if len(wet):
                k = wet.error_face_incident_pct.abs().idxmax()
                j = wet.error_pct.abs().idxmax()
                self.para(f"Over the {len(wet)} probes below the still water level ({', '.join(wet.probe)}; the table's "
                          "notes leave those at it out, as not comparable with linear theory): the largest |error| is "
                          f"{g(abs(wet.error_face_incident_pct[k]))} % ({wet.probe[k]}) for the incident wave at the "
                          f"seaward face and {g(abs(wet.error_pct[j]))} % ({wet.probe[j]}) for the incident separated "
                          f"at U1-U2; mean |error| {g(wet.error_face_incident_pct.abs().mean())} % and "
                          f"{g(wet.error_pct.abs().mean())} %.")
            if len(fb) > 1:
                self.add(table_md(fb[1]), "")
                row = _face_row(fb[1])
                if row is not None and abs(row.difference) > 0.02:
                    self.disagreements.append(
                        f"Validation case 1: {row.quantity} is {g(row.sph)} against Mei & Black's {g(row.theory)} "
                        f"({g(row.difference, 2)}). Evidence: {SECTION_DOCS['case1']}.")
            self.notes("fixed_box_pressure")

    def _validation_case2(self):
        self.add("### Validation case 2: moored submerged box (Peng et al. 2013)", "")
        c2 = self.csv("case2_rmse")
        if not c2:
            self.missing(f"`{self.name('tables', 'case2_rmse.csv')}`")
        else:
            t = c2[0]
            n = int(t.sph_rmse.notna().sum())
            notes = sorted(set(str(x) for x in t.get("note", pd.Series(dtype=str)).dropna()))
            self.para(self.source("case2_rmse") + f" {n} of {len(t)} RMSE values against the experiment are "
                      f"computed{(' (' + '; '.join(notes) + ')') if notes else ''}; Table 2 above sets the "
                      "paper's beside them.")
            if n == 0:
                self.disagreements.append(
                    "Validation case 2: the paper's Table 2 (RMSE against the experiment) cannot be checked: "
                    f"{'; '.join(notes) or 'no RMSE computed'}. Evidence: {SECTION_DOCS['case2']}.")
            if len(c2) > 1:
                self.para("What SPH gives over the window (no experiment needed):")
                other = c2[1].drop(columns=[c for c in ("note",) if c in c2[1] and c2[1][c].isna().all()])
                self.add(table_md(other), *nan_note("case2_series", other), "")
        # dam break

    def _validation_dam_break(self):
        self.add("### Dam break front (Koshizuka & Oka 1996)", "")
        db = self.csv("dam_break_front")
        if not db:
            self.missing(f"`{self.name('tables', 'dam_break_front.csv')}`")
        else:
            t = db[0]
            self.para(self.source("dam_break_front"))
            self.add(table_md(t), *nan_note("dam_break_front", t), "")
            mean, worst, when = _dam_break_errors(t)
            comments = " ".join(self.table_comments["dam_break_front"])
            bound = re.search(r"within (\d+(?:\.\d+)?) %", comments)
            stated = re.search(r"mean \|error\| ([0-9.]+) %", comments)
            self.para(f"Over the {int(t.compared.astype(bool).sum())} compared points: mean |error| {g(mean)} %, "
                      f"largest {g(worst)} % at {g(when)} s"
                      + (f"; the bound the project set is {bound.group(1)} %." if bound else "."))
            if stated and abs(float(stated.group(1)) - mean) > 0.01:
                self.issues.append(f"dam_break_front.csv states a mean |error| of {stated.group(1)} % but its rows give "
                                   f"{g(mean, 4)} %.")
            if bound and mean > float(bound.group(1)):
                self.disagreements.append(
                    f"Dam break: mean |error| of the front {g(mean)} % (largest {g(worst)} % at {g(when)} s) against a "
                    f"bound of {bound.group(1)} %. Evidence: {SECTION_DOCS['dam_break']}.")
        # still water

    def _validation_still_water(self):
        self.add("### Still water hydrostatics", "")
        sw = self.csv("still_water_hydrostatics")
        if not sw:
            self.missing(f"`{self.name('tables', 'still_water_hydrostatics.csv')}`")
        else:
            t = sw[0]
            self.para(self.source("still_water_hydrostatics"))
            self.add(table_md(t), *nan_note("still_water_hydrostatics", t), "")
            within = t.within.astype(bool)
            self.para(f"{int(within.sum())} of {len(t)} checks within their bounds.")
            for _, row in t[~within].iterrows():
                self.disagreements.append(f"Still water: {row.check} is {g(row.sph)} {row.unit}, bound {g(row.bound)}. "
                                          f"Evidence: {SECTION_DOCS['still_water']}.")

    def run_times(self):
        self.add("## Run times", "")
        self.para(f"Wall time of each run on the machine that made it (run.nc `wall_time_s`) and Snakemake's "
                  f"benchmark of its job (`{self.rel}/benchmarks/run_case/<case>.tsv`, column `s`), against the "
                  f"paper's figure: {PAPER_RUN_TIME} (7 h = 25200 s). `h per 20 s` scales the wall time to 20 s of "
                  "simulated time; `paper / ours` is the paper's 7 h over that.")
        rows = []
        for case, r in self.runs.items():
            a = r["attrs"]
            wall = float(a.get("wall_time_s", np.nan))
            sim = float(a.get("simulated_time_s", np.nan))
            per20 = wall / 3600 * PAPER_SIMULATED_S / sim if sim > 0 else np.nan
            rows.append({"case": case, "particles": a.get("particles"), "simulated_s": sim,
                         "steps": a.get("steps"), "threads": a.get("numba_threads"), "cpu": a.get("cpu"),
                         "wall_s": round(wall, 1), "benchmark_s": round(r["benchmark_s"], 1),
                         "wall_h": round(wall / 3600, 3), "h_per_20_s": round(per20, 3),
                         "paper_over_ours": round(PAPER_HOURS / per20, 1) if per20 > 0 else np.nan})
            bench = r["benchmark_s"]
            if np.isfinite(bench) and abs(bench - wall) > max(0.05 * wall, 10.0):
                why = (f"the run was resumed from a checkpoint at t = {r['resumed_at']:g} s (its log), so the "
                       "benchmark times the last job only" if r["resumed_at"] is not None and bench < wall else
                       "the two do not time the same job")
                self.issues.append(f"{case}: the benchmark ({bench:.1f} s) and run.nc's wall time ({wall:.1f} s) "
                                   f"differ: {why}.")
        if not rows:
            self.missing(f"Every `{self.rel}/cases/*/run.nc`")
            return
        frame = pd.DataFrame(rows)
        self.add(table_md(frame), "")
        nan_cols = [c for c in ("benchmark_s", "particles", "steps") if frame[c].isna().any()]
        if nan_cols:
            self.para(f"{MISSING}: no such value in the committed files (a benchmark file or run.nc attribute is missing).")
        total = float(np.nansum([float(r["attrs"].get("wall_time_s", np.nan)) for r in self.runs.values()]))
        self.para(f"In all: {len(frame)} runs, {total:.0f} s = {total / 3600:.2f} h of wall time.")
        # the paper's case: about 48k particles (within 20 %), 20 s simulated if one such run has it
        near = frame.assign(off=(frame.particles.astype(float) / PAPER_PARTICLES - 1).abs(),
                            far=lambda f: f.off > 0.2, sim_off=(frame.simulated_s - PAPER_SIMULATED_S).abs())
        best = near.sort_values(["far", "sim_off", "off"]).iloc[0]
        if best.far:
            best = near.sort_values("off").iloc[0]
        if best.off <= 0.2:
            self.para(f"The run nearest the paper's ({best.case}: {int(best.particles)} particles, {g(best.simulated_s)} s "
                      f"simulated on {best.threads} threads of {best.cpu}) took {best.wall_s:g} s = {best.wall_h:g} h "
                      f"against the paper's {PAPER_HOURS:g} h on {PAPER_CORES} cores: {g(best.paper_over_ours)} times "
                      "faster.")
        else:
            self.para(f"No run of this profile has about {PAPER_PARTICLES // 1000}k particles (the nearest, {best.case}, "
                      f"has {int(best.particles)}); the paper profile, at the paper's resolution, is the one to set beside "
                      "the paper's run time.")
        if self.replicas:
            rrows = []
            for (case, replica), r in self.replicas.items():
                a = r["attrs"]
                rrows.append({"case": case, "replica": replica, "particles": a.get("particles"),
                              "simulated_s": float(a.get("simulated_time_s", np.nan)), "steps": a.get("steps"),
                              "threads": a.get("numba_threads"), "cpu": a.get("cpu"),
                              "wall_s": round(float(a.get("wall_time_s", np.nan)), 1),
                              "benchmark_s": round(r["benchmark_s"], 1)})
            rf = pd.DataFrame(rrows)
            self.para(f"The run-to-run spread's reruns (`{self.rel}/spread/<case>/<replica>/run.nc`, benchmarks under "
                      f"`{self.rel}/benchmarks/run_replica/`):")
            self.add(table_md(rf), "")
            if rf.benchmark_s.isna().any():
                self.para(f"{MISSING}: no benchmark file for that rerun in the committed files.")
        bench_dir = self.path("benchmarks")
        others = []
        for p in sorted(bench_dir.rglob("*.tsv")) if bench_dir.is_dir() else []:
            rel = p.relative_to(bench_dir).as_posix()
            if rel.startswith(("run_case/", "run_replica/")):
                continue
            others.append({"job": rel[:-4], "benchmark_s": round(benchmark_seconds(p), 1)})
        if others:
            self.para(f"The other jobs' benchmarks (`{self.rel}/benchmarks/`: the wave calibrations and the rest):")
            self.add(table_md(pd.DataFrame(others)), "")

    def evidence(self):
        self.add("## Where we disagree with the paper: evidence", "")
        self.para(f"Each point names the committed numbers it rests on and where the evidence is "
                  f"(`{DOCS}`, the section named).")
        for s in self._table_disagreements():
            self.disagreements.append(s)
        if self.disagreements:
            for d in self.disagreements:
                self.add(f"- {d}")
            self.add("")
        else:
            self.para("No disagreement found in the committed outputs.")
        self.add("### Resolution and numerics of the committed runs", "")
        groups: dict = {}
        for case, r in self.runs.items():
            key = _numerics_key(r["scene"], r["attrs"])
            groups.setdefault(key, []).append(case)
        rows = [{"runs": self._case_list(cases), "dx_m": k[0], "integrator": k[1], "absorption": k[2]}
                for k, cases in groups.items()]
        if rows:
            self.add(table_md(pd.DataFrame(rows)), "")
        self.para(f"From each run's case.yaml (`numerics.integrator`, `wavemaker.absorption`) and run.nc (`dx_m`). An "
                  "absorbing paddle whose case.yaml names no `controller` was written before that key existed: the plain "
                  f"form. `{DOCS}` (its introduction) says which numerics the current scenes use instead and that a "
                  "rerun with them moves these numbers.")
        self.add("### The paper's own inconsistencies", "")
        problems = list(self.paper_problems)
        computed = _paper_table4_vs_table6()
        if computed:  # the same fact, computed from the paper's tables, replaces its quotations
            problems = [computed] + [p for p in problems if "floating row" not in p]
        if problems:
            for p in problems:
                self.add(f"- {p}")
            self.add("")
        else:
            self.para("None stated in conclusions.md or the tables' notes.")

    def _table_disagreements(self):
        out = []
        for key, stem, heading, _ in TABLE_SPECS[1:4]:
            blocks = self.tables.get(stem)
            if not blocks:
                continue
            diffs = _diff_summary(blocks[0])
            if diffs is None:
                continue
            worst = diffs.iloc[diffs.largest_abs_diff_pct_of_paper.fillna(0).to_numpy().argmax()]
            each = "; ".join(f"{r['quantity']} {g(r['mean_abs_diff'])}" for _, r in diffs.iterrows())
            out.append(f"{heading.split(':')[0]}: ours depart from the paper's most in {worst['quantity']}, by "
                       f"{g(worst['largest_abs_diff'])} ({g(worst['largest_abs_diff_pct_of_paper'])} % of the paper's "
                       f"value) at {worst['where']}; mean |diff| per quantity: {each}. "
                       f"Evidence: {SECTION_DOCS['study']}.")
        return out

    def consistency(self):
        self.add("## Consistency of the committed outputs", "")
        for study, s in self.studies.items():
            f = s["frame"]
            if f is None:
                continue
            if "steady" in f:
                unsteady = f[~f.steady.astype(bool)]
                if len(unsteady):
                    self.issues.append(f"studies/{study}.nc: {len(unsteady)} case(s) did not hold steady waves "
                                       f"({', '.join(map(str, unsteady.case))}).")
                else:
                    self.passed.append(f"studies/{study}.nc: all {len(f)} cases held steady waves.")
            if "run_wall_time_s" in f and "case" in f:
                agree = 0
                for _, row in f.iterrows():
                    r = self.runs.get(str(row.case))
                    if r is None:
                        self.issues.append(f"studies/{study}.nc names {row.case}, which has no run.nc.")
                    elif not np.isclose(float(row.run_wall_time_s), float(r["attrs"].get("wall_time_s", np.nan)),
                                        rtol=1e-6):
                        self.issues.append(f"studies/{study}.nc holds a wall time of {float(row.run_wall_time_s):.1f} s "
                                           f"for {row.case}, its run.nc {float(r['attrs']['wall_time_s']):.1f} s.")
                    else:
                        agree += 1
                if agree == len(f):
                    self.passed.append(f"studies/{study}.nc: the wall times of its {agree} runs equal their run.nc's.")
            if s["attrs"].get("profile") not in (None, self.profile):
                self.issues.append(f"studies/{study}.nc says profile {s['attrs'].get('profile')}.")
        for stem, blocks in self.tables.items():
            if blocks is None:
                continue
            md = self.path("tables", stem + ".md")
            if md.is_file() and re.search(r"NOTE[S]\.md", md.read_text()):
                self.issues.append(f"`{self.name('tables', stem + '.md')}` cites notes kept outside the repository "
                                   "(left out of this report).")
        self.para("What does not agree, or is missing:" if self.issues else "Nothing found missing or in disagreement.")
        for i in dict.fromkeys(self.issues):
            self.add(f"- {i}")
        self.add("")
        if self.passed:
            self.para("What was checked and agrees:")
            for p in dict.fromkeys(self.passed):
                self.add(f"- {p}")
            self.add("")

    def text(self) -> str:
        text = "\n".join(self.lines).rstrip() + "\n"
        text = re.sub(r"\n{3,}", "\n\n", text)
        for pattern in FORBIDDEN:
            found = pattern.search(text)
            if found:
                raise ValueError(f"REPORT.md would carry {found.group(0)!r}, which it must not")
        return text


def _face_row(frame):
    """Case 1's K_R at the seaward face with the tank's decay (else without), as a row."""
    rows = frame[frame.quantity.str.contains("K_R at the seaward face", regex=False)]
    if not len(rows):
        return None
    decay = rows[rows.quantity.str.contains("decay") & ~rows.quantity.str.contains("no decay")]
    return (decay if len(decay) else rows).iloc[-1]


def _dam_break_errors(frame):
    comp = frame[frame.compared.astype(bool) & frame.error_pct.notna()]
    if not len(comp):
        return float("nan"), float("nan"), float("nan")
    k = comp.error_pct.abs().idxmax()
    return float(comp.error_pct.abs().mean()), float(abs(comp.error_pct[k])), float(comp.time_s[k])


def _diff_summary(frame):
    """Per diff_ column: mean |diff|, the largest |diff|, where, and what share of the paper's value."""
    cols = [c for c in frame.columns if c.startswith("diff_")]
    if not cols:
        return None
    rows = []
    for col in cols:
        q = col[len("diff_"):]
        d = frame[col].astype(float)
        if d.notna().sum() == 0:
            continue
        k = d.abs().idxmax()
        where = f"d1 = {frame.d1_cm[k]:g} cm" if "d1_cm" in frame else str(k)
        if "structure" in frame:
            where = f"{frame.structure[k]}, {where}"
        paper = frame.get(f"paper_{q}")
        pct = abs(d[k]) / abs(paper[k]) * 100 if paper is not None and paper[k] else float("nan")
        rows.append({"quantity": q, "mean_abs_diff": round(float(d.abs().mean()), 4),
                     "largest_abs_diff": round(float(abs(d[k])), 4), "where": where,
                     "largest_abs_diff_pct_of_paper": round(float(pct), 1)})
    return pd.DataFrame(rows)


def _numerics_key(scene, attrs):
    dx = attrs.get("dx_m")
    if scene is None:
        return (dx, attrs.get("integrator", MISSING), "case.yaml missing")
    integ = (scene.get("numerics") or {}).get("integrator", attrs.get("integrator", MISSING))
    wm = scene.get("wavemaker")
    if not wm:
        absorption = "no wavemaker"
    else:
        ab = wm.get("absorption") or {}
        if not ab.get("enabled"):
            absorption = "off"
        else:
            ctrl = ab.get("controller")
            absorption = (f"on, controller {ctrl}" if ctrl else "on, no `controller` key (the plain form)")
            absorption += "".join(f", {k} {ab[k]}" for k in ("gain", "gauge_offset") if k in ab)
    return (dx, integ, absorption)


def _paper_table4_vs_table6():
    """Where the paper's Table 4 and Table 6's floating rows differ (both package data)."""
    try:
        t4 = paper_tables.read("table4_floating_immersion")
        t6 = paper_tables.read("table6_fixed_vs_floating")
    except (ValueError, FileNotFoundError, OSError):
        return None
    rows = []
    for _, r4 in t4.iterrows():
        r6 = t6[t6.d1_cm == r4.d1_cm]
        if not len(r6):
            continue
        r6 = r6.iloc[0]
        qs = ("Hr_cm", "Ht1_cm", "Ht2_cm", "Ct1")
        if any(not np.isclose(r4[q], r6[f"floating_{q}"]) for q in qs):
            four = ", ".join(f"{r4[q]:g}" for q in qs)
            six = ", ".join(f"{r6['floating_' + q]:g}" for q in qs)
            rows.append(f"d1 = {r4.d1_cm:g} cm: Table 4 ({four}) against Table 6 ({six})")
    if not rows:
        return None
    return ("The paper's Table 4 and the floating rows of its Table 6, the same runs, differ (Hr, Ht1, Ht2 in cm, Ct1; "
            "from the paper's tables shipped with the package): " + "; ".join(rows) + ".")


def build_report(results_dir: Path, profile: str) -> str:
    """The text of REPORT.md for the outputs under results_dir (results/<profile>)."""
    r = Report(results_dir, profile)
    r.collect_runs()
    conclusions_path = r.path("conclusions.md")
    conclusions = read_conclusions(conclusions_path) if conclusions_path.is_file() else None
    if conclusions is None:
        r.issues.append(f"`{r.name('conclusions.md')}` is missing.")
    # read every table first, so that the header names the commits that drew them
    for _, stem, _, _ in TABLE_SPECS:
        r.csv(stem)
    for stem in ("fixed_box_pressure", "dam_break_front", "still_water_hydrostatics", "run_to_run_spread"):
        r.csv(stem)
    r.header()
    r.summary(conclusions)
    r.paper_tables()
    r.numerics_comparison()
    r.conclusions(conclusions)
    r.validation()
    r.run_times()
    r.evidence()
    r.consistency()
    return r.text()


def write_report(results_dir: Path, profile: str, out: Path) -> Path:
    """Write REPORT.md (out) for the outputs under results_dir."""
    return write_text(build_report(Path(results_dir), profile), out)


__all__ = ["build_report", "write_report", "read_csv_tables", "read_conclusions", "PAPER_RUN_TIME"]

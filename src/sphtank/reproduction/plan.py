"""The workflow's plan: which cases a profile runs, with which scene overrides and inputs,
the run-to-run spread's replicas and the benchmark's runs, all from config/config.yaml.

The Snakemake rules (workflow/rules/*.smk) only wire files to these answers and to the
library's calls; what a case is lives here, where it is tested. Paths are relative to the
workflow's directory, which the workflow passes in (`root`); nothing here finds the
repository by itself.
"""
from __future__ import annotations

import hashlib
import re
import warnings
from pathlib import Path

from sphtank.benchmarks import accuracy
from sphtank.reproduction import cases as study_cases
from sphtank.reproduction.spread import OWN_RUN
from sphtank.scenes import SceneError, load, merge, read_yaml

# the packages whose code decides what a run writes: an edit there reruns the cases
SOLVER_PACKAGES = ("scenes", "solver", "simulation", "output", "theory")
SOLVER_MODULES = ("provenance.py",)
# the numerics set of a profile that names none (config numerics_sets)
DEFAULT_SET = "default"
# a profile's keys that are not scene overrides
PROFILE_KEYS = ("numerics_set", "paper_numerics_profile")
# validation case 3's scene (config sundsdal2025), and its cases' name prefixes
SUNDSDAL_BASE = "config/cases/sundsdal2025.yaml"
SUNDSDAL_BODY, SUNDSDAL_EMPTY = "sundsdal_", "sundsdal_empty_"
# the empty-flume runs' gauge at the model's centre (the incident crest's phase and amplitude)
SUNDSDAL_CENTRE_GAUGE = "centre"


def solver_hash(package: Path) -> str:
    """Content hash (16 hex digits) of the packages that decide what a run writes
    (SOLVER_PACKAGES, SOLVER_MODULES) under the installed package folder `package`: an edit
    of the solver reruns the cases, one of the analysis, the reproduction's tables and
    figures, the benchmarks or the command line does not (Snakemake does not track the
    modules a script imports)."""
    h = hashlib.sha256()
    for name in SOLVER_PACKAGES:
        folder = package / name
        for p in sorted(folder.rglob("*.py")) + sorted(folder.rglob("*.yaml")):
            h.update(str(p.relative_to(package)).encode())
            h.update(p.read_bytes())
    for name in SOLVER_MODULES:
        h.update((package / name).read_bytes())
    return h.hexdigest()[:16]


def case_pattern(cases, exclude=False) -> str:
    """A wildcard constraint matching exactly the given case names (or all others); the case
    wildcard is always followed by '/' in the rules' paths."""
    names = "|".join(re.escape(c) for c in sorted(cases)) or "(?!)"
    return f"(?!(?:{names})/)[^/]+" if exclude else f"(?:{names})"


class Plan:
    """The cases of a workflow run. config: the workflow's config dict; root: its directory
    (the scene files are under root/config/cases)."""

    def __init__(self, config: dict, root: Path | str = "."):
        self.config = config
        self.root = Path(root)
        self.profile = config["profile"]
        if self.profile not in config["profiles"]:
            raise ValueError(f"config profile = {self.profile!r}: must be one of {', '.join(config['profiles'])}")
        self.numerics_set(self.profile)
        self.paper_numerics_profile(self.profile)
        self.study = config.get("study")
        self.study_cases = study_cases.study_cases(self.study) if self.study else {}
        self.study_members = study_cases.study_members(self.study) if self.study else {}
        self.study_base = f"config/cases/{self.study['base']}.yaml" if self.study else None
        self.study_base_doc = read_yaml((self.root / self.study_base).read_text()) if self.study else None
        self.spread = config.get("spread") or {"replicas": {}, "cases": {}}
        sets = config.get("numerics_sets") or {DEFAULT_SET: {}}
        unknown = [s for s in (self.spread.get("set_replicas") or {}) if s not in sets]
        if unknown:
            raise ValueError(f"config spread.set_replicas: {', '.join(map(repr, unknown))} not a numerics set; "
                             f"valid: {', '.join(sets)} (config numerics_sets)")
        self.sundsdal_cases, self.sundsdal_pairs = self._sundsdal_cases()

    # ------------------------------------------------------------------ numerics
    def numerics_set(self, profile: str) -> str:
        """The name of the numerics set a profile runs (its `numerics_set`, default
        DEFAULT_SET), checked against config numerics_sets."""
        name = self.config["profiles"][profile].get("numerics_set", DEFAULT_SET)
        sets = self.config.get("numerics_sets") or {DEFAULT_SET: {}}
        if name not in sets:
            raise ValueError(f"config profiles.{profile}.numerics_set = {name!r}: must be one of "
                             f"{', '.join(sets)} (config numerics_sets)")
        return name

    def set_numerics(self, profile: str) -> dict:
        """The `numerics` overrides of the profile's numerics set (on every case file)."""
        return dict((self.config.get("numerics_sets") or {}).get(self.numerics_set(profile)) or {})

    def profile_overrides(self, profile: str) -> dict:
        """The profile's own scene overrides (its entry less PROFILE_KEYS)."""
        return {k: v for k, v in self.config["profiles"][profile].items() if k not in PROFILE_KEYS}

    def paper_numerics_profile(self, profile: str) -> str | None:
        """The profile whose tables go beside this one's in tables/numerics_comparison (its
        `paper_numerics_profile`), checked to be a profile; None where it names none."""
        twin = self.config["profiles"][profile].get("paper_numerics_profile")
        if twin is not None and twin not in self.config["profiles"]:
            raise ValueError(f"config profiles.{profile}.paper_numerics_profile = {twin!r}: must be one of "
                             f"{', '.join(self.config['profiles'])}")
        return twin

    def profile_numerics(self, profile: str) -> dict:
        """The numerics a profile puts on a scene: its set's, then its own (the calibration's)."""
        return merge(self.set_numerics(profile), self.profile_overrides(profile).get("numerics", {}))

    # ------------------------------------------------------------------ cases
    def _sundsdal_cases(self) -> dict:
        """({case: scene overrides}, [(body case, empty case, run)]) of validation case 3
        (config sundsdal2025): sundsdal_<run> for each body run, at its measured period and the
        incident height its empty flume measured at the model's centre, long enough for the
        laboratory's window; sundsdal_empty_<run> for each empty-flume run, the same wave
        without the section, a gauge at its centre."""
        cfg = self.config.get("sundsdal2025")
        if not cfg:
            return {}, []
        from sphtank.analysis.sundsdal import read_csv

        rows = {r["run"]: r for r in read_csv(self.root / cfg["reference"] / "body_runs.csv")}
        base = read_yaml((self.root / SUNDSDAL_BASE).read_text())
        out, empties, pairs = {}, {}, []
        for run in cfg["runs"]:
            if run not in rows:
                raise ValueError(f"config sundsdal2025.runs: {run!r} is not a run of "
                                 f"{cfg['reference']}/body_runs.csv ({', '.join(rows)})")
            r = rows[run]
            wave = {"wavemaker": {"wave_period": float(r["T_meas_s"]), "wave_height": float(r["H_inc_m"])}}
            duration = round(float(r["win_end_rel_t0_s"]) + 0.1, 3)
            out[SUNDSDAL_BODY + run] = merge(wave, {
                "name": SUNDSDAL_BODY + run, "run": {"duration": duration},
                "description": f"Sundsdal et al. (2025) run {run}: T = {r['T_meas_s']:.4f} s, H = {r['H_inc_m']:.4f} m"})
            empty = SUNDSDAL_EMPTY + r["empty_run"]
            centre = float(base["bodies"][0]["center"][0])
            out[empty] = merge(wave, {
                "name": empty, "bodies": [],
                "gauges": [*base["gauges"], {"name": SUNDSDAL_CENTRE_GAUGE, "x": centre}],
                "run": {"duration": max(duration, empties.get(empty, 0.0))},
                "description": f"Sundsdal et al. (2025) empty flume {r['empty_run']}"})
            empties[empty] = out[empty]["run"]["duration"]
            pairs.append((SUNDSDAL_BODY + run, empty, run))
        return out, pairs

    def case_overrides(self, profile: str, case: str) -> dict:
        """Scene overrides of a case: the profile's numerics set, then the study's layout for a
        study case (an engine case's own from config engine_cases, validation case 3's run from
        config sundsdal2025), then the profile's."""
        prof = self.profile_overrides(profile)
        numerics = {"numerics": self.set_numerics(profile)}
        if case in self.sundsdal_cases:
            return merge(merge(numerics, self.sundsdal_cases[case]), prof)
        if case not in self.study_cases:
            return merge(merge(numerics, self.config["engine_cases"].get(case) or {}), prof)
        dx = prof.get("numerics", {}).get("dx")
        c = self.study_cases[case]
        out = merge(merge(numerics, study_cases.scene_overrides(c, self.study, self.study_base_doc, dx=dx)), prof)
        if c.snapshots:
            out = merge(out, {"output": {"snapshot_times": list(
                study_cases.snapshot_times(c, out["run"]["duration"], self.study))}})
        return out

    def case_wave(self, case: str):
        """The calibrated wave (a key of config waves) whose stroke a case's paddle uses, or None."""
        if case in self.study_cases:
            return study_cases.wave_name(self.study_cases[case], self.config["waves"],
                                         self.study_base_doc["wavemaker"]["wave_height"])
        return self.config.get("calibrated_cases", {}).get(case)

    def case_inputs(self, profile: str, case: str) -> dict:
        """The base scene, and the calibration whose stroke a structure case uses."""
        if case in self.sundsdal_cases:
            return {"base": SUNDSDAL_BASE}
        out = {"base": self.study_base if case in self.study_cases else f"config/cases/{case}.yaml"}
        wave = self.case_wave(case)
        if wave is not None:
            out["calibration"] = f"results/{profile}/calibration/{wave}.json"
        return out

    def check_case_scenes(self, cases) -> list:
        """Validate every scene the workflow will write for this profile before any job runs, so
        that a bad value in config.yaml (a study's d1 that puts the body under the bed) or in a
        case file stops the DAG with the scene's own message instead of failing its write_case
        after the calibrations have run.  About 20 ms a scene; SceneWarnings are left to
        write_case.  Returns the cases whose scene asks for snapshots (their run declares
        fields.nc)."""
        bad, snapshots = [], []
        for case in cases:
            base = self.case_inputs(self.profile, case)["base"]
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    scene = load(self.root / base, self.case_overrides(self.profile, case))
            except SceneError as exc:
                origin = "config.yaml study" if case in self.study_cases else base
                bad.append(f"{case} (from {origin}, profile {self.profile}): {exc}")
                continue
            if scene.output.snapshot_times:
                snapshots.append(case)
        if bad:
            raise ValueError(f"{len(bad)} case(s) of the workflow cannot run; nothing was started:\n"
                             + "\n".join(bad))
        return snapshots

    def study_runs(self, study: str, profile: str) -> list:
        return [f"results/{profile}/cases/{case.name}/run.nc" for _, case in self.study_members[study]]

    def study_analyses(self, study: str, profile: str) -> list:
        return [f"results/{profile}/cases/{case.name}/analysis.nc" for _, case in self.study_members[study]]

    def nearest_cases(self, study: str, wanted) -> list:
        """The study's cases nearest the given values of its first parameter (a field figure's
        snapshot cases), or [] for None."""
        if wanted is None:
            return []
        rows = self.study_members[study]
        key = list(rows[0][0])[0]
        return [min(rows, key=lambda r: abs(r[0][key] - v))[1].name for v in wanted]

    # ------------------------------------------------------------------ benchmark
    def benchmark_runs(self, profile: str) -> dict:
        """The run-time-against-error benchmark's runs (benchmarks.accuracy), by name."""
        spec = self.config.get("benchmark", {}).get(profile)
        if not spec:
            return {}
        runs = accuracy.plan(spec["dx"], spec.get("vary_at", []), spec.get("short_dx"),
                             tuple(spec.get("metrics", accuracy.METRICS)))
        return {r["name"]: r for r in runs}

    def numerics_runs(self, profile: str) -> dict:
        """The accuracy-per-numerics-set benchmark's runs (benchmarks.numerics_sets), by name."""
        from sphtank.benchmarks import numerics_sets

        runs = {}
        for entry in self.config.get("benchmark_numerics", {}).get(profile) or []:
            for r in numerics_sets.plan([entry["dx"]], entry.get("sets"),
                                        tuple(entry.get("metrics", numerics_sets.METRICS))):
                runs[r["name"]] = r
        return runs

    # ------------------------------------------------------------------ spread
    def spread_cases(self, profile: str) -> list:
        """The study cases a profile reruns for the spread (config spread.cases.<profile>),
        checked to be cases of the study: a wrong name stops the DAG, named by its key."""
        cases = list((self.spread.get("cases") or {}).get(profile) or [])
        unknown = [c for c in cases if c not in self.study_cases]
        if unknown:
            raise ValueError(f"config spread.cases.{profile} = {unknown}: not cases of the study; valid: "
                             + ", ".join(self.study_cases))
        return cases if self.replicas(profile) else []

    def replicas_key(self, profile: str) -> str:
        """Where the profile's replicas are in config: spread.set_replicas.<its numerics set>
        where that is given (a set whose CFL number is not the paper's), else spread.replicas."""
        name = self.numerics_set(profile)
        return f"set_replicas.{name}" if name in (self.spread.get("set_replicas") or {}) else "replicas"

    def replicas(self, profile: str) -> dict:
        """The profile's replicas: label -> scene overrides (replicas_key)."""
        key = self.replicas_key(profile)
        if key == "replicas":
            return dict(self.spread.get("replicas") or {})
        return dict(self.spread["set_replicas"][self.numerics_set(profile)] or {})

    def replica_overrides(self, replica: str, profile: str | None = None) -> dict:
        """A replica's scene overrides on its case's: its own, and no snapshots (no figure
        reads a replica's fields)."""
        profile = self.profile if profile is None else profile
        replicas = self.replicas(profile)
        if replica not in replicas:
            raise ValueError(f"replica {replica!r}: not in config spread.{self.replicas_key(profile)} "
                             f"({', '.join(replicas)})")
        return merge({"output": {"snapshot_times": []}}, replicas[replica])

    def spread_runs(self, profile: str) -> list:
        """[case, run label, analysis path] of every run of the profile's spread: each case's own
        run (label spread.OWN_RUN) and its replicas."""
        out = []
        for case in self.spread_cases(profile):
            out.append([case, OWN_RUN, f"results/{profile}/cases/{case}/analysis.nc"])
            out += [[case, r, f"results/{profile}/spread/{case}/{r}/analysis.nc"] for r in self.replicas(profile)]
        return out

    def check_spread_scenes(self) -> None:
        """Each replica's scene, on the first spread case's, is valid before any job runs."""
        cases = self.spread_cases(self.profile)
        if not cases:
            return
        case = cases[0]
        base = self.root / self.case_inputs(self.profile, case)["base"]
        for replica in self.replicas(self.profile):
            try:
                load(base, merge(self.case_overrides(self.profile, case), self.replica_overrides(replica)))
            except SceneError as exc:
                raise ValueError(f"config spread.{self.replicas_key(self.profile)}.{replica}: {exc}") from None


__all__ = ["Plan", "solver_hash", "case_pattern", "SOLVER_PACKAGES"]

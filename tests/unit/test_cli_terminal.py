"""The command line on a terminal: the progress line, --quiet, --version, the examples in
each --help, a shortened run's snapshot times, a "did you mean" for a mistyped key, and
runs/ (where the README's examples write) ignored by git."""
import io
import logging
import re
import shlex
import subprocess
import time
import warnings
from types import SimpleNamespace

import pytest

from conftest import CASES, ROOT
from sphtank import __version__, cli, scenes
from sphtank.simulation import Progress

# a short run: 0.05 s of still water at dx = 0.04 (about 100 steps)
SHORT = ["--set", "numerics.dx=0.04", "--set", "run.duration=0.05", "--threads", "1"]


class FakeTTY(io.StringIO):
    """A terminal that says it is one (and gives no size: Progress assumes 80 columns)."""

    def isatty(self):
        return True


def _sim(name, t, steps, wall):
    model = SimpleNamespace(time=t, steps=steps, last_dt=1e-4, stable_dt=1.234e-4, scene=SimpleNamespace(name=name))
    return SimpleNamespace(model=model, stop_time=28.0, run_start_step=0, run_start_time=0.0,
                           run_start_wall=time.perf_counter() - wall)


def _drawn(text):
    """What each redraw put on the terminal's line: the pieces between carriage returns."""
    assert "\n" not in text
    return [piece for piece in text.split("\r") if piece]


# ----------------------------------------------------------------------------- 1. progress line
@pytest.mark.parametrize("name", ["peng2013", "study_lf0.63_T1.0_d1_10cm_rho700_floating_and_a_long_tail"])
def test_the_progress_line_fits_80_columns_and_is_redrawn_in_place(name):
    tty = FakeTTY()
    progress = Progress(stream=tty)
    for k, (t, steps) in enumerate([(1.0, 9_000), (12.345, 1_234_567), (27.5, 12_345_678)]):
        progress(_sim(name, t, steps, wall=1000.0 * (k + 1)))  # half a second apart at least
    text = tty.getvalue()
    assert text.count("\r") == 3 and text.startswith("\r")
    pieces = _drawn(text)
    assert all(len(p) <= 79 for p in pieces), [len(p) for p in pieces]
    assert "steps/s" in pieces[-1] and "ETA" in pieces[-1] and "t 27.500/28 s" in pieces[-1]
    assert pieces[-1].startswith(name[:8])


def test_the_progress_line_cut_to_a_narrow_terminal():
    tty = FakeTTY()
    progress = Progress(stream=tty)
    progress.columns = lambda: 50
    progress(_sim("peng2013", 12.0, 1000, wall=100.0), force=True)
    assert all(len(p) <= 49 for p in _drawn(tty.getvalue()))


def test_the_console_leaves_progress_records_to_the_live_line_and_erases_it_for_others():
    tty = FakeTTY()
    progress = Progress(stream=tty)
    console = cli._Console(tty, logging.INFO)
    console.progress = progress
    log = logging.getLogger("sphtank.test_cli_terminal")
    log.addHandler(console)
    log.setLevel(logging.INFO)
    log.propagate = False
    try:
        progress(_sim("case", 1.0, 100, wall=10.0))
        drawn = tty.getvalue()
        log.info("a progress record", extra={"progress": True})
        assert tty.getvalue() == drawn  # left out: the line shows it
        log.warning("something else")
        after = tty.getvalue()[len(drawn):]
        assert after == "\r" + " " * len(drawn[1:]) + "\r" + "something else\n"
    finally:
        log.removeHandler(console)


def test_a_run_on_a_tty_keeps_one_line_and_its_log_lines_in_run_log(tmp_path, monkeypatch):
    tty = FakeTTY()
    monkeypatch.setattr("sys.stderr", tty)
    assert cli.main(["run", str(CASES / "still_water.yaml"), "--out", str(tmp_path), *SHORT]) == 0
    lines = tty.getvalue().split("\n")
    live = [line for line in lines if "\r" in line]
    assert len(live) == 1  # the progress line, ended once, at the end of the run
    assert all(len(p) <= 79 for p in live[0].split("\r"))
    assert "(100 %)" in live[0].split("\r")[-1]
    assert not any("steps/s" in line for line in lines if "\r" not in line)  # no log line beside it
    assert any(line.startswith("done: ") for line in lines)
    log = (tmp_path / "run.log").read_text()
    assert len(re.findall(r"still_water: t = .* steps/s", log)) >= 15  # every 5 % of the run
    assert len(re.findall(r"\(100 %\)", log)) == 1


def test_off_a_tty_progress_is_plain_log_lines(tmp_path, capsys):
    assert cli.main(["run", str(CASES / "still_water.yaml"), "--out", str(tmp_path), *SHORT]) == 0
    err = capsys.readouterr().err
    assert "\r" not in err
    assert re.search(r"^still_water: t = 0\.050 / 0\.050 s \(100 %\), step \d+", err, re.M)


# ----------------------------------------------------------------------------- 2. --quiet
def test_quiet_prints_nothing_but_errors(tmp_path, capsys):
    assert cli.main(["run", str(CASES / "still_water.yaml"), "--out", str(tmp_path), "--quiet", *SHORT]) == 0
    out, err = capsys.readouterr()
    assert out == "" and err == ""
    log = (tmp_path / "run.log").read_text()  # the log keeps every line, the held warning too
    assert "about" in log and "particles" in log and "(100 %)" in log and "done:" in log
    assert "output.snapshot_times 5.0 s" in log
    with pytest.raises(SystemExit) as exc:
        cli.main(["run", str(CASES / "still_water.yaml"), "--out", str(tmp_path / "b"), "--quiet",
                  "--set", "numerics.dx=-1"])
    assert exc.value.code == 2 and "numerics.dx = -1" in capsys.readouterr().err


# ----------------------------------------------------------------------------- 3. --version
def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.strip() == f"sphtank {__version__}"


# ----------------------------------------------------------------------------- 4. examples
@pytest.mark.parametrize("command", ["run", "check", "calibrate", "inspect", "bench"])
def test_every_help_shows_examples_that_parse(command, capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main([command, "--help"])
    assert exc.value.code == 0
    help_text = capsys.readouterr().out
    examples = re.findall(rf"^  (sphtank {command}\b.*)$", help_text.split("examples:")[-1], re.M)
    assert examples, help_text
    for line in examples:  # as written (not re-wrapped), and each a valid command line
        args = cli._parser().parse_args(shlex.split(line)[1:])
        assert args.command == command


# ----------------------------------------------------------------------------- 5. --set run.duration
def test_a_shorter_duration_drops_the_later_snapshots_with_one_warning(capsys):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert cli.main(["check", str(CASES / "dam_break.yaml"), "--set", "numerics.dx=0.04",
                         "--set", "run.duration=0.5", "--threads", "1"]) == 0
    about = [w for w in caught if "snapshot_times" in str(w.message)]
    assert len(about) == 1 and issubclass(about[0].category, scenes.SceneWarning)
    assert "0.6, 1.0" in str(about[0].message) and "run.duration = 0.5" in str(about[0].message)
    assert "scene dam_break: valid" in capsys.readouterr().out


def test_snapshot_times_past_the_end_are_still_refused_where_given(tmp_path, capsys):
    # given with the shorter duration, or by a caller of scenes.load: refused as before
    with pytest.raises(SystemExit) as exc:
        cli.main(["check", str(CASES / "dam_break.yaml"), "--set", "run.duration=0.5",
                  "--set", "output.snapshot_times=[0.2, 0.9]"])
    assert exc.value.code == 2
    assert "output.snapshot_times[1] = 0.9: must be <= run.duration = 0.5" in capsys.readouterr().err
    with pytest.raises(scenes.SceneError, match=r"output.snapshot_times\[2\] = 0.6"):
        scenes.load(CASES / "dam_break.yaml", {"run": {"duration": 0.5}})


# ----------------------------------------------------------------------------- 6. did you mean
def test_a_mistyped_set_key_names_the_closest_valid_key(capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(["check", str(CASES / "still_water.yaml"), "--set", "numerics.alpah=0.02"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "numerics: unknown key(s) 'alpah' (did you mean 'alpha'?); valid keys: alpha," in err
    with pytest.raises(SystemExit):  # nothing close: no guess
        cli.main(["check", str(CASES / "still_water.yaml"), "--set", "numerics.zzzz=1"])
    assert "unknown key(s) 'zzzz'; valid keys: alpha," in capsys.readouterr().err


def test_a_mistyped_key_in_a_file_names_the_closest_valid_key(tmp_path, capsys):
    text = (CASES / "still_water.yaml").read_text()
    assert "  integrator: verlet" in text
    (tmp_path / "case.yaml").write_text(text.replace("  integrator: verlet", "  integrater: verlet"))
    with pytest.raises(SystemExit):
        cli.main(["check", str(tmp_path / "case.yaml")])
    assert "'integrater' (did you mean 'integrator'?)" in capsys.readouterr().err


# ----------------------------------------------------------------------------- 7. runs/
def test_runs_is_ignored_by_git():
    try:
        out = subprocess.run(["git", "check-ignore", "-q", "runs/case2/run.nc"], cwd=ROOT)
    except FileNotFoundError:
        pytest.skip("no git")
    if out.returncode == 128:
        pytest.skip("not a git checkout")
    assert out.returncode == 0


# ----------------------------------------------------------------------------- check: a body's hydrostatics
def test_check_prints_where_a_free_body_floats(capsys):
    """Case 2's box (0.4 m x 0.16 m, 42 kg/m) is held under water by its lines; free, it would
    float at 42 / (1000 x 0.4) = 0.105 m of draft, GM = T/2 - KG + B^2 / (12 T), KG = 0.08 m."""
    assert cli.main(["check", str(CASES / "peng2013.yaml"), "--set", "numerics.dx=0.04", "--threads", "1"]) == 0
    out = capsys.readouterr().out
    line = next(s for s in out.splitlines() if "displaced area" in s)
    assert "displaced area 0.064 m2/m" in line and "draft 0.1050 m" in line
    assert f"GM {0.0525 - 0.08 + 0.4**2 / (12 * 0.105):.4f} m" in line

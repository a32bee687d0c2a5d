"""Bad scene input fails before any compute, naming the key, the value and what is valid."""
import pytest

from sphtank import config
from sphtank.config import SceneError


def _doc(load_case):
    return load_case("still_water").source


def test_negative_spacing_names_key_and_range(load_case):
    doc = config.merge(_doc(load_case), {"numerics": {"dx": -0.02}})
    with pytest.raises(SceneError) as exc:
        config.from_dict(doc)
    msg = str(exc.value)
    assert "numerics.dx = -0.02" in msg and "> 0" in msg


def test_water_deeper_than_tank(load_case):
    doc = config.merge(_doc(load_case), {"water": {"depth": 1.2}})
    with pytest.raises(SceneError) as exc:
        config.from_dict(doc)
    msg = str(exc.value)
    assert "water.depth = 1.2" in msg and "<= 0.9" in msg


def test_unknown_key_lists_valid_keys(load_case):
    doc = config.merge(_doc(load_case), {"numerics": {"alpah": 0.1}})
    with pytest.raises(SceneError) as exc:
        config.from_dict(doc)
    msg = str(exc.value)
    assert "'alpah'" in msg and "alpha" in msg and "numerics" in msg


def test_unknown_integrator_lists_choices(load_case):
    doc = config.merge(_doc(load_case), {"numerics": {"integrator": "rk4"}})
    with pytest.raises(SceneError, match="numerics.integrator = 'rk4'.*predictor_corrector"):
        config.from_dict(doc)


def test_gauge_outside_tank(load_case):
    doc = config.merge(_doc(load_case), {"gauges": [{"name": "G", "x": 9.0}]})
    with pytest.raises(SceneError, match=r"gauges\[0\].*x = 9.0.*outside the tank"):
        config.from_dict(doc)


def test_missing_required_key(load_case):
    doc = _doc(load_case)
    del doc["numerics"]["dx"]
    with pytest.raises(SceneError, match="numerics.*'dx' is a required property"):
        config.from_dict(doc)


def test_defaults_are_filled_and_hash_is_stable(load_case):
    a = load_case("still_water")
    b = load_case("still_water")
    assert a.numerics.boundary_correction.beta == 0.8
    assert a.numerics.h == pytest.approx(1.5 * a.numerics.dx)
    assert a.hash() == b.hash()
    c = config.replace(a, numerics={"alpha": 0.02})
    assert c.hash() != a.hash()


def test_cli_check_fails_before_compute(tmp_path, capsys):
    from sphtank import cli

    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\ntank: {length: 1, height: 0.5}\nwater: {depth: 0.8}\n"
                   "numerics: {dx: 0.02}\nrun: {duration: 1}\n")
    with pytest.raises(SystemExit) as exc:
        cli.main(["check", str(bad)])
    assert exc.value.code == 2
    assert "water.depth = 0.8" in capsys.readouterr().err

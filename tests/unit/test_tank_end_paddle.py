"""A paddle at the tank's end (wavemaker.x from 0, scenes.lattice.paddle_closes_tank): the
left wall is left out, the paddle's layers close the tank, the bed reaches back under the
paddle's rearmost position, and no wall particle stands where the paddle's particles pass."""
import numpy as np
import pytest
from scipy.spatial import cKDTree

from sphtank import scenes
from sphtank.scenes import SceneError
from sphtank.scenes.lattice import blocks, paddle_closes_tank, paddle_reach, rearmost_x, wall_layers
from sphtank.solver.model import Model
from conftest import CASES

DX = 0.04


def _scene(**wavemaker):
    return scenes.load(CASES / "wave_tank.yaml", {"numerics": {"dx": DX}, "wavemaker": wavemaker})


def _role(scene, role):
    return next(b for r, b in blocks(scene) if r == role)


@pytest.mark.parametrize("wavemaker", [{"x": 0.0}, {"x": 0.04},
                                       {"x": 0.0, "type": "flap", "hinge_height": 0.1, "second_order": False}])
def test_a_paddle_at_the_end_replaces_the_left_wall_and_keeps_clear_of_the_bed(wavemaker):
    scene = _scene(**wavemaker)
    assert paddle_closes_tank(scene)
    walls, paddle = _role(scene, "walls"), _role(scene, "paddle")
    layers = wall_layers(scene.numerics)
    # no left wall: every wall particle at or above the bed line is the right wall's
    assert np.all(walls["x"][walls["y"] > 0.0] > scene.tank.length)
    # the bed reaches a dx past the piston's rearmost layer (a flap's lower part stands still)
    reach = paddle_reach(scene) if scene.wavemaker.type == "piston" else 0.0
    rear_layer = scene.wavemaker.x - (layers - 0.5) * DX - reach
    assert walls["x"].min() <= rear_layer - DX + 1e-12
    # the paddle's particles, moved through their travel, never come within dx/2 of a wall particle
    tree = cKDTree(np.c_[walls["x"], walls["y"]])
    for shift in (-reach, 0.0, reach):
        d, _ = tree.query(np.c_[paddle["x"] + shift, paddle["y"]])
        assert d.min() > 0.5 * DX
    # the cell grid holds every boundary particle
    m = Model(scene)
    assert m.const.x0 < rearmost_x(scene) <= walls["x"].min()


def test_a_paddle_with_room_behind_it_keeps_the_left_wall():
    scene = _scene(x=0.2)
    assert not paddle_closes_tank(scene)
    walls = _role(scene, "walls")
    left = walls["x"][walls["y"] > 0.0] < 0.0
    assert np.count_nonzero(left) == wall_layers(scene.numerics) * round(scene.tank.height / DX)


def test_a_paddle_behind_the_tank_is_refused():
    with pytest.raises(SceneError) as exc:
        _scene(x=-0.1)
    assert "wavemaker.x" in str(exc.value)

"""The particles of a scene: its lattice blocks (scenes.lattice) with their kinds."""
from __future__ import annotations

import numpy as np

from sphtank.scenes.lattice import blocks
from sphtank.solver.kinds import BODY, FLUID, PADDLE, WALL
from sphtank.solver.particles import Particles, concatenate

KIND_OF_ROLE = {"fluid": FLUID, "walls": WALL, "paddle": PADDLE}


def build(scene) -> Particles:
    """All particles of a scene: fluid, walls, bodies (kind BODY + k for the k-th) and paddle."""
    parts, k = [], 0
    for role, block in blocks(scene):
        if role == "body":
            kind, k = BODY + k, k + 1
        else:
            kind = KIND_OF_ROLE[role]
        parts.append({**block, "kind": np.full(block["x"].size, kind)})
    return concatenate(parts)

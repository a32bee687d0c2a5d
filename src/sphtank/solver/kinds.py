"""Particle kinds: what a particle is in the physics.  Body k (scene.bodies[k]) has kind
BODY + k."""
FLUID = 0
WALL = 1
PADDLE = 2
BODY = 3

KIND_NAMES = {FLUID: "fluid", WALL: "wall", PADDLE: "paddle"}

"""Plane geometry of body outlines: polygons as (n, 2) arrays of vertices (m), in order
around the outline (either sense).  Used to fill bodies with particles, to clear the
fluid around them, and for their mass, inertia and buoyancy (per unit width)."""
from __future__ import annotations

import numpy as np


def rectangle(center, width, height) -> np.ndarray:
    """The four corners of a rectangle, anticlockwise from the lower left."""
    cx, cy = center
    hw, hh = 0.5 * width, 0.5 * height
    return np.array([[cx - hw, cy - hh], [cx + hw, cy - hh], [cx + hw, cy + hh], [cx - hw, cy + hh]])


# a rectangle's corners, anticlockwise from the lower left (the order of rectangle())
CORNERS = ("bottom_left", "bottom_right", "top_right", "top_left")
ARC_CHORDS = 16  # chords of a rounded corner's quarter circle (area short by 0.2 % of r^2)


def rounded(v: np.ndarray, radius: float, corners=CORNERS) -> np.ndarray:
    """The rectangle v (rectangle()'s four corners) with the named corners rounded: each a
    quarter circle of the radius (m) tangent to both sides, ARC_CHORDS chords, anticlockwise."""
    if radius <= 0.0:
        return v
    out = []
    for i, name in enumerate(CORNERS):
        p = v[i]
        if name not in corners:
            out.append(p)
            continue
        u_in = (p - v[i - 1]) / np.hypot(*(p - v[i - 1]))
        u_out = (v[(i + 1) % 4] - p) / np.hypot(*(v[(i + 1) % 4] - p))
        centre = p - radius * u_in + radius * u_out
        a0 = np.arctan2(-u_out[1], -u_out[0])
        a = a0 + 0.5 * np.pi * np.arange(ARC_CHORDS + 1) / ARC_CHORDS
        out.extend(np.column_stack([centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a)]))
    return np.array(out)


def represented_size(size: float, dx: float) -> int:
    """The cells a rectangle's side is represented by: round(size / dx), at least 3."""
    return max(3, int(np.floor(size / dx + 0.5 + 1e-9)))


def _snap(lo: float, origin: float, dx: float) -> float:
    return origin + float(np.floor((lo - origin) / dx + 0.5 + 1e-9)) * dx  # ties upwards


def outline(body: dict, dx: float | None = None, origin=(0.0, 0.0)) -> np.ndarray:
    """Absolute vertices of a body given as in a scene (keys shape, center, width, height,
    vertices).  With dx, a rectangle is the one its particles represent: round(width/dx)
    by round(height/dx) cells of the fluid lattice whose cell faces are at origin + k dx,
    placed nearest the given centre (within dx/2); a polygon is always as given.  A
    rectangle's corner_radius rounds its rounded_corners (default all four; rounded())."""
    cx, cy = body["center"]
    if body.get("shape", "rectangle") == "polygon":
        return np.asarray(body["vertices"], dtype=float) + np.array([cx, cy])
    w, h = body["width"], body["height"]
    radius, corners = body.get("corner_radius") or 0.0, body.get("rounded_corners") or CORNERS
    if dx is None:
        return rounded(rectangle((cx, cy), w, h), radius, corners)
    nx, ny = represented_size(w, dx), represented_size(h, dx)
    x0 = _snap(cx - 0.5 * nx * dx, origin[0], dx)
    y0 = _snap(cy - 0.5 * ny * dx, origin[1], dx)
    return rounded(rectangle((x0 + 0.5 * nx * dx, y0 + 0.5 * ny * dx), nx * dx, ny * dx), radius, corners)


def signed_area(v: np.ndarray) -> float:
    """Shoelace area, m2: positive for an anticlockwise outline."""
    x, y = v[:, 0], v[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def perimeter(v: np.ndarray) -> float:
    """Length of a closed outline (n, 2), m."""
    return float(np.sum(np.hypot(*(np.roll(v, -1, axis=0) - v).T)))


def area_centroid(v: np.ndarray):
    """(area m2, (x, y) of the centroid m) of a simple polygon."""
    x, y = v[:, 0], v[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    a = 0.5 * cross.sum()
    if a == 0.0:
        return 0.0, (float(x.mean()), float(y.mean()))
    cx = ((x + xn) * cross).sum() / (6.0 * a)
    cy = ((y + yn) * cross).sum() / (6.0 * a)
    return abs(float(a)), (float(cx), float(cy))


def polar_moment(v: np.ndarray, about) -> float:
    """Polar second moment of area about the point `about`, m4: integral of
    (x - x0)^2 + (y - y0)^2 over the polygon (a homogeneous body's inertia over density)."""
    x = v[:, 0] - about[0]
    y = v[:, 1] - about[1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    ixx = (cross * (y * y + y * yn + yn * yn)).sum() / 12.0
    iyy = (cross * (x * x + x * xn + xn * xn)).sum() / 12.0
    return abs(float(ixx + iyy))


def clip_below(v: np.ndarray, level: float) -> np.ndarray:
    """The part of a polygon below y = level (Sutherland-Hodgman against one line);
    an empty (0, 2) array when none is."""
    out = []
    n = len(v)
    for i in range(n):
        p, q = v[i], v[(i + 1) % n]
        p_in, q_in = p[1] <= level, q[1] <= level
        if p_in:
            out.append(p)
        if p_in != q_in:
            t = (level - p[1]) / (q[1] - p[1])
            out.append(p + t * (q - p))
    return np.array(out).reshape(-1, 2)


def submerged(v: np.ndarray, level: float):
    """(area m2, centroid (x, y) m) of the part of the outline below the still water
    level y = level: buoyancy rho0 g area acts up through the centroid."""
    part = clip_below(v, level)
    if len(part) < 3:
        return 0.0, (float(v[:, 0].mean()), level)
    return area_centroid(part)


def contains(v: np.ndarray, x, y) -> np.ndarray:
    """Points (x, y) strictly inside the polygon (even-odd rule), vectorised."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    inside = np.zeros(x.shape, dtype=bool)
    n = len(v)
    for i in range(n):
        x1, y1 = v[i]
        x2, y2 = v[(i + 1) % n]
        if y1 == y2:
            continue
        crosses = (y1 > y) != (y2 > y)
        xc = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
        inside ^= crosses & (x < xc)
    return inside


def distance(v: np.ndarray, x, y) -> np.ndarray:
    """Distance from points (x, y) to the polygon's outline, m, vectorised."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    cx, cy = closest_point(v, x, y)
    return np.hypot(x - cx, y - cy)


def closest_point(v: np.ndarray, x, y):
    """The nearest point of the polygon's outline to each point (x, y): (cx, cy), m, vectorised."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    best = np.full(x.shape, np.inf)
    cx = np.zeros(x.shape)
    cy = np.zeros(x.shape)
    n = len(v)
    for i in range(n):
        a, b = v[i], v[(i + 1) % n]
        ex, ey = b - a
        ll = ex * ex + ey * ey
        t = np.clip(((x - a[0]) * ex + (y - a[1]) * ey) / ll, 0.0, 1.0) if ll > 0 else np.zeros(x.shape)
        px, py = a[0] + t * ex, a[1] + t * ey
        d = np.hypot(x - px, y - py)
        closer = d < best
        best = np.where(closer, d, best)
        cx = np.where(closer, px, cx)
        cy = np.where(closer, py, cy)
    return cx, cy


def is_simple(v: np.ndarray) -> bool:
    """No two non-adjacent edges of the polygon intersect."""
    n = len(v)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    for i in range(n):
        p1, p2 = v[i], v[(i + 1) % n]
        for j in range(i + 1, n):
            if j == i or (j + 1) % n == i or (i + 1) % n == j:
                continue
            q1, q2 = v[j], v[(j + 1) % n]
            d1, d2 = cross(q1, q2, p1), cross(q1, q2, p2)
            d3, d4 = cross(p1, p2, q1), cross(p1, p2, q2)
            if d1 * d2 < 0 and d3 * d4 < 0:
                return False
    return True


__all__ = ["rectangle", "rounded", "CORNERS", "represented_size", "outline", "signed_area", "area_centroid", "polar_moment",
           "clip_below", "submerged", "contains", "distance", "is_simple"]

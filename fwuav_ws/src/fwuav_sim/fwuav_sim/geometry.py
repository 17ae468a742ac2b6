"""Shapes of the four bodies for 3D display, each in its own frame (``local_bodies``: the thorax in the
body frame, the abdomen and each wing in its appendage frame, as the simulator's markers ride the TF
frames) or all in the inertial frame at one instant (``butterfly``) (plain numpy, no ROS).

Thorax and abdomen are ellipsoids of the Monarch's length h and width w (monarch.json); each wing
is the planform of the chord polynomial: span along +e2 (right) or -e2 (left) of the wing frame,
leading edge on the wing's e2 axis and the chord towards -e1 (the side of the wing's mass centre
nu_i, docs/model.md §2).
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import NamedTuple

import numpy as np

from fwuav_sim.model.kinematics import JointMotion
from fwuav_sim.model.params import MONARCH_JSON, MonarchParams
from fwuav_sim.model.state import BodyState

SPAN_POINTS = 16  #: planform outline resolution per wing


class Ellipsoid(NamedTuple):
    centre_m: np.ndarray  # (3,) in the frame of the Butterfly it belongs to
    R: np.ndarray  # (3,3) ellipsoid axes -> that frame
    diameters_m: np.ndarray  # (3,) along its e1, e2, e3


class Butterfly(NamedTuple):
    thorax: Ellipsoid
    abdomen: Ellipsoid
    wings: tuple[np.ndarray, np.ndarray]  # right, left: triangles (n, 3, 3) [m], in that frame


def body_dimensions(path=MONARCH_JSON) -> dict[str, float]:
    """h_B, w_B, h_A, w_A [m] from the Monarch parameter file."""
    data = json.loads(Path(path).read_text())
    return {k: float(data[k]) for k in ("h_B", "w_B", "h_A", "w_A")}


def wing_triangles(params: MonarchParams, span_sign: float) -> np.ndarray:
    """Planform of one wing as triangles (2(n-1), 3, 3) [m] in its wing frame."""
    r = np.linspace(0.0, params.l, SPAN_POINTS)
    lead = np.stack([np.zeros_like(r), span_sign * r, np.zeros_like(r)], 1)
    trail = lead - np.stack([params.chord(r), np.zeros_like(r), np.zeros_like(r)], 1)
    tris = []
    for k in range(SPAN_POINTS - 1):
        tris.append([lead[k], trail[k], lead[k + 1]])
        tris.append([lead[k + 1], trail[k], trail[k + 1]])
    return np.array(tris)


def local_bodies(params: MonarchParams, dims: dict[str, float]) -> Butterfly:
    """Each body in its own frame: the thorax in the body frame (centred at the body's origin, the mass
    centre), the abdomen in its frame Q_A (centred at its mass centre nu_A), each wing in its wing frame
    (wing_triangles); the appendage frames' origins are the joints mu_i (docs/model.md §2)."""
    eye = np.eye(3)
    thorax = Ellipsoid(np.zeros(3), eye, np.array([dims["h_B"], dims["w_B"], dims["w_B"]]))
    abdomen = Ellipsoid(np.array(params.nu_i[2], dtype=float), eye, np.array([dims["h_A"], dims["w_A"], dims["w_A"]]))
    return Butterfly(thorax, abdomen, (wing_triangles(params, 1.0), wing_triangles(params, -1.0)))


def butterfly(params: MonarchParams, dims: dict[str, float], state: BodyState, joints: JointMotion,
              row: int = 0) -> Butterfly:
    """The bodies at one instant in the inertial frame (batch row ``row`` of state and joints): local_bodies
    placed by x, R and the joints, a point p of appendage i at x + R (mu_i + Q_i p)."""
    x, R = state.x[row], state.R[row]
    Q = joints.Q[row]  # (3,3,3): Q_R, Q_L, Q_A
    local = local_bodies(params, dims)
    thorax = local.thorax._replace(centre_m=x + R @ local.thorax.centre_m, R=R @ local.thorax.R)
    a = local.abdomen
    abdomen = a._replace(centre_m=x + R @ (params.mu_i[2] + Q[2] @ a.centre_m), R=R @ Q[2] @ a.R)
    wings = tuple(x + np.einsum("ij,nkj->nki", R, params.mu_i[i] + np.einsum("ij,nkj->nki", Q[i], local.wings[i]))
                  for i in range(2))
    return Butterfly(thorax, abdomen, wings)

"""SO(3) helpers, batched over leading axes (docs/model.md section 1)."""
from __future__ import annotations

import numpy as np

from .formulas import exp_so3_coefficients


def hat(v: np.ndarray) -> np.ndarray:
    """Skew matrix: ``hat(v) @ w == cross(v, w)``. v (..., 3) -> (..., 3, 3)."""
    out = np.zeros(v.shape + (3,), dtype=v.dtype)
    out[..., 0, 1] = -v[..., 2]
    out[..., 0, 2] = v[..., 1]
    out[..., 1, 0] = v[..., 2]
    out[..., 1, 2] = -v[..., 0]
    out[..., 2, 0] = -v[..., 1]
    out[..., 2, 1] = v[..., 0]
    return out


def vee(A: np.ndarray) -> np.ndarray:
    """Inverse of :func:`hat` on the skew part. A (..., 3, 3) -> (..., 3)."""
    return 0.5 * np.stack(
        [A[..., 2, 1] - A[..., 1, 2], A[..., 0, 2] - A[..., 2, 0], A[..., 1, 0] - A[..., 0, 1]], axis=-1
    )


def expm_so3(v: np.ndarray) -> np.ndarray:
    """Rotation by |v| about v (Rodrigues). v (..., 3) -> (..., 3, 3).

    The coefficients (formulas.exp_so3_coefficients, shared with the compiled kernel) use their
    series near a = 0, so the result is exact to round-off there.
    """
    s, c = exp_so3_coefficients(np.einsum("...i,...i->...", v, v))
    K = hat(v)
    return np.eye(3) + s[..., None, None] * K + c[..., None, None] * (K @ K)


def axis_rotation(axis: int, angle: np.ndarray) -> np.ndarray:
    """exp(angle * hat(e_axis)) for a coordinate axis (0, 1, 2). angle (...) -> (..., 3, 3)."""
    c, s = np.cos(angle), np.sin(angle)
    out = np.zeros(np.shape(angle) + (3, 3))
    i, j = (axis + 1) % 3, (axis + 2) % 3
    out[..., axis, axis] = 1.0
    out[..., i, i] = c
    out[..., j, j] = c
    out[..., i, j] = -s
    out[..., j, i] = s
    return out


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis (faster than np.cross for small arrays)."""
    return np.stack(
        [
            a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
            a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
            a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0],
        ],
        axis=-1,
    )


def project_to_so3(M: np.ndarray) -> np.ndarray:
    """Nearest rotation (Frobenius norm) to M via SVD. M (..., 3, 3)."""
    U, _, Vt = np.linalg.svd(M)
    d = np.sign(np.linalg.det(U @ Vt))
    D = np.ones(M.shape[:-1])
    D[..., 2] = d
    return (U * D[..., None, :]) @ Vt


def rotation_error(R: np.ndarray) -> np.ndarray:
    """||R^T R - I|| (Frobenius) per matrix. R (..., 3, 3) -> (...)."""
    E = np.swapaxes(R, -1, -2) @ R - np.eye(3)
    return np.sqrt(np.einsum("...ij,...ij->...", E, E))


def quaternion_xyzw(R: np.ndarray) -> np.ndarray:
    """Unit quaternion (x, y, z, w) of rotation matrices R (..., 3, 3), w >= 0 (Shepperd's method)."""
    R = np.asarray(R, dtype=float)
    tr = np.trace(R, axis1=-2, axis2=-1)
    diag = np.stack([R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]], -1)
    # candidates 4 q_k^2 for k = x, y, z, w; take the largest for a well-conditioned division
    sq = np.concatenate([1.0 + 2.0 * diag - tr[..., None], (1.0 + tr)[..., None]], -1)
    k = np.argmax(sq, -1)
    q = np.empty(R.shape[:-2] + (4,))
    s = np.sqrt(np.maximum(np.take_along_axis(sq, k[..., None], -1)[..., 0], 0.0)) * 2.0  # 4 |q_k|
    a = {  # off-diagonal sums and differences
        "zy": R[..., 2, 1] - R[..., 1, 2], "xz": R[..., 0, 2] - R[..., 2, 0], "yx": R[..., 1, 0] - R[..., 0, 1],
        "xy": R[..., 0, 1] + R[..., 1, 0], "xz+": R[..., 0, 2] + R[..., 2, 0], "yz": R[..., 1, 2] + R[..., 2, 1],
    }
    cases = [
        (0.25 * s, a["xy"] / s, a["xz+"] / s, a["zy"] / s),
        (a["xy"] / s, 0.25 * s, a["yz"] / s, a["xz"] / s),
        (a["xz+"] / s, a["yz"] / s, 0.25 * s, a["yx"] / s),
        (a["zy"] / s, a["xz"] / s, a["yx"] / s, 0.25 * s),
    ]
    with np.errstate(divide="ignore", invalid="ignore"):
        for idx, comps in enumerate(cases):
            sel = k == idx
            q[sel] = np.stack(comps, -1)[sel]
    q *= np.where(q[..., 3:4] < 0.0, -1.0, 1.0)
    return q


def rotation_from_quaternion(q_xyzw: np.ndarray) -> np.ndarray:
    """The rotation matrix of unit quaternions (x, y, z, w) (..., 4) -> (..., 3, 3); inverse of quaternion_xyzw
    (normalized first)."""
    q = np.asarray(q_xyzw, dtype=float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], -2)

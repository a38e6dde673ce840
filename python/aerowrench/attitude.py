"""The attitude error as a rotation angle, for summaries and plots: unlike |e_R| of Tognon
eq. 1 (the sine of the angle for a rotation about one axis) it does not fall back past 90
degrees for a flipped vehicle."""

import numpy as np


def rotation_angle_rad(q, q_d):
    """q, q_d: (N, 4) quaternions (w, x, y, z), normalised here -> (N,) angle of R_d^T R in
    [0, pi]: 2 acos |q . q_d| (q and -q are the same rotation)."""
    q = np.asarray(q, float)
    q_d = np.asarray(q_d, float)
    dot = np.sum(q * q_d, axis=1) / (np.linalg.norm(q, axis=1) * np.linalg.norm(q_d, axis=1))
    return 2.0 * np.arccos(np.clip(np.abs(dot), 0.0, 1.0))

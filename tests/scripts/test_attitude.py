"""The attitude error angle against rotations about one axis, where it is the rotation angle."""

import math

import numpy as np
import pytest

from aerowrench import metrics
from aerowrench.attitude import rotation_angle_rad


def about(axis, theta):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.concatenate([[math.cos(theta / 2)], math.sin(theta / 2) * axis])


@pytest.mark.parametrize("theta", [0.0, 0.3, math.pi / 2, 2.0, 3.0])
def test_angle_between_rotations_about_one_axis(theta):
    q_d = np.array([about([1, 2, 3], 0.4)])
    q = np.array([about([1, 2, 3], 0.4 + theta)])
    assert rotation_angle_rad(q, q_d)[0] == pytest.approx(theta, abs=1e-7)
    assert rotation_angle_rad(-q, 2.0 * q_d)[0] == pytest.approx(theta, abs=1e-7)  # sign, norm


def test_angle_does_not_fold_back_past_90_degrees_as_eq_1_does():
    theta = np.radians([60.0, 120.0])
    q = np.stack([about([0, 0, 1], a) for a in theta])
    q_d = np.tile([1.0, 0, 0, 0], (2, 1))
    e_R = np.linalg.norm(
        metrics.attitude_error(metrics.rotation_matrices(q_d), metrics.rotation_matrices(q)), axis=1
    )
    assert e_R == pytest.approx(np.sin(theta))  # 60 and 120 degrees give the same |e_R|
    assert rotation_angle_rad(q, q_d) == pytest.approx(theta)

"""The true world: scripted and random obstacle motion, appearing obstacles, measurements only."""
import numpy as np
import pytest

from closed_loop import RandomMotion, World
from ocp import MotionChange, Obstacle, load_bundled


def _with_obstacles(*obstacles):
    return load_bundled("fig3").replace(obstacles=tuple(obstacles))


def test_scripted_speed_change_applies_from_its_step():
    s = _with_obstacles(Obstacle("disc", center=(0.0, 0.0), velocity=(1.0, 0.0), radii=(1.0, 1.0),
                                 motion=(MotionChange(3, (0.0, -2.0)),)))
    w = World(s, 6)
    np.testing.assert_allclose(w.positions[:, 0], [[0, 0], [1, 0], [2, 0], [3, 0], [3, -2], [3, -4], [3, -6]])
    m2, m3 = w.measure(2)[0], w.measure(3)[0]
    assert m2.center == (2.0, 0.0) and m2.velocity == (1.0, 0.0)
    assert m3.center == (3.0, 0.0) and m3.velocity == (0.0, -2.0)   # the speed it has now
    assert m3.motion == () and m3.appear == 0                       # nothing of the future


def test_an_obstacle_appears_at_its_step_at_its_centre():
    s = _with_obstacles(Obstacle("disc", center=(5.0, 1.0), velocity=(-1.0, 0.0), radii=(1.0, 1.0), appear=4))
    w = World(s, 8)
    assert all(w.measure(k) == () for k in range(4))
    assert w.measure(4)[0].center == (5.0, 1.0) and w.measure(6)[0].center == (3.0, 1.0)
    assert np.isnan(w.gamma(3, [5.0, 1.0])[0]) and w.gamma(4, [5.0, 1.0])[0] == -1.0


def test_random_motion_is_seeded_and_changes_the_paths():
    s = load_bundled("fig2a")
    a, b = World(s, 20, RandomMotion(1)), World(s, 20, RandomMotion(1))
    np.testing.assert_array_equal(a.positions, b.positions)
    plain, other = World(s, 20), World(s, 20, RandomMotion(2))
    assert not np.allclose(a.positions, plain.positions)
    assert not np.allclose(a.positions, other.positions)


def test_bad_random_motion_names_the_value():
    with pytest.raises(ValueError, match="probability = 2"):
        RandomMotion(0, probability=2)


def test_two_motion_changes_at_one_step_are_refused_naming_the_second():
    """audit 12, F9: the last of two changes at step 5 won silently."""
    from ocp import ScenarioError
    twice = (MotionChange(5, (0.0, -1.0)), MotionChange(2, (0.5, 0.0)), MotionChange(5, (0.0, 1.0)))
    with pytest.raises(ScenarioError, match=r"obstacles\[0\]\.motion\[2\]\.step.*the step of motion\[0\] too"):
        _with_obstacles(Obstacle("disc", center=(5.0, 1.0), velocity=(-1.0, 0.0), radii=(1.0, 1.0), motion=twice))

"""Fuzzing the polar observation builder: any input gives a valid observation or a ValueError."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import event, given
from hypothesis import strategies as st
from strategies import cost_grids, poses, resolutions, wild_floats

from hlp_common.costmap import Costmap
from sac_inference.observation import VECTOR_LIMIT, VECTOR_SIZE, PolarSpec, build_observation

specs = st.builds(
    PolarSpec,
    num_range_bins=st.integers(1, 40),
    num_angle_bins=st.integers(1, 64),
    max_range=st.floats(0.05, 10.0),
    range_subsamples=st.integers(1, 3),
    angle_subsamples=st.integers(1, 4),
    unknown_cost=st.integers(0, 254),
    goal_distance_clip=st.floats(0.1, 20.0),
    history_frames=st.integers(1, 3),
)

# numpy's overflow and invalid-cast warnings mean undefined values were computed: fail on them.
pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")


@given(
    costs=cost_grids(),
    resolution=resolutions(),
    origin=st.tuples(wild_floats(), wild_floats()),
    pose=poses(),
    goal=st.tuples(wild_floats(), wild_floats()),
    velocity=st.tuples(wild_floats(1.0), wild_floats(2.0)),
    spec=st.one_of(st.just(PolarSpec()), specs),
    past=st.lists(st.one_of(st.none(), st.tuples(cost_grids(), resolutions(), st.tuples(wild_floats(), wild_floats()))), max_size=3),
    fit_count=st.integers(0, 9).map(bool),
)
def test_observation_is_valid_or_a_value_error(costs, resolution, origin, pose, goal, velocity, spec, past, fit_count) -> None:
    if fit_count:  # mostly as many past frames as the spec needs; sometimes any number
        past = (past + [None] * 3)[: spec.history_frames - 1]
    try:
        costmap = Costmap(costs, resolution, *origin)
        # None: the current costmap again (no earlier frame yet); a wrong count must be a ValueError too.
        past_costmaps = [costmap if p is None else Costmap(p[0], p[1], *p[2]) for p in past]
        observation = build_observation(costmap, pose, goal, velocity, spec, past_costmaps)
    except ValueError:
        event("ValueError")
        return
    event("observation")
    assert len(past) == spec.history_frames - 1
    image, vector = observation.image, observation.vector
    assert image.shape == spec.image_shape and image.dtype == np.float32
    assert vector.shape == (VECTOR_SIZE,) and vector.dtype == np.float32
    assert np.isfinite(image).all() and np.isfinite(vector).all()
    assert image.min() >= 0.0 and image.max() <= 1.0
    assert np.abs(vector).max() <= VECTOR_LIMIT
    assert np.count_nonzero(image[1]) == 1 and image[1].max() == 1.0


@given(spec_kwargs=st.fixed_dictionaries({}, optional={
    "num_range_bins": st.one_of(st.integers(-3, 50), st.floats(allow_nan=True)),
    "num_angle_bins": st.one_of(st.integers(-3, 50), st.floats(allow_nan=True)),
    "max_range": wild_floats(),
    "goal_distance_clip": wild_floats(),
    "linear_speed_scale": wild_floats(),
    "angular_speed_scale": wild_floats(),
    "unknown_cost": st.integers(-5, 300),
}))
def test_polar_spec_is_valid_or_a_value_error(spec_kwargs) -> None:
    try:
        spec = PolarSpec(**spec_kwargs)
    except ValueError:
        return
    assert spec.range_bin_size > 0 and spec.angle_bin_size > 0

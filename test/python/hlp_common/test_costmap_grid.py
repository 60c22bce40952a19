"""The shared costmap grid: validation, size and the on-grid test."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from hlp_common.costmap import Costmap


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"costs": np.zeros((4, 4), dtype=np.int32), "resolution": 0.05, "origin_x": 0.0, "origin_y": 0.0}, "uint8"),
        ({"costs": [[0, 0], [0, 0]], "resolution": 0.05, "origin_x": 0.0, "origin_y": 0.0}, "uint8"),
        ({"costs": np.zeros(4, dtype=np.uint8), "resolution": 0.05, "origin_x": 0.0, "origin_y": 0.0}, "2-D"),
        ({"costs": np.zeros((4, 4), dtype=np.uint8), "resolution": 0.0, "origin_x": 0.0, "origin_y": 0.0}, "resolution"),
        ({"costs": np.zeros((4, 4), dtype=np.uint8), "resolution": math.inf, "origin_x": 0.0, "origin_y": 0.0}, "resolution"),
        ({"costs": np.zeros((4, 4), dtype=np.uint8), "resolution": 0.05, "origin_x": math.nan, "origin_y": 0.0}, "origin"),
        ({"costs": np.zeros((0, 4), dtype=np.uint8), "resolution": 0.05, "origin_x": 0.0, "origin_y": 0.0}, "empty"),
    ],
)
def test_invalid_costmaps_are_rejected(kwargs: dict, words: str) -> None:
    with pytest.raises(ValueError, match=words):
        Costmap(**kwargs)


def test_size_follows_the_row_major_layout() -> None:
    costmap = Costmap(np.zeros((3, 5), dtype=np.uint8), 0.1, -1.0, 2.0)
    assert (costmap.size_x, costmap.size_y) == (5, 3)


def test_contains_uses_the_outer_corner_origin() -> None:
    costmap = Costmap(np.zeros((3, 5), dtype=np.uint8), 0.1, -1.0, 2.0)
    assert costmap.contains(-1.0, 2.0)
    assert costmap.contains(-0.51, 2.29)
    assert not costmap.contains(-0.49, 2.0)  # x beyond the fifth column
    assert not costmap.contains(-1.0, 2.31)  # y beyond the third row
    assert not costmap.contains(-1.01, 2.1)


def test_costmap_is_immutable() -> None:
    costmap = Costmap(np.zeros((2, 2), dtype=np.uint8), 0.05, 0.0, 0.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        costmap.resolution = 0.1  # type: ignore[misc]

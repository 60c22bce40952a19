"""map_server maps: PGM and PNG images, thresholds, orientation, bad files."""

import numpy as np
import pytest
from PIL import Image

from nav_sim.grid import GridMap
from nav_sim.map_io import (
    MapFormatError,
    load_map_yaml,
    occupancy_from_pixels,
    save_map_yaml,
)


def write_map(tmp_path, pixels, image="map.pgm", **fields):
    Image.fromarray(np.asarray(pixels, dtype=np.uint8)).save(tmp_path / image)
    doc = {"image": image, "resolution": 0.1, "origin": [1.0, -2.0, 0.0], "negate": 0,
           "occupied_thresh": 0.65, "free_thresh": 0.196}
    doc.update(fields)
    lines = [f"{k}: {v}" for k, v in doc.items() if v is not None]
    (tmp_path / "map.yaml").write_text("\n".join(lines) + "\n")
    return tmp_path / "map.yaml"


def test_pgm_trinary_and_row_flip(tmp_path):
    pixels = np.full((4, 6), 254, np.uint8)
    pixels[0, 5] = 0  # top-right pixel: occupied, largest y
    pixels[3, 0] = 205  # bottom-left: unknown
    grid = load_map_yaml(write_map(tmp_path, pixels))
    assert (grid.size_x, grid.size_y) == (6, 4)
    assert grid.occupancy[3, 5] == 100
    assert grid.occupancy[0, 0] == -1
    assert grid.occupancy[1, 1] == 0
    assert (grid.origin_x, grid.origin_y, grid.resolution) == (1.0, -2.0, 0.1)
    assert grid.is_occupied_at(1.55, -1.65)


def test_png_and_negate(tmp_path):
    pixels = np.zeros((3, 3), np.uint8)
    pixels[1, 1] = 255
    grid = load_map_yaml(write_map(tmp_path, pixels, image="map.png", negate=1))
    assert grid.occupancy[1, 1] == 100 and grid.occupancy[0, 0] == 0


def test_threshold_arithmetic():
    occ = occupancy_from_pixels(np.array([[0, 89, 90, 205, 205, 254]]), False, 0.65, 0.196)
    # p = (255 - v) / 255: 1.0, 0.651, 0.647, 0.196, 0.196, 0.0039
    assert occ.tolist() == [[100, 100, -1, -1, -1, 0]]


def test_round_trip(tmp_path):
    occ = np.zeros((5, 7), bool)
    occ[2, 3] = True
    grid = GridMap.from_occupied(occ, 0.05, -1.0, 2.0)
    loaded = load_map_yaml(save_map_yaml(grid, tmp_path / "world.yaml"))
    assert np.array_equal(loaded.occupied, occ)
    assert (loaded.origin_x, loaded.origin_y) == (-1.0, 2.0)


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"resolution": None}, "missing field 'resolution'"),
        ({"resolution": "abc"}, "field 'resolution' must be a float"),
        ({"resolution": -1}, "'resolution' must be > 0"),
        ({"origin": "[1, 2]"}, "field 'origin'"),
        ({"occupied_thresh": 0.1}, "free_thresh <= occupied_thresh"),
        ({"mode": "weird"}, "field 'mode'"),
    ],
)
def test_malformed_map_files_name_the_field(tmp_path, fields, message):
    path = write_map(tmp_path, np.full((3, 3), 254), **fields)
    with pytest.raises(MapFormatError, match=message):
        load_map_yaml(path)


def test_unreadable_image_and_yaml(tmp_path):
    path = write_map(tmp_path, np.full((3, 3), 254))
    (tmp_path / "map.pgm").unlink()
    with pytest.raises(MapFormatError, match="map.pgm: map image not found"):
        load_map_yaml(path)
    (tmp_path / "map.pgm").write_bytes(b"not an image")
    with pytest.raises(MapFormatError, match="cannot read map image"):
        load_map_yaml(path)
    path.write_text("image: [unclosed\n")
    with pytest.raises(MapFormatError, match="not valid YAML"):
        load_map_yaml(path)
    with pytest.raises(MapFormatError, match="not found"):
        load_map_yaml(tmp_path / "nope.yaml")

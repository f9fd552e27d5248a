"""The plants' pictures (sims.pictures.plants): drawn where the plant is, the same every time."""

import numpy as np
import pytest

from sims.config import load
from sims.pictures.plants import render


@pytest.mark.parametrize("setup", ["A", "B"])
def test_the_grip_is_drawn_where_the_camera_projects_it_and_the_picture_repeats(setup):
    config = load()
    picture = render(config, setup, width=320, height=240)
    assert picture.rgb.shape == (240, 320, 3) and picture.rgb.dtype == np.uint8
    u, v = (round(c) for c in picture.points["grip"])
    r, g, b = (int(x) for x in picture.rgb[v, u])
    assert r > 150 and r > b + 60, (r, g, b)  # the grip's orange, not the white background
    again = render(config, setup, width=320, height=240)
    assert again.rgb.tobytes() == picture.rgb.tobytes() and again.points == picture.points

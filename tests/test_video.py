"""sd2_sim.visual.FrameRecorder: the one video path of the sim node and the batch runner."""
import numpy as np
import pytest
from PIL import Image

from sd2_sim.visual import FrameRecorder


class FakeSim:
    """Render a frame whose colour is the number of renders so far (which tick made which frame)."""

    def __init__(self):
        self.renders = 0
        self.views = []

    def render(self, width, height, **view):
        self.renders += 1
        self.views.append(view)
        return np.full((height, width, 3), 10 * self.renders, dtype=np.uint8)


def test_frames_every_n_ticks_into_a_gif(tmp_path):
    path = tmp_path / "run1.gif"
    rec, sim = FrameRecorder(str(path), every=25, control_period=0.028, width=32, height=24), FakeSim()
    for tick in range(101):
        rec.on_tick(tick, sim)
    assert sim.renders == 5                      # ticks 0, 25, 50, 75, 100
    assert rec.close() == 5 and path.exists()
    with Image.open(path) as im:
        assert im.n_frames == 5 and im.size == (32, 24)
        # 25 ticks of 28 ms = 0.7 s of sim time per frame, shown at 4x real time: 175 ms
        assert im.info["duration"] in (170, 180)     # GIF stores centiseconds
    assert not list(tmp_path.glob("*.tmp*"))     # written atomically
    # the default view: from the robot's right side, the slope in profile
    assert sim.views[0] == {"azimuth": 90.0, "elevation": -8.0, "distance": 1.7}


def test_view_from_the_sim_node_parameters(tmp_path):
    from sd2_common.params import resolve
    from sd2_sim.config import SIM_SPECS
    p = resolve(SIM_SPECS, {"video_path": str(tmp_path / "v.gif"), "video_width": 48, "video_height": 30,
                            "video_azimuth": 145.0}, "sim_node")
    rec, sim = FrameRecorder.from_params(p, 0.028), FakeSim()
    rec.on_tick(0, sim)
    assert (rec.width, rec.height) == (48, 30) and sim.views[0]["azimuth"] == 145.0


def test_no_path_renders_nothing(tmp_path):
    rec, sim = FrameRecorder("", every=1, control_period=0.028), FakeSim()
    for tick in range(10):
        rec.on_tick(tick, sim)
    assert sim.renders == 0 and rec.close() == 0


def test_bad_every_is_refused():
    with pytest.raises(ValueError, match="video_every"):
        FrameRecorder("x.gif", every=0, control_period=0.028)

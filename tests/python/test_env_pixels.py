"""CatchEnv's pixels: render_mode="rgb_array" (chase view, upward camera) and the image observation (docs/PYTHON.md "Pixels")."""

import pickle

import numpy as np
import pytest

from rmpcatch.env import CatchEnv, ClosedEnvError

from conftest import ANALYTIC, scenario

CATCH = scenario("catch_linear_2ms")


def chase_pd(obs):
    """Follow 4 m under the estimate (the vector part of the observation)."""
    rel, rel_v = obs[13:16] + [0.0, 0.0, -4.0], obs[16:19]
    return np.clip(1.5 * rel + 1.2 * rel_v, -5.0, 5.0) if obs[19] > 0 else -obs[3:6]


def test_render_is_none_without_a_render_mode():
    env = CatchEnv(CATCH, overrides=ANALYTIC)
    env.reset(seed=1)
    assert env.render_mode is None and env.render() is None
    assert "rgb_array" in env.metadata["render_modes"]


@pytest.mark.parametrize("view, size", [("chase", (480, 270)), ("camera", (320, 240)), ("camera", (64, 48))])
def test_render_returns_an_rgb_array_of_the_view(view, size):
    env = CatchEnv(CATCH, overrides=ANALYTIC, render_mode="rgb_array", render_view=view,
                   render_size=None if size in ((480, 270), (320, 240)) else size)
    env.reset(seed=1)
    img = env.render()
    assert img.shape == (size[1], size[0], 3) and img.dtype == np.uint8
    assert img.std() > 5  # a picture, not a blank buffer
    env.step(np.zeros(3))
    assert env.render().shape == img.shape


def test_renders_are_the_same_for_a_seed_and_differ_between_seeds():
    def pictures(seed):
        env = CatchEnv(CATCH, overrides=ANALYTIC, render_mode="rgb_array", render_view="chase")
        obs, _ = env.reset(seed=seed)
        out = [env.render()]
        for _ in range(10):
            obs, *_ = env.step(chase_pd(obs))
        out.append(env.render())
        env2 = CatchEnv(CATCH, overrides=ANALYTIC, render_mode="rgb_array", render_view="camera")
        env2.reset(seed=seed)
        out.append(env2.render())
        return out

    a, b, c = pictures(3), pictures(3), pictures(4)
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    assert not all(np.array_equal(x, y) for x, y in zip(a, c))


def test_image_observation_shape_space_and_determinism():
    def episode(seed):
        env = CatchEnv(CATCH, overrides=ANALYTIC, image_observation=64)
        obs, _ = env.reset(seed=seed)
        frames = [obs["image"]]
        for _ in range(15):
            obs, *_ = env.step(chase_pd(obs["state"]))
            frames.append(obs["image"])
        return env, obs, frames

    env, obs, a = episode(2)
    assert set(obs) == {"state", "image"} and obs["state"].shape == (25,) and obs["state"].dtype == np.float64
    assert obs["image"].shape == (64, 64, 3) and obs["image"].dtype == np.uint8
    assert env.observation_space["image"].shape == (64, 64, 3) and env.observation_space.contains(obs)
    _, _, b = episode(2)
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    assert not np.array_equal(a[0], a[-1])  # the camera moves with the carrier


def test_the_target_above_the_carrier_shows_in_the_image():
    # Hover under the target: the same camera with the target moved far away
    # (beside, not above) is the empty sky; the difference is the target's pixels.
    def image(start):
        env = CatchEnv(scenario("catch_stationary"), overrides={**ANALYTIC, "target.start": "absolute", "target.position": start},
                       image_observation=64)
        obs, _ = env.reset(seed=1)
        return obs["image"].astype(int)

    above = image([0.0, 0.0, 16.0])  # 6 m above the carrier's start (0, 0, 10)
    empty = image([200.0, 0.0, 16.0])
    diff = np.abs(above - empty).sum(axis=2)
    assert diff.max() > 60, diff.max()
    rows, cols = np.nonzero(diff > 30)
    assert len(rows) >= 1 and abs(rows.mean() - 31.5) < 8 and abs(cols.mean() - 31.5) < 8  # near the centre


def test_bad_pixel_arguments_are_one_line_value_errors():
    for kwargs, message in [({"render_mode": "human"}, "render_mode: must be None or 'rgb_array'"),
                            ({"render_view": "top"}, "render_view: must be 'chase' or 'camera'"),
                            ({"render_size": (10, 10)}, r"render_size: must be \(width, height\)"),
                            ({"render_size": 64}, r"render_size: must be \(width, height\)"),
                            ({"image_observation": 4}, r"image_observation: must be None or the image's side"),
                            ({"image_observation": True}, r"image_observation: must be None")]:
        with pytest.raises(ValueError, match=message):
            CatchEnv(CATCH, overrides=ANALYTIC, **kwargs)


def test_render_before_reset_and_after_close():
    env = CatchEnv(CATCH, overrides=ANALYTIC, render_mode="rgb_array")
    with pytest.raises(ValueError, match=r"render\(\) before reset\(\)"):
        env.render()
    copy = pickle.loads(pickle.dumps(env))  # the pixel arguments travel with the env
    assert (copy.render_mode, copy.render_view, copy.render_size) == ("rgb_array", "chase", (480, 270))
    env.reset(seed=1)
    env.close()
    with pytest.raises(ClosedEnvError):
        env.render()


def test_image_is_drawn_at_camera_frames_and_held_between():
    # 50 Hz steps, a 30 Hz camera: one picture per step with a new frame (and one at reset),
    # the image unchanged on the steps without one.
    env = CatchEnv(CATCH, overrides=ANALYTIC, image_observation=32)
    obs, _ = env.reset(seed=5)
    renders0 = env._c.image_renders
    assert renders0 == 1
    images, changed_steps = [obs["image"]], 0
    for _ in range(50):
        before = env._c.image_renders
        obs, *_ = env.step(chase_pd(obs["state"]))
        drawn = env._c.image_renders - before
        assert drawn in (0, 1)
        if drawn == 0:
            assert np.array_equal(obs["image"], images[-1])  # held
        changed_steps += drawn
        images.append(obs["image"])
    assert 28 <= changed_steps <= 32, changed_steps  # 30 frames in 1 s
    assert not np.array_equal(images[0], images[-1])


def test_image_at_a_low_action_rate_is_one_picture_per_step():
    # 10 Hz steps hold three 30 Hz frames each: only the newest is drawn.
    env = CatchEnv(CATCH, overrides=ANALYTIC, action_rate_hz=10, image_observation=16)
    obs, _ = env.reset(seed=5)
    for _ in range(10):
        obs, *_ = env.step(np.zeros(3))
    assert env._c.image_renders == 11


def test_image_without_the_sky_is_black_around_the_target():
    def image(sky, start):
        env = CatchEnv(scenario("catch_stationary"), overrides={**ANALYTIC, "target.start": "absolute", "target.position": start},
                       image_observation=32, image_sky=sky)
        obs, _ = env.reset(seed=1)
        return obs["image"].astype(int)

    with_sky, black = image(True, [0.0, 0.0, 16.0]), image(False, [0.0, 0.0, 16.0])
    assert with_sky[0, 0].sum() > 100 and black[0, 0].sum() == 0  # a corner: sky / none
    rows, cols = np.nonzero(black.sum(axis=2) > 30)
    assert len(rows) >= 1 and abs(rows.mean() - 15.5) < 5 and abs(cols.mean() - 15.5) < 5  # the target
    assert np.array_equal(image(False, [200.0, 0.0, 16.0]), np.zeros_like(black))  # nothing in view: all black
    with pytest.raises(ValueError, match=r"image_sky: must be True"):
        CatchEnv(CATCH, overrides=ANALYTIC, image_observation=16, image_sky="no")

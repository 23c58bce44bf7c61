"""Every bound function refuses bad input with one line, as the command line does."""
import numpy as np
import pytest


def one_line(e):
    text = str(e.value)
    assert "\n" not in text
    return text


def test_unknown_cameras_and_sensors(throwcam, scene):
    with pytest.raises(throwcam.InputError) as e:
        throwcam.observe(scene, cameras=["C1", "C9"], sensor="analytic")
    assert "no camera named 'C9'" in one_line(e)
    with pytest.raises(throwcam.InputError) as e:
        throwcam.observe(scene, sensor="magic")
    assert one_line(e) == "sensor: must be 'image' or 'analytic', found 'magic'"
    with pytest.raises(throwcam.InputError):
        throwcam.analytic_error(scene, ["C9"])
    with pytest.raises(throwcam.InputError):
        throwcam.analytic_error(scene, [{"position_m": [1, 1, 1]}])
    with pytest.raises(throwcam.InputError):
        throwcam.analytic_error(scene, [])


def test_bad_plan_grid_and_subsets_options(throwcam, scene):
    with pytest.raises(throwcam.InputError) as e:
        throwcam.plan(scene, strategy="random")
    assert "'joint' or 'greedy'" in one_line(e)
    with pytest.raises(throwcam.InputError):
        throwcam.plan(scene, cameras=0)
    with pytest.raises(throwcam.InputError):
        throwcam.plan(scene, aim="up")
    with pytest.raises(throwcam.InputError):
        throwcam.grid(scene, spacing_mm=5)
    with pytest.raises(throwcam.InputError) as e:
        throwcam.grid(scene, spacing_mm=10)
    assert "spacing_mm: a dense grid at 10 mm over the search box" in one_line(e)
    assert "(a larger spacing_mm, or max_work=" in one_line(e)
    with pytest.raises(throwcam.InputError):
        throwcam.subsets(scene, min_size=3, max_size=2)


def test_a_study_field_error_found_after_loading_names_the_field(throwcam, scene):
    d = scene.to_dict()
    d["cameras"] = d["cameras"][:1]
    one = throwcam.load_study(d)
    with pytest.raises(throwcam.InputError) as e:
        throwcam.subsets(one)
    assert one_line(e).startswith("<study dict>:")
    assert "subsets needs at least two cameras" in str(e.value)
    d = scene.to_dict()
    d["cameras"] = []
    d["planner"]["keep_out"] = [{"name": "everything", "min_m": [-9, -9, -9], "max_m": [9, 9, 9]}]
    with pytest.raises(throwcam.InputError) as e:
        throwcam.grid(throwcam.load_study(d))
    assert one_line(e).startswith("<study dict>:")
    assert "no grid position is feasible" in str(e.value)


def test_bad_observed_positions(throwcam, scene):
    with pytest.raises(throwcam.InputError):
        throwcam.predict(scene, np.zeros((12, 2)))
    with pytest.raises(throwcam.InputError) as e:
        throwcam.predict(scene, np.zeros((2, 3)))
    assert "at least 3 observed positions" in one_line(e)
    with pytest.raises(throwcam.InputError):
        throwcam.predict(scene, np.zeros((12, 3)), models=["oracle"])
    with pytest.raises(throwcam.InputError):
        throwcam.predict(scene, np.zeros((12, 3)), models=["bilstm"], model_file="/nonexistent.pt")


def test_a_study_asking_for_too_much_work_is_refused_until_max_work_lifts_it(throwcam, scene):
    d = scene.to_dict()
    d["launch"]["throws"] = 10000000
    with pytest.raises(throwcam.InputError) as e:
        throwcam.load_study(d)
    assert one_line(e).endswith(
        "'launch.throws': 10000000 throws x 17 frames x 4 cameras = 6.8e+08 camera frames, "
        "more than the limit of 1e+08 (max_work=680000000 lifts it)")
    assert throwcam.load_study(d, max_work=7e8).to_dict()["launch"]["throws"] == 10000000

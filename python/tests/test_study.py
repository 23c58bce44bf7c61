"""load_study: from a file, from a dict, the round trip, and bad input."""
import pytest


def test_loads_the_papers_scene_as_written(scene):
    assert scene.name == "paper-scene"
    assert scene.seed == 42
    assert scene.cameras == ["C1", "C2", "C3", "C4"]
    assert scene.warnings == []


def test_dict_round_trip_gives_the_same_resolved_study(throwcam, scene):
    again = throwcam.load_study(scene.to_dict())
    assert again.to_yaml() == scene.to_yaml()


def test_a_changed_dict_is_a_changed_study(throwcam, scene):
    d = scene.to_dict()
    d["seed"] = 7
    d["launch"]["throws"] = 3
    s = throwcam.load_study(d)
    assert s.seed == 7
    assert "throws: 3" in s.to_yaml()


def test_bad_file_raises_input_error_with_file_line_and_column(throwcam, tmp_path, small_scene):
    bad = tmp_path / "bad.yaml"
    bad.write_text(small_scene.read_text().replace("radius_m: 0.0322", "radius_m: -1"))
    with pytest.raises(throwcam.InputError) as e:
        throwcam.load_study(str(bad))
    assert str(e.value) == f"{bad}:8:13: 'object.radius_m' must be > 0, found -1"
    assert isinstance(e.value, ValueError)


def test_missing_file_and_bad_dict(throwcam, scene):
    with pytest.raises(throwcam.InputError, match="cannot open the study file"):
        throwcam.load_study("/nonexistent/study.yaml")
    d = scene.to_dict()
    d["object"]["radius_m"] = "big"
    with pytest.raises(throwcam.InputError, match="'object.radius_m' must be a number"):
        throwcam.load_study(d)
    d = scene.to_dict()
    d["object"]["mass_kgs"] = 1.0
    with pytest.raises(throwcam.InputError, match="unknown key 'mass_kgs' in 'object'"):
        throwcam.load_study(d)


def test_unknown_prediction_camera_is_the_fields_error(throwcam, scene):
    d = scene.to_dict()
    d["prediction"]["cameras"] = ["C1", "C9"]
    with pytest.raises(throwcam.InputError, match=r"prediction.cameras\[1\]|no camera named 'C9'"):
        throwcam.load_study(d)

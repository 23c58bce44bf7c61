"""A 180-degree fisheye end to end (studies/fisheye/scene.yaml: equidistant lens, 1920 x 1200,
f = 382 px, its own calibrate-noise table): `check-model` agrees with the image pipeline on
error and lost frames, `observe` reconstructs through the image pipeline what the analytic
sensor predicts, and `plan` finds a camera that validates on fresh throws (exit 0), whose
exported camera_info carries the equidistant model."""
import json
import os
import pathlib
import statistics
import subprocess

import pytest
import yaml

SOURCE = pathlib.Path(os.environ.get("THROWCAM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
EXE = os.environ.get("THROWCAM_EXE", str(SOURCE / "build/release/app/throwcam"))
STUDY = SOURCE / "studies/fisheye/scene.yaml"


def throwcam(*args, expect=0):
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == expect, r.stdout + r.stderr
    return r


def test_the_study_is_a_180_degree_fisheye():
    study = yaml.safe_load(STUDY.read_text())
    sensor = study["sensor"]
    assert sensor["lens"] == "equidistant"
    f_px = sensor["focal_length_m"] / sensor["pixel_pitch_m"]
    # 90 degrees off the axis at the image's half height: a 180-degree image circle.
    assert abs(f_px * 3.141592653589793 / 2 - sensor["resolution_px"][1] / 2) < 1.0
    noise = study["imaging"]["noise_model"]
    assert noise["max_off_axis_deg"] < 90 and len(noise["off_axis_deg"]) >= 2


def test_check_model_agrees_with_the_image_pipeline(tmp_path):
    throwcam("check-model", STUDY, "--poses", 6, "--throws", 3, "--quiet", "--out", tmp_path / "cm")
    s = json.loads((tmp_path / "cm/summary.json").read_text())
    ratio = s["ratio_measured_over_predicted"]
    assert 0.8 <= ratio["median"] <= 1.25, ratio
    assert ratio["poses_within_0.67_1.5"] >= 5, ratio
    assert s["lost_frames_per_throw"]["worst_difference"] < 0.5, s
    assert s["spearman_rank_correlation"] > 0.7, s


def test_observe_reconstructs_what_the_model_predicts(tmp_path):
    study = yaml.safe_load(STUDY.read_text())
    study["plant_file"] = str(SOURCE / "studies/paper/lab.yaml")
    study["launch"]["throws"] = 4
    study["cameras"] = study["cameras"][:2]  # C1 and C2, behind the launch
    path = tmp_path / "two.yaml"
    path.write_text(yaml.safe_dump(study))
    image = tmp_path / "image"
    throwcam("observe", path, "--quiet", "--out", image)
    analytic = tmp_path / "analytic"
    throwcam("observe", path, "--sensor", "analytic", "--quiet", "--out", analytic)
    si = json.loads((image / "summary.json").read_text())
    sa = json.loads((analytic / "summary.json").read_text())
    predicted = sa["predicted_total_error_mm"]
    assert 0.67 <= si["total_error_mm"] / predicted <= 1.5, (si["total_error_mm"], predicted)
    assert si["lost_frames"] == sa["lost_frames"] == 0


def test_plan_validates_and_exports_the_lens(tmp_path):
    out = tmp_path / "plan"
    throwcam("plan", STUDY, "--cameras", 1, "--quiet", "--out", out)
    s = json.loads((out / "summary.json").read_text())
    assert s["validated"] is True
    v = s["validation"]
    assert v["measured_lost_frames"] == 0
    assert 0.8 <= v["measured_error_mm"] / v["predicted_error_mm"] <= 1.25, v
    throwcam("export", STUDY, "--plan", out, "--format", "ros2,camera_info", "--out",
             tmp_path / "ros")
    assert (tmp_path / "ros/cameras.launch.py").is_file()
    info = yaml.safe_load((tmp_path / "ros/camera_info/P1.yaml").read_text())
    assert info["distortion_model"] == "equidistant"
    assert info["image_width"] == 1920 and info["image_height"] == 1200

"""The workflows through Python against the same work through the command line."""
import csv
import json
import math

import numpy as np
import pytest

from conftest import SCENE, run_cli


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_simulate_gives_the_cli_trajectories(throwcam, small_scene, tmp_path):
    r = throwcam.simulate(throwcam.load_study(str(small_scene)))
    code, _, err = run_cli("simulate", small_scene, "--quiet", "--out", tmp_path / "sim")
    assert code == 0, err
    rows = read_csv(tmp_path / "sim/trajectory.csv")
    assert r["position_m"].shape == (len(rows), 3)
    cli = np.array([[float(x[k]) for k in ("x_m", "y_m", "z_m")] for x in rows])
    np.testing.assert_allclose(r["position_m"], cli, atol=1e-9)
    assert r["throw"][-1] == 5
    # The catch points cross the plane y = 2.9 m.
    np.testing.assert_allclose(r["catch_m"][:, 1], 2.9, atol=1e-9)
    assert r["throws_reaching_catch_plane"] == 6


def test_observe_gives_the_cli_summary(throwcam, small_scene, tmp_path):
    s = throwcam.load_study(str(small_scene))
    for sensor in ("analytic", "image"):
        r = throwcam.observe(s, cameras=["C1", "C3"], sensor=sensor)
        out = tmp_path / sensor
        code, _, err = run_cli("observe", small_scene, "--cameras", "C1,C3", "--sensor", sensor,
                               "--quiet", "--out", out)
        assert code == 0, err
        summary = json.loads((out / "summary.json").read_text())
        assert r["total_error_mm"] == summary["total_error_mm"]
        assert r["lost_frames"] == summary["lost_frames"]
        errors = [float(x["error_mm"]) for x in read_csv(out / "errors.csv")]
        np.testing.assert_allclose(r["error_mm"], errors, atol=5e-4)
    # Eq. 3.2: the total is the sum over frames of the per-frame errors, averaged over throws.
    per_throw = [np.nansum(r["error_mm"][r["throw"] == t]) for t in range(6)]
    assert math.isclose(np.mean(per_throw), r["total_error_mm"], rel_tol=1e-12)


def test_grid_gives_the_cli_best_positions(throwcam, small_scene, tmp_path):
    r = throwcam.grid(throwcam.load_study(str(small_scene)))
    code, _, err = run_cli("grid", small_scene, "--quiet", "--out", tmp_path / "g")
    assert code == 0, err
    best = read_csv(tmp_path / "g/best.csv")
    for s, row in enumerate(best):
        p = r["position_m"][r["best_per_sub_trajectory"][s]]
        assert [round(v * 1000) for v in p] == [int(row[k]) for k in ("x_mm", "y_mm", "z_mm")]
    summary = json.loads((tmp_path / "g/summary.json").read_text())
    assert r["evaluations"] == summary["evaluations"]
    assert r["total_error_mm"][r["best_total"]] == summary["total_error_mm"]


def test_plan_of_three_free_cameras_equals_the_cli_plan_byte_for_byte(throwcam, scene, tmp_path):
    options = dict(cameras=3, aim="free", strategy="greedy", global_evaluations=1500,
                   local_evaluations=600, validate_throws=2)
    r = throwcam.plan(scene, **options)
    code, _, err = run_cli("plan", SCENE, "--cameras", 3, "--aim", "free", "--strategy", "greedy",
                           "--global-evaluations", 1500, "--local-evaluations", 600,
                           "--validate-throws", 2, "--quiet", "--out", tmp_path / "p")
    assert code == 0, err
    lines = ["camera,x_m,y_m,z_m,yaw_deg,pitch_deg"]
    for c in r["cameras"]:
        x, y, z = c["position_m"]
        lines.append(f"{c['name']},{x:.4f},{y:.4f},{z:.4f},{c['yaw_deg']:.3f},{c['pitch_deg']:.3f}")
    assert "\n".join(lines) + "\n" == (tmp_path / "p/plan.csv").read_text()
    summary = json.loads((tmp_path / "p/summary.json").read_text())
    for mine, theirs in zip(r["cameras"], summary["poses"]):
        assert mine["position_m"] == theirs["position_m"]  # exactly, not to 4 decimals
    assert r["total_error_mm"] == summary["total_error_mm"]
    assert r["validation"]["measured_total_error_mm"] == \
        summary["validation"]["measured_total_error_mm"]


def test_subsets_and_analytic_error_agree(throwcam, scene):
    r = throwcam.subsets(scene, min_size=2, max_size=3)
    assert r["best_by_size"][3]["cameras"] == "C1+C3+C4"
    row = next(x for x in r["subsets"] if x["cameras"] == "C1+C3+C4")
    direct = throwcam.analytic_error(scene, ["C1", "C3", "C4"])
    assert direct["total_error_mm"] == row["total_error_mm"]
    # A camera given as a pose is the same camera.
    c1 = {"position_m": [-0.2, -0.5, 0.1], "look_at_m": [0, 0, 0]}
    assert throwcam.analytic_error(scene, [c1])["total_error_mm"] == \
        throwcam.analytic_error(scene, ["C1"])["total_error_mm"]


def test_predict_recovers_a_noise_free_flight(throwcam, scene):
    sim = throwcam.simulate(scene)
    first = sim["throw"] == 0
    positions = sim["position_m"][first]
    r = throwcam.predict(scene, positions[:12], models=["physics", "parabola"])
    assert r["frames"] == [12, 13, 14, 15, 16]
    np.testing.assert_allclose(r["physics"]["future_m"], positions[12:17], atol=1e-5)
    np.testing.assert_allclose(r["physics"]["catch_m"], sim["catch_m"][0], atol=1e-5)
    # The drag-free parabola misses by the drag's centimetres.
    assert np.abs(r["parabola"]["future_m"] - positions[12:17]).max() > 1e-3
    # The online filter, fed the same frames one by one, and with every other frame lost.
    e = throwcam.predict(scene, positions[:12], models=["ekf"])
    np.testing.assert_allclose(e["ekf"]["future_m"], positions[12:17], atol=1e-4)
    np.testing.assert_allclose(e["ekf"]["catch_m"], sim["catch_m"][0], atol=1e-4)
    gappy = positions[:12].copy()
    gappy[1::2] = np.nan
    g = throwcam.predict(scene, gappy, models=["ekf"])
    np.testing.assert_allclose(g["ekf"]["catch_m"], sim["catch_m"][0], atol=2e-4)


def test_predict_takes_a_real_captures_stamps(throwcam, scene):
    """Stamps jittered by up to 30 % of the frame period, a fifth of the frames dropped and an
    arbitrary start: the same catch point as on the regular clock."""
    fine = scene.to_dict()
    fine["capture"]["fps"] = 600.0
    fine["capture"]["frames"] = 170
    fine["launch"]["throws"] = 1
    sim = throwcam.simulate(throwcam.load_study(fine))
    rng = np.random.default_rng(3)
    slots = [k for k in range(12) if k % 5 != 3]               # frames 3 and 8 dropped
    rows = [10 * k + (int(rng.integers(-3, 4)) if k else 0) for k in slots]  # +-30 % of 1/60 s
    observed = sim["position_m"][rows]
    t_s = 1000.0 + sim["t_s"][rows]                            # any time base
    r = throwcam.predict(scene, observed, t_s=t_s, models=["physics", "ekf"])
    regular = throwcam.predict(scene, sim["position_m"][0:120:10], models=["physics"])
    assert r["t_s"][0] == pytest.approx(t_s[-1] + 1 / 60)
    for model in ("physics", "ekf"):
        np.testing.assert_allclose(r[model]["catch_m"], sim["catch_m"][0], atol=2e-4)
    np.testing.assert_allclose(r["physics"]["catch_m"], regular["physics"]["catch_m"], atol=1e-5)
    # Stamps that go back are refused at their row.
    bad = t_s.copy()
    bad[4] = bad[3] - 0.001
    with pytest.raises(throwcam.InputError, match=r"t_s\[4\].*must increase"):
        throwcam.predict(scene, observed, t_s=bad)
    with pytest.raises(throwcam.InputError, match="2 stamps for 10 observed rows"):
        throwcam.predict(scene, observed, t_s=t_s[:2])


def test_estimate_on_raw_detections_is_the_clis_and_finds_the_catch(throwcam, small_scene, tmp_path):
    code, _, err = run_cli("render", small_scene, "--cameras", "C1,C3,C4", "--quiet", "--out",
                           tmp_path / "rec")
    assert code == 0, err
    code, _, err = run_cli("track", small_scene, "--images", tmp_path / "rec", "--quiet",
                           "--out", tmp_path / "track")
    assert code == 0, err
    detections = tmp_path / "track/detections.csv"
    code, _, err = run_cli("predict", small_scene, "--detections", detections, "--quiet",
                           "--out", tmp_path / "predict")
    assert code == 0, err
    study = throwcam.load_study(str(small_scene))
    e = throwcam.estimate(study, str(detections))
    assert e["cameras"] == ["C1", "C3", "C4"]
    rows = read_csv(tmp_path / "predict/online.csv")
    assert len(rows) == len(e["frame"]) == 17
    assert math.isnan(e["catch_m"][0, 0])  # one frame: no estimate yet
    for k in range(1, 17):
        cli = [float(rows[k][c]) for c in ("catch_x_m", "catch_y_m", "catch_z_m")]
        np.testing.assert_allclose(e["catch_m"][k], cli, atol=2e-6)
    # Against the truth: the flight's own crossing of the plane, to a tenth of a millimetre.
    sim = throwcam.simulate(study)
    np.testing.assert_allclose(e["catch_m"][-1], sim["catch_m"][0], atol=1e-4)
    assert (e["catch_sigma_m"][-1] > 0).all() and (e["catch_sigma_m"][-1] < 1e-4).all()
    with pytest.raises(throwcam.InputError, match="detections.csv"):
        throwcam.estimate(study, str(tmp_path / "detections.csv"))


def test_plans_on_mounts_name_them_and_stay_on_them(throwcam, scene):
    d = scene.to_dict()
    d["planner"]["aim"] = "free"
    d["planner"]["mounts"] = [
        {"name": "wall", "corner_m": [2.0, 0.0, -0.5], "edge_u_m": [0, 3.0, 0], "edge_v_m": [0, 0, 2.0]},
        {"name": "pole", "kind": "pole", "base_m": [-1.0, 3.0, -0.5], "top_m": [-1.0, 3.0, 1.5]},
    ]
    plan = throwcam.plan(throwcam.load_study(d), cameras=2, global_evaluations=60,
                         local_evaluations=30, validate_throws=0)
    for c in plan["cameras"]:
        x, y, z = c["position_m"]
        if c["mount"] == "wall":
            assert x == pytest.approx(2.0) and -1e-9 <= y <= 3.0 + 1e-9 and -0.5 - 1e-9 <= z <= 1.5 + 1e-9
        else:
            assert c["mount"] == "pole"
            assert (x, y) == (pytest.approx(-1.0), pytest.approx(3.0))


def test_observe_fresh_throws_and_lost_probabilities(throwcam, small_scene):
    study = throwcam.load_study(str(small_scene))
    first = throwcam.observe(study, sensor="analytic", throws=2, first_throw=4)
    all_six = throwcam.observe(study, sensor="analytic")
    last_two = all_six["throw"] >= 4
    np.testing.assert_array_equal(first["throw"], all_six["throw"][last_two])
    np.testing.assert_array_equal(first["predicted_error_mm"], all_six["predicted_error_mm"][last_two])
    p = first["predicted_lost_probability"]
    assert p.shape == first["error_mm"].shape and ((p >= 0) & (p <= 1)).all()
    with pytest.raises(throwcam.InputError, match="first_throw"):
        throwcam.observe(study, sensor="analytic", first_throw=-1)


def test_scene_view_is_the_pages_data(throwcam, scene, tmp_path):
    """The same scene as `throwcam view` writes into view.html, as Python data."""
    (tmp_path / "plan").mkdir()
    (tmp_path / "plan" / "plan.yaml").write_text(
        "cameras:\n  - name: P1\n    position_m: [0.05, -0.17, 0.03]\n    yaw_deg: -20\n"
        "    pitch_deg: -7\n")
    v = throwcam.scene_view(scene, plan=str(tmp_path / "plan"))
    assert [c["name"] for c in v["cameras"]] == ["C1", "C2", "C3", "C4", "P1"]
    assert v["cameras"][4]["group"] == "plan" and v["cameras"][4]["position_m"] == [0.05, -0.17, 0.03]
    assert [s["name"] for s in v["sets"]] == ["study", "plan"]
    assert len(v["frames_m"]) == len(v["sets"][0]["frames"]) == 17
    for s in v["sets"]:
        lost = sum(f["error_mm"] is None for f in s["frames"])
        assert s["lost_frames"] == lost
    code, _, err = run_cli("view", SCENE, "--plan", tmp_path / "plan", "--quiet", "--out", tmp_path / "v")
    assert code == 0, err
    import json, re
    html = (tmp_path / "v" / "view.html").read_text()
    data = json.loads(re.search(r'<script id="scene-data" type="application/json">(.*?)</script>', html, re.S).group(1))
    for mine, page in zip(v["cameras"], data["cameras"]):
        assert [f["seen"] for f in mine["frames"]] == [f["seen"] for f in page["frames"]]
        assert [f["error_mm"] for f in mine["frames"]] == [f["error_mm"] for f in page["frames"]]


def test_identify_is_the_clis(throwcam, tmp_path):
    """identify on the Ball Butler's recordings (data/real/jugglebot, MIT): the same fits and
    the same study fragment as `throwcam identify`, and a bad recording is an InputError."""
    from conftest import SOURCE
    study_file = SOURCE / "studies/ballbutler/launcher.yaml"
    session = str(SOURCE / "data/real/jugglebot/ballbutler/session4.json")
    r = throwcam.identify(throwcam.load_study(str(study_file)), [session], align=True)
    code, _, err = run_cli("identify", study_file, "--align", "--flights", session, "--quiet",
                           "--out", tmp_path / "cli")
    assert code == 0, err
    with open(tmp_path / "cli" / "flights.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(r["flights"]) and r["launches"] >= 10
    for row, fit in zip(rows, r["flights"]):
        assert row["kind"] == fit["kind"]
        assert float(row["rms_mm"]) == pytest.approx(fit["rms_mm"], abs=1e-3)
        assert float(row["drag_coefficient"]) == pytest.approx(fit["drag_coefficient"], abs=1e-5)
    assert (tmp_path / "cli" / "identified.yaml").read_text() == r["identified_yaml"]
    # The model error field the fragment names, as the command wrote it; it explains part of the
    # residual on the half of the flights it was not learned from.
    assert (tmp_path / "cli" / "model_error.csv").read_text() == r["model_error_csv"]
    assert "model_error: model_error.csv" in r["identified_yaml"]
    assert r["model_error_corrected_rms_mm"] < r["model_error_residual_rms_mm"]
    assert r["rms_mm"]["median"] < 2.5
    assert 0.98 < r["gravity_scale"] < 1.0
    bad = tmp_path / "bad.csv"
    bad.write_text("t_s,x_m,y_m,z_m\n0,0,0,0\n0,1,1,1\n")
    with pytest.raises(throwcam.InputError, match="bad.csv:3"):
        throwcam.identify(throwcam.load_study(str(study_file)), [str(bad)])


def test_calibrate_rig_is_the_clis(throwcam, tmp_path):
    """calibrate_rig on three throws rendered by a true rig within the study's tolerances: the
    same refined rig as `throwcam calibrate-rig`, and a folder that is not a recording is an
    InputError naming it."""
    from conftest import SOURCE
    text = (SOURCE / "studies/calibration/self-calibration.yaml").read_text().replace(
        "plant_file: ../paper/lab.yaml", f"plant_file: {SOURCE}/studies/paper/lab.yaml")
    study_file = tmp_path / "calibration.yaml"
    study_file.write_text(text)
    dirs = []
    for t in range(3):
        d = tmp_path / f"throw{t}"
        code, _, err = run_cli("render", study_file, "--cameras", "C1,C2,C3", "--rig", "1",
                               "--throw", str(t), "--quiet", "--out", d)
        assert code == 0, err
        dirs.append(str(d))
    r = throwcam.calibrate_rig(throwcam.load_study(str(study_file)), images=dirs)
    code, _, err = run_cli("calibrate-rig", study_file, "--images", *dirs, "--quiet", "--out",
                           tmp_path / "cli")
    assert code == 0, err
    assert (tmp_path / "cli" / "rig.yaml").read_text() == r["rig_yaml"]
    assert [c["name"] for c in r["cameras"]] == ["C1", "C2", "C3"]
    for c in r["cameras"]:
        assert c["rms_after_px"] < c["rms_before_px"]
    assert abs(r["cameras"][1]["values"]["clock_s"]["estimate"]) < 5e-3
    assert len(r["throws_curve"]) == 3
    with pytest.raises(throwcam.InputError, match="empty"):
        (tmp_path / "empty").mkdir()
        throwcam.calibrate_rig(throwcam.load_study(str(study_file)), images=[str(tmp_path / "empty")])


def test_network_is_the_clis(throwcam, tmp_path):
    """throwcam.network on the small catalogue's study: the networks the command places, at the
    same prices, errors and poses, the chosen one the cheapest that meets the target."""
    study = SCENE.parent / "network-small.yaml"
    args = dict(target_mm=5.0, max_cameras=2, validate_points=3, validate_throws=0,
                global_evaluations=20, local_evaluations=10)
    r = throwcam.network(throwcam.load_study(str(study)), **args)
    code, _, err = run_cli("network", study, "--target-mm", 5, "--max-cameras", 2,
                           "--validate-points", 3, "--validate-throws", 0,
                           "--global-evaluations", 20, "--local-evaluations", 10, "--no-view",
                           "--quiet", "--out", tmp_path / "net")
    assert code == 0, err
    summary = json.loads((tmp_path / "net/summary.json").read_text())
    assert r["chosen"] == summary["chosen"]
    assert r["unmet"] == ""
    assert r["evaluations"] == summary["evaluations"]
    assert len(r["networks"]) == len(summary["networks"]) >= 2
    for mine, cli in zip(r["networks"], summary["networks"]):
        assert mine["role"] == cli["role"]
        assert mine["price"] == cli["price"]
        assert mine["error_mm"] == cli["error_mm"]
        for a, b in zip(mine["cameras"], cli["cameras"]):
            assert a["hardware"] == b["hardware"]
            assert a["position_m"] == b["position_m"]
    chosen = r["networks"][r["chosen"]]
    assert chosen["role"] == "target" and max(chosen["lane_error_mm"]) <= 5.0
    meeting = [n["price"] for n in r["networks"] if max(n["lane_error_mm"]) <= 5.0]
    assert chosen["price"] == min(meeting)
    assert r["front"] and all(f["price"] > 0 for f in r["front"])
    with pytest.raises(Exception, match="target_mm"):
        throwcam.network(throwcam.load_study(str(study)), target_mm=-1.0)


def test_a_part_flies_as_a_rigid_body_and_the_balls_functions_refuse_it(throwcam, tmp_path):
    """A part's study (object.shape): simulate flies it as the command line does, with each
    frame's orientation; the functions that handle the ball only refuse it at object.shape."""
    from conftest import SOURCE, EXE
    import csv
    import subprocess
    study_file = SOURCE / "studies/parts/cylinder.yaml"
    study = throwcam.load_study(str(study_file))
    r = throwcam.simulate(study)
    assert r["orientation_wxyz"].shape == (r["t_s"].shape[0], 4)
    assert np.allclose(np.linalg.norm(r["orientation_wxyz"], axis=1), 1.0, atol=1e-9)
    assert r["throws_reaching_catch_plane"] == 10
    out = tmp_path / "sim"
    subprocess.run([EXE, "simulate", str(study_file), "--quiet", "--out", str(out)], check=True)
    with open(out / "trajectory.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == r["t_s"].shape[0]
    for i in (0, 5, len(rows) - 1):
        assert abs(float(rows[i]["qw"]) - r["orientation_wxyz"][i][0]) < 1e-8
        assert abs(float(rows[i]["x_m"]) - r["position_m"][i][0]) < 1e-8
    for call in (lambda: throwcam.observe(study, sensor="analytic"),
                 lambda: throwcam.plan(study),
                 lambda: throwcam.analytic_error(study, ["C1"])):
        with pytest.raises(throwcam.InputError) as e:
            call()
        text = str(e.value)
        assert "cylinder.yaml:" in text and "handles the sphere only" in text, text

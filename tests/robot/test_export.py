"""`throwcam export` read back as a robot would: the ROS 2 TransformStamped YAML, the launch
file's static_transform_publisher arguments and the URDF, parsed here with PyYAML, Python's ast
and xml.etree (no ROS on this machine), composed world -> <camera>_link -> <camera>_optical_frame
and compared with plan.yaml's poses, computed here from their yaw, pitch and roll (the study
file's convention), to 1e-9 m and 1e-9 rad. camera_info and OpenCV files are read back by
throwcam itself (`view` re-imports them as calibration files) and by PyYAML."""
import ast
import json
import math
import os
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import yaml

SOURCE = pathlib.Path(os.environ.get("THROWCAM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
EXE = os.environ.get("THROWCAM_EXE", str(SOURCE / "build/release/app/throwcam"))
SCENE = SOURCE / "studies/paper/scene.yaml"
TOL = 1e-9

PLAN = """# Cameras chosen by throwcam plan; paste into a study.
cameras:
  - name: P1
    position_m: [0.048840084815635273, -0.17412374494274435, 0.0258919231063391]
    yaw_deg: -20.320396415928254
    pitch_deg: -7.191369051402704
    roll_deg: 0.0
  - name: P2
    position_m: [1.4206607133425968, 0.074827325959648, -0.17685724502112476]
    yaw_deg: -46.60067934953626
    pitch_deg: 61.9165800083803457
    roll_deg: 12.5
  - name: P3
    position_m: [0.5990490289611596, 3.3153261337947715, -0.4046077551929144]
    yaw_deg: -148.4346673941488
    pitch_deg: 22.28899682890434
    roll_deg: -170.0
"""


def world_from_optical(yaw_deg, pitch_deg, roll_deg):
    """The optical frame's axes (x right, y down, z forward) in the world, as columns: the
    study file's yaw (from +Y toward +X), pitch (above the X-Y plane) and roll (x toward y)."""
    yaw, pitch, roll = (math.radians(a) for a in (yaw_deg, pitch_deg, roll_deg))
    z = np.array([math.sin(yaw) * math.cos(pitch), math.cos(yaw) * math.cos(pitch), math.sin(pitch)])
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    c, s = math.cos(roll), math.sin(roll)
    return np.column_stack([c * x + s * y, -s * x + c * y, z])


def quaternion_matrix(x, y, z, w):
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def rpy_matrix(roll, pitch, yaw):
    """URDF's fixed-axis roll, pitch, yaw: Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def angle_between(a, b):
    """The rotation angle of a^T b, in radians (robust near 0)."""
    d = a.T @ b
    return math.atan2(np.linalg.norm(d - d.T) / math.sqrt(2), np.trace(d) - 1)


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    root = tmp_path_factory.mktemp("export")
    (root / "plan").mkdir()
    (root / "plan" / "plan.yaml").write_text(PLAN)
    subprocess.run([EXE, "export", str(SCENE), "--plan", str(root / "plan"), "--out", str(root / "out"),
                    "--quiet"], check=True)
    return root / "out", yaml.safe_load(PLAN)["cameras"]


def compose(chain, frames):
    """world -> frames[0] -> ... : the last frame's position and rotation in the world."""
    position, rotation = np.zeros(3), np.eye(3)
    for child in frames:
        t, r = chain[child]
        position = position + rotation @ t
        rotation = rotation @ r
    return position, rotation


def check_against_plan(chain, plan):
    for camera in plan:
        name = camera["name"]
        link_p, link_r = compose(chain, [name + "_link"])
        p, r = compose(chain, [name + "_link", name + "_optical_frame"])
        assert np.abs(p - camera["position_m"]).max() < TOL, name
        expected = world_from_optical(camera["yaw_deg"], camera["pitch_deg"], camera["roll_deg"])
        assert angle_between(r, expected) < TOL, name
        # REP 103: the link looks along the optical z, its y is the optical -x, its z the -y.
        assert np.abs(link_r[:, 0] - expected[:, 2]).max() < TOL
        assert np.abs(link_r[:, 1] + expected[:, 0]).max() < TOL
        assert np.abs(link_r[:, 2] + expected[:, 1]).max() < TOL
        assert np.abs(link_p - camera["position_m"]).max() < TOL


def test_ros2_transforms_yaml_gives_back_the_plan(exported):
    out, plan = exported
    data = yaml.safe_load((out / "transforms.yaml").read_text())
    chain = {}
    for t in data["transforms"]:
        tr, q = t["transform"]["translation"], t["transform"]["rotation"]
        chain[t["child_frame_id"]] = (np.array([tr["x"], tr["y"], tr["z"]]),
                                      quaternion_matrix(q["x"], q["y"], q["z"], q["w"]))
        parent = t["header"]["frame_id"]
        assert parent == "world" or parent == t["child_frame_id"].replace("_optical_frame", "_link")
    assert len(chain) == 2 * len(plan)
    check_against_plan(chain, plan)


def test_ros2_launch_file_gives_back_the_plan(exported):
    out, plan = exported
    tree = ast.parse((out / "cameras.launch.py").read_text())
    chain = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, "id", "") == "Node":
            keywords = {k.arg: ast.literal_eval(k.value) for k in node.keywords}
            assert keywords["package"] == "tf2_ros"
            assert keywords["executable"] == "static_transform_publisher"
            args = keywords["arguments"]
            value = {args[i]: args[i + 1] for i in range(0, len(args), 2)}
            chain[value["--child-frame-id"]] = (
                np.array([float(value["--x"]), float(value["--y"]), float(value["--z"])]),
                quaternion_matrix(*(float(value[k]) for k in ("--qx", "--qy", "--qz", "--qw"))))
    assert len(chain) == 2 * len(plan)
    check_against_plan(chain, plan)


def test_urdf_gives_back_the_plan(exported):
    out, plan = exported
    robot = ET.parse(out / "cameras.urdf").getroot()
    assert robot.tag == "robot"
    links = {link.get("name") for link in robot.findall("link")}
    chain = {}
    for joint in robot.findall("joint"):
        assert joint.get("type") == "fixed"
        child = joint.find("child").get("link")
        assert joint.find("parent").get("link") in links and child in links
        origin = joint.find("origin")
        xyz = np.array([float(v) for v in origin.get("xyz").split()])
        rpy = [float(v) for v in origin.get("rpy").split()]
        chain[child] = (xyz, rpy_matrix(*rpy))
    check_against_plan(chain, plan)


def test_json_and_camera_info_and_opencv_hold_the_poses_and_intrinsics(exported):
    out, plan = exported
    data = json.loads((out / "cameras.json").read_text())
    for camera, shown in zip(plan, data["cameras"]):
        assert shown["name"] == camera["name"]
        assert np.abs(np.array(shown["position_m"]) - camera["position_m"]).max() < TOL
        r = np.array(shown["world_from_optical"])
        expected = world_from_optical(camera["yaw_deg"], camera["pitch_deg"], camera["roll_deg"])
        assert angle_between(r, expected) < TOL
        assert angle_between(quaternion_matrix(*shown["quaternion_xyzw"]), expected) < TOL
        info = yaml.safe_load((out / "camera_info" / (camera["name"] + ".yaml")).read_text())
        assert info["camera_matrix"]["data"] == [1000, 0, 375.5, 0, 1000, 239.5, 0, 0, 1]
        assert info["distortion_model"] == "plumb_bob"
        assert (info["image_width"], info["image_height"]) == (752, 480)
        text = (out / "opencv" / (camera["name"] + ".yaml")).read_text()
        # OpenCV's YAML 1.0 header and tags: read as plain YAML once the header is dropped.
        cv = yaml.safe_load(text.split("\n", 1)[1].replace("!!opencv-matrix", ""))
        r_cw = np.array(cv["R_camera_from_world"]["data"]).reshape(3, 3)
        t_cw = np.array(cv["t_camera_from_world"]["data"])
        assert angle_between(r_cw.T, expected) < TOL
        assert np.abs(-r_cw.T @ t_cw - camera["position_m"]).max() < TOL


def test_exported_calibrations_load_back_into_a_study(exported, tmp_path):
    """A study whose cameras take their intrinsics from the exported camera_info and OpenCV
    files loads, and its cameras project as the plan's (throwcam view writes their pixels)."""
    out, plan = exported
    study = yaml.safe_load(SCENE.read_text())
    study["plant_file"] = str(SCENE.parent / study["plant_file"])
    study["launch"]["throws"] = 2
    study["cameras"] = [dict(c, calibration_file=str(out / folder / (c["name"] + ".yaml")))
                        for c, folder in zip(plan, ["camera_info", "opencv", "camera_info"])]
    path = tmp_path / "exported.yaml"
    path.write_text(yaml.safe_dump(study))
    subprocess.run([EXE, "view", str(path), "--out", str(tmp_path / "view"), "--quiet"], check=True)

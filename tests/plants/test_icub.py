"""The iCub's own model in MuJoCo as the plant (``--plant icub``): its servo, its limits
and inertia read against the URDF itself, the errors a user meets, the engines, the
gymnasium environment, the video, and the paper's step on chips 1-3 beside the rotor."""
import json
import math
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np
import pytest

from conftest import optional_package
from relnet.cli.main import main

mujoco = optional_package("mujoco")
icub_models = optional_package("icub_models")

from relnet.control.plant import plant_of  # noqa: E402
from relnet.control.schedules import Step  # noqa: E402
from relnet.errors import SimulationError, UsageError  # noqa: E402
from relnet.plants import icub_model  # noqa: E402
from relnet.plants.icub import ICub, ICubHead  # noqa: E402
from relnet.plants.icub_model import NeckYaw, describe, head_model  # noqa: E402

MODEL = icub_model.DEFAULT_MODEL


def _urdf(name=MODEL):
    return ElementTree.parse(icub_models.get_model_file(name)).getroot()


def _velocity_after(plant, deg_s, seconds):
    """The yaw's velocity (deg/s) every ms while ``deg_s`` is held for ``seconds``."""
    plant.command(deg_s)
    out = []
    for _ in range(round(seconds / 1e-3)):
        plant.advance(1e-3)
        out.append(plant.state()["velocity_deg_s"])
    return np.asarray(out)


def test_the_servo_tracks_a_held_50_deg_s_within_5_percent_after_100_ms():
    plant = ICub().make(0.2, Step())
    v = _velocity_after(plant, 50.0, 0.6)
    assert abs(v[9] - 50) > 10          # it starts from rest: not there at 10 ms
    assert np.all(np.abs(v[99:] - 50.0) <= 2.5), v[99:].min()
    # held by the servo, not set: the torque it needs against the joint's damping
    damping = describe(plant.head.model)["yaw_damping_n_m_s"]
    assert plant.state()["torque_n_m"] == pytest.approx(damping * math.radians(50), rel=0.05)


def test_the_joint_stops_at_the_urdfs_limits():
    joint = next(j for j in _urdf().iter("joint") if j.get("name") == "neck_yaw")
    low, high = (math.degrees(float(joint.find("limit").get(k))) for k in ("lower", "upper"))
    for start, push in ((0.5, 100.0), (0.5, -100.0)):
        plant = ICub().make(start, Step())
        plant.command(push)
        for _ in range(150):            # 3 s at 100 deg/s: far past either limit
            plant.advance(0.02)
        angle = plant.state()["angle_deg"]
        stop = high if push > 0 else low
        assert abs(angle - stop) <= 0.5, (angle, stop)
        assert plant.position() == pytest.approx(1.0 if push > 0 else 0.0, abs=0.005)


def _inertia_about_yaw(root):
    """The head's mass and inertia about the neck yaw's axis, from the URDF's numbers."""
    link = next(k for k in root.iter("link") if k.get("name") == "head")
    joint = next(j for j in root.iter("joint") if j.get("name") == "neck_yaw")
    inertial = link.find("inertial")
    mass = float(inertial.find("mass").get("value"))
    i = {k: float(v) for k, v in inertial.find("inertia").attrib.items()}
    tensor = np.array([[i["ixx"], i["ixy"], i["ixz"]], [i["ixy"], i["iyy"], i["iyz"]],
                       [i["ixz"], i["iyz"], i["izz"]]])
    origin = inertial.find("origin")
    r = np.array([float(x) for x in origin.get("xyz").split()])
    roll, pitch, yaw = (float(x) for x in origin.get("rpy", "0 0 0").split())
    rot = (np.array([[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0],
                     [0, 0, 1]])
           @ np.array([[math.cos(pitch), 0, math.sin(pitch)], [0, 1, 0],
                       [-math.sin(pitch), 0, math.cos(pitch)]])
           @ np.array([[1, 0, 0], [0, math.cos(roll), -math.sin(roll)],
                       [0, math.sin(roll), math.cos(roll)]]))
    axis = np.array([float(x) for x in joint.find("axis").get("xyz").split()])
    axis /= np.linalg.norm(axis)
    about = axis @ rot @ tensor @ rot.T @ axis + mass * np.linalg.norm(np.cross(r, axis)) ** 2
    return mass, about


def test_the_head_inertia_reported_is_the_urdfs(capsys):
    mass, about = _inertia_about_yaw(_urdf())
    d = describe(head_model())
    assert d["head_mass_kg"] == pytest.approx(mass, rel=1e-6)
    assert d["yaw_inertia_kg_m2"] == pytest.approx(about, rel=1e-6)
    note = ICub().notes()[0]
    assert f"head {mass:.3f} kg, {about:.4f} kg m^2 about the yaw" in note
    assert "neck yaw -50 to +50 deg onto [0, 1]" in note


def test_any_robot_model_runs_and_an_unknown_one_is_refused_with_the_list(capsys):
    plant = ICub(icub_model="iCubGenova04").make(0.5, Step())
    plant.command(20.0)
    plant.advance(0.5)
    assert plant.state()["angle_deg"] > 5
    code = main(["run", "step", "--plant", "icub", "--icub-model", "iCubNope",
                 "--duration", "1", "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and "iCubNope" in err and "iCubGazeboV2_7" in err and "iCubGenova04" in err
    assert len(err.strip().splitlines()) == 1


def test_a_model_without_a_neck_and_a_missing_mesh_are_one_line_each(tmp_path, monkeypatch):
    with pytest.raises(UsageError, match="no joint neck_yaw"):
        ICub(icub_model="left_hand_mk3")
    # a model whose meshes are not where its URDF says: the scene (the video's) says so
    robot = tmp_path / "share" / "iCub" / "robots" / MODEL
    robot.mkdir(parents=True)
    (robot / "model.urdf").write_text(icub_models.get_model_file(MODEL).read_text())
    monkeypatch.setattr(icub_model, "urdf_of", lambda name: robot / "model.urdf")
    with pytest.raises(UsageError) as err:
        icub_model.scene_model(MODEL)
    assert "\n" not in str(err.value) and ".stl" in str(err.value).lower()


def test_a_diverging_head_ends_the_trial_naming_the_time_and_joint_and_keeps_the_series(
        tmp_path, capsys, monkeypatch):
    advance = ICubHead.advance

    def diverging(self, dt_s):
        if self.steps * self.settings.icub_step_s >= 0.5:
            self.head.data.qvel[self.head.dof] = math.inf
        advance(self, dt_s)
    monkeypatch.setattr(ICubHead, "advance", diverging)
    code = main(["run", "step", "--plant", "icub", "--profile", "ideal", "--duration", "2",
                 "--quiet", "--save", str(tmp_path)])
    said = [line for line in capsys.readouterr().err.splitlines() if line.startswith("relnet")]
    assert code == 1 and len(said) == 1
    assert "at t = 0.5" in said[0] and "neck_yaw" in said[0] and "partial_series.npz" in said[0]
    partial = np.load(tmp_path / "partial_series.npz")
    assert 0.4 < partial["t"][-1] <= 0.52


def test_a_warning_of_mujocos_stops_the_head():
    head = NeckYaw(head_model(), 0.0)
    head.data.qpos[head.qpos] = math.nan
    with pytest.raises(SimulationError, match=r"at t = 0\.0\d\d s .*neck_yaw: "
                       r"mjWARN_BADQPOS: Nan, Inf or huge value in QPOS"):
        head.step(20)
    # MuJoCo's handler is MuJoCo's again, and it wrote no log where the test stands
    assert mujoco.get_mju_user_warning() is None
    assert not (Path.cwd() / "MUJOCO_LOG.TXT").exists()


def test_the_compiled_engine_is_refused_and_auto_picks_the_runtime_one(capsys):
    code = main(["run", "step", "--plant", "icub", "--engine", "standalone",
                 "--duration", "1", "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and "--engine runtime" in err
    from relnet.control.settings import LoopSettings
    settings = LoopSettings(plant=plant_of("icub"), engine="auto", duration_s=1.0)
    assert settings.resolved().engine == "runtime"


def test_the_gym_environment_passes_check_env_and_gives_the_icub_trial(tmp_path, capsys):
    gymnasium = optional_package("gymnasium")
    from gymnasium.utils.env_checker import check_env
    import relnet.plants  # noqa: F401  (registers the environment)
    env = gymnasium.make("relnet/iCubHead-v0")
    check_env(env.unwrapped)
    run = ["run", "step", "--profile", "ideal", "--duration", "2", "--kp", "100",
           "--from", "0.3", "--to", "0.7", "--quiet", "--json"]
    positions = []
    for plant in ("icub", "gym:relnet/iCubHead-v0"):
        assert main([*run, "--plant", plant, "--save", str(tmp_path / plant[:3])]) == 0
        capsys.readouterr()
        positions.append(np.load(tmp_path / plant[:3] / "trial.npz")["position"])
    assert len(positions[0]) > 90 and np.array_equal(*positions)
    assert positions[0][-1] - positions[0][0] > 0.2            # the head turned


def _frames(path):
    import imageio_ffmpeg
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    width, height = meta["size"]
    return meta, [np.frombuffer(f, np.uint8).reshape(height, width, 3) for f in reader]


@pytest.mark.slow
@pytest.mark.parametrize("suffix", [".mp4", ".gif"])
def test_the_video_plays_has_25_frames_a_second_and_shows_the_head_turning(tmp_path, suffix,
                                                                          capsys):
    optional_package("imageio_ffmpeg")
    path = tmp_path / f"head{suffix}"
    assert main(["run", "step", "--plant", "icub", "--profile", "ideal", "--duration", "3",
                 "--kp", "150", "--from", "0.2", "--to", "0.8", "--quiet",
                 "--video", str(path)]) == 0
    if suffix == ".mp4":
        meta, frames = _frames(path)
        assert meta["fps"] == 25
    else:
        from PIL import Image, ImageSequence
        with Image.open(path) as gif:
            assert gif.info["duration"] == 40
            frames = [np.asarray(f.convert("RGB")) for f in ImageSequence.Iterator(gif)]
    assert abs(len(frames) - 3 * 25) <= 1
    first, last = frames[0].astype(float), frames[-1].astype(float)
    scene = slice(0, 320)
    # where the head is (the top middle of the scene) it turned; the chest stayed
    head = np.abs(first[:110, 110:210] - last[:110, 110:210]).mean()
    chest = np.abs(first[170:, 130:190] - last[170:, 130:190]).mean()
    assert head > 8 and chest < 2, (head, chest)
    # the plot beside it drew the head's path as it went
    assert np.abs(first[:, 320:] - last[:, 320:]).mean() > 1
    assert first[:, scene].shape == (240, 320, 3)


def test_a_video_of_another_kind_is_refused_before_any_work():
    with pytest.raises(UsageError, match=r"\.mp4 or \.gif"):
        ICub(video="head.avi")


@pytest.mark.slow
@pytest.mark.parametrize("chip", [1, 2, 3])
def test_the_step_rests_within_002_of_target(chip, capsys):
    """The acceptance step (Kp 100, 0.3 to 0.7, 10 s) on a calibrated chip: the iCub
    rests (the mean distance over the last 2.5 s) within 0.02 of its target."""
    icub = _acceptance_step(chip, "icub", capsys)
    assert icub["steady_state_error"] <= 0.02, icub["steady_state_error"]


@pytest.mark.slow
@pytest.mark.parametrize("chip", [1, 2, 3])
def test_the_step_rises_within_20_percent_of_the_rotors_time(chip, capsys):
    icub, rotor = (_acceptance_step(chip, plant, capsys) for plant in ("icub", "rotor"))
    assert icub["rise_time_s"] == pytest.approx(rotor["rise_time_s"], rel=0.2)
    # and it turned the head there: not a run that never moved
    assert abs(icub["final_position"] - 0.7) < 0.05


def _acceptance_step(chip, plant, capsys):
    """``relnet run step --plant PLANT --kp 100 --from 0.3 --to 0.7 --duration 10`` on
    calibrated chip ``chip`` (runtime engine), its JSON."""
    assert main(["run", "step", "--kp", "100", "--from", "0.3", "--to", "0.7",
                 "--duration", "10", "--chip", str(chip), "--quiet", "--json",
                 "--plant", plant, "--engine", "runtime"]) == 0
    return json.loads(capsys.readouterr().out)


def test_the_icub_study_is_found_and_says_where_mujoco_is_missing(tmp_path, monkeypatch):
    from relnet.plants import icub_study
    from relnet.study.studies import StudyRun, studies
    from relnet.study.trials import MissingResults
    assert studies()["icub_loop"] is icub_study.STUDY
    spec = StudyRun(tmp_path / "results", tmp_path / "figures", "dynapse1_mm10", 3, 3)
    with pytest.raises(MissingResults, match=r"icub_loop: 162 trial\(s\).*"
                       r"experiments/icub_loop.py"):
        icub_study.STUDY.draw(spec)

    def missing(*_):
        raise UsageError("--plant icub needs MuJoCo and icub-models: pip install "
                         "'relnet[icub]'")
    monkeypatch.setattr(icub_study, "head_model", missing)
    with pytest.raises(MissingResults, match=r"icub_loop: .*relnet\[icub\]"):
        icub_study.STUDY.run(spec)


@pytest.mark.slow
def test_the_icub_study_runs_resumes_and_draws_from_its_stored_trials(tmp_path, monkeypatch,
                                                                      capsys):
    """The study at 1 s a trial on the ideal chip, one seed: its table holds both plants
    at each gain of each experiment; drawn again from what is stored; a changed protocol
    (the step's duration) makes every step trial stale, and the drawing refuses them."""
    from relnet.plants import icub_study
    from relnet.study.studies import StudyRun
    from relnet.study.trials import MissingResults
    monkeypatch.setattr(icub_study, "STEP_S", 1.0)
    monkeypatch.setattr(icub_study, "DURATIONS", {"dtp": 1.0, "sine": 1.0})
    spec = StudyRun(tmp_path / "results", tmp_path / "figures", "ideal", 1, 1)
    made = icub_study.STUDY.run(spec)
    assert [p.name for p in made] == ["icub_loop.md", "icub_loop.png", "icub_loop.sources.json"]
    text = made[0].read_text()
    for kp in ("50", "100", "150"):
        assert text.count(f"| {kp} | rotor |") == 3 and text.count(f"| {kp} | icub |") == 3
    stored = sorted((tmp_path / "results" / "icub").glob("*.json"))
    assert len(stored) == 18
    made[0].unlink()
    assert icub_study.STUDY.draw(spec)[0].read_text() == text
    monkeypatch.setattr(icub_study, "STEP_S", 2.0)
    with pytest.raises(MissingResults,
                       match=r"6 trial\(s\) .* \(6 of them stored from another"):
        icub_study.STUDY.draw(spec)


def test_the_video_falls_back_to_the_next_opengl_and_without_one_is_refused_first(
        monkeypatch):
    """Each backend is tried in turn until one makes a context (here the first cannot:
    MuJoCo's ``disable``); where none can, one line says what to install, and the trial
    does not start."""
    from relnet.plants import icub_video
    monkeypatch.delenv("MUJOCO_GL", raising=False)
    try:
        monkeypatch.setattr(icub_video, "BACKENDS", ("disable", "egl"))
        icub_video.renderer_backend.cache_clear()
        assert icub_video.renderer_backend() == "egl"
        monkeypatch.setattr(icub_video, "BACKENDS", ("disable", "off"))
        icub_video.renderer_backend.cache_clear()
        with pytest.raises(UsageError, match=r"--video: no OpenGL .*libegl1.*libosmesa6"):
            ICub(video="head.mp4").make(0.5, Step())
    finally:
        icub_video.renderer_backend.cache_clear()
    assert not Path("head.mp4").exists()


def test_bench_measures_what_the_icub_adds_to_the_loop_and_refuses_other_measures(capsys):
    assert main(["bench", "--plant", "icub", "--duration", "0.5", "--repeat", "1",
                 "--profile", "ideal", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["plant"] == "icub" and r["duration_s"] == 0.5 and r["repeats"] == 1
    assert r["rotor_wall_s"] > 0 and r["plant_wall_s"] > 0
    assert r["plant_added_fraction"] == pytest.approx(r["plant_wall_s"] / r["rotor_wall_s"] - 1)
    for other in (["--quick"], ["--realtime"], ["--repeat", "0"]):
        assert main(["bench", "--plant", "icub", *other]) == 2
    assert main(["bench", "--plant", "nope"]) == 2
    err = capsys.readouterr().err
    assert "without --quick" in err and "one of rotor" in err

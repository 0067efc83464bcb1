"""The block simulator: the documented files, the paper's layouts, the error models,
determinism, and projection checked against a rotation typed from docs/paper.md."""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
import tomllib
from collections import defaultdict
from itertools import combinations
from pathlib import Path

import numpy as np
import pytest
from phototri.runtime.sim.simulate import add_arguments, main, run, simulate

FILES = {"block.toml", "photos.csv", "models.csv", "image_points.csv", "ground_points.csv", "truth.json"}
ZERO = {"noise_mm": 0.0, "distortion_mm": 0.0, "smear_mm": 0.0}
# preset: (f mm, control, check)
PAPER = {"paper-1": (350.0, 6, 9), "paper-2": (100.0, 6, 7), "paper-3": (100.0, 4, 9)}


def read_csv(path: Path) -> tuple[list[str], list[dict]]:
    with open(path, newline="", encoding="utf-8") as f:
        lines = [line for line in f if not line.startswith("#")]
    reader = csv.DictReader(lines)
    return reader.fieldnames, list(reader)


def load(d: Path) -> dict:
    """Every file of a block directory, parsed."""
    out = {"toml": tomllib.loads((d / "block.toml").read_text()), "truth": json.loads((d / "truth.json").read_text())}
    for name in ("photos", "models", "image_points", "ground_points"):
        out[name + "_header"], out[name] = read_csv(d / f"{name}.csv")
    return out


def members(b: dict) -> dict[str, set[str]]:
    """model_id -> the points measured in it."""
    m = defaultdict(set)
    for r in b["image_points"]:
        m[r["model_id"]].add(r["point_id"])
    return m


# --- an independent projection: the rotation typed from docs/paper.md ("Angles") and Kraus


def rot_aok(a, w, k):
    ca, sa, cw, sw, ck, sk = np.cos(a), np.sin(a), np.cos(w), np.sin(w), np.cos(k), np.sin(k)
    return np.array([[ca * ck - sa * sw * sk, -ca * sk - sa * sw * ck, -sa * cw],
                     [cw * sk, cw * ck, -sw],
                     [sa * ck + ca * sw * sk, -sa * sk + ca * sw * ck, ca * cw]])


def rot_opk(w, p, k):
    rx = np.array([[1, 0, 0], [0, np.cos(w), -np.sin(w)], [0, np.sin(w), np.cos(w)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(k), -np.sin(k), 0], [np.sin(k), np.cos(k), 0], [0, 0, 1]])
    return rx @ ry @ rz


def projection(b: dict, photo: str, point: str) -> np.ndarray:
    """x, y [mm] of a point on a photo from truth.json and block.toml."""
    t, cam = b["truth"], b["toml"]["camera"]
    swap = [1, 0, 2] if t["axes"] == "north-east-up" else [0, 1, 2]  # back to east-north-up
    ph = t["photos"][photo]
    S = np.array([ph["X"], ph["Y"], ph["Z"]])[swap]
    P = np.array(t["points"][point])[swap]
    M = (rot_opk if t["angles"] == "omega-phi-kappa" else rot_aok)(*ph["angles"])
    u, v, w = M.T @ (P - S)
    return np.array([cam["x0_mm"] - cam["f_mm"] * u / w, cam["y0_mm"] - cam["f_mm"] * v / w])


def deviations(b: dict) -> list[tuple[dict, np.ndarray]]:
    """Each image row with its measured minus projected coordinates."""
    return [(r, np.array([float(r["x_mm"]), float(r["y_mm"])]) - projection(b, r["photo_id"], r["point_id"]))
            for r in b["image_points"]]


# --- the files


@pytest.mark.parametrize("preset", sorted(PAPER))
def test_each_preset_writes_the_documented_block(tmp_path, preset):
    f_mm, n_control, n_check = PAPER[preset]
    truth = simulate(tmp_path / "b", preset=preset, seed=3)
    b = load(tmp_path / "b")
    assert {p.name for p in (tmp_path / "b").iterdir()} == FILES
    assert b["truth"] == truth
    assert b["toml"] == {"camera": {"f_mm": f_mm, "x0_mm": 0.01, "y0_mm": -0.01, "sigma_mm": 0.005},
                         "options": {"angles": "alpha-omega-kappa"},
                         "ground": {"axes": "east-north-up", "earth_curvature": False, "refraction": False}}
    assert b["photos_header"] == ["photo_id", "strip"]
    assert [(r["photo_id"], r["strip"]) for r in b["photos"]] == [(f"p0{i}", "1") for i in range(1, 6)]
    assert b["models_header"] == ["model_id", "left_photo", "right_photo"]
    assert [(r["model_id"], r["left_photo"], r["right_photo"]) for r in b["models"]] == [
        (f"p0{i}-p0{i + 1}", f"p0{i}", f"p0{i + 1}") for i in range(1, 5)]
    assert b["image_points_header"] == ["model_id", "photo_id", "point_id", "x_mm", "y_mm"]
    assert b["ground_points_header"] == ["point_id", "X", "Y", "Z", "sigma_xy", "sigma_z", "role"]
    assert (truth["image_noise_mm"], truth["distortion_mm"], truth["smear_mm"]) == {
        "paper-1": (0.005, 0.01, 0.0), "paper-2": (0.005, 0.035, 0.05), "paper-3": (0.005, 0.035, 0.05)}[preset]

    roles = [r["role"] for r in b["ground_points"]]
    assert roles.count("control") == n_control and roles.count("check") == n_check and len(roles) == n_control + n_check
    for r in b["ground_points"]:
        assert (r["sigma_xy"], r["sigma_z"]) == ("0", "0")
        assert np.allclose([float(r[c]) for c in "XYZ"], truth["points"][r["point_id"]], atol=1e-4, rtol=0)
        assert truth["roles"][r["point_id"]] == r["role"]
    listed = {r["point_id"] for r in b["ground_points"]}
    assert all(truth["roles"][p] in ("tie", "model") for p in set(truth["points"]) - listed)

    xy = np.array([[float(r["x_mm"]), float(r["y_mm"])] for r in b["image_points"]])
    assert np.abs(xy).max() <= 90.0

    m = members(b)
    ids = sorted(m)
    assert all(10 <= len(m[i]) <= 12 for i in ids)
    for (i, a), (j, c) in combinations(enumerate(ids), 2):
        assert len(m[a] & m[c]) == (3 if j == i + 1 else 0), (a, c)
    ties = set().union(*(m[a] & m[c] for a, c in zip(ids, ids[1:])))
    assert ties.isdisjoint(r["point_id"] for r in b["ground_points"] if r["role"] == "check")
    # each model measures each of its points once on each of its two photos
    rows = defaultdict(list)
    for r in b["image_points"]:
        rows[(r["model_id"], r["point_id"])].append(r["photo_id"])
    assert all(sorted(v) == m_id.split("-") for (m_id, _), v in rows.items())


@pytest.mark.parametrize("preset", sorted(PAPER))
def test_control_is_at_the_strip_ends_and_middle_or_the_corners(tmp_path, preset):
    """Control pairs across the strip at the nadir of p01, p03 (6 only) and p05."""
    simulate(tmp_path / "b", preset=preset, **ZERO)
    b = load(tmp_path / "b")
    near_nadir = defaultdict(set)
    for r in b["image_points"]:
        if abs(float(r["x_mm"])) < 15.0 and abs(float(r["y_mm"])) > 50.0:
            near_nadir[r["photo_id"]].add(r["point_id"])
    control = {r["point_id"] for r in b["ground_points"] if r["role"] == "control"}
    stations = ["p01", "p03", "p05"] if PAPER[preset][1] == 6 else ["p01", "p05"]
    assert control == set().union(*(near_nadir[p] for p in stations))
    assert all(len(near_nadir[p]) == 2 for p in stations)


# --- geometry


@pytest.mark.parametrize("preset, angles, axes, strips", [
    ("paper-1", "alpha-omega-kappa", "east-north-up", None),
    ("paper-2", "omega-phi-kappa", "north-east-up", None),
    ("paper-3", "omega-phi-kappa", "east-north-up", 2),
])
def test_error_free_image_coordinates_are_the_collinearity_projection_of_the_truth(tmp_path, preset, angles, axes,
                                                                                  strips):
    simulate(tmp_path / "b", preset=preset, seed=5, angles=angles, axes=axes, strips=strips, **ZERO)
    b = load(tmp_path / "b")
    assert b["toml"]["options"]["angles"] == angles and b["toml"]["ground"]["axes"] == axes
    worst = max(np.abs(d).max() for _, d in deviations(b))
    assert worst < 1e-9


def test_the_strip_is_flown_at_a_random_heading_with_near_vertical_photos(tmp_path):
    kappas = []
    for seed in range(1, 9):
        t = simulate(tmp_path / str(seed), seed=seed)
        ph = [t["photos"][p] for p in sorted(t["photos"])]
        a = np.array([p["angles"] for p in ph])
        assert np.abs(a[:, :2]).max() <= 0.02
        # the photo x axis points along the flight: kappa is the direction p01 -> p05
        track = np.arctan2(ph[-1]["Y"] - ph[0]["Y"], ph[-1]["X"] - ph[0]["X"])
        assert np.all(np.abs(np.angle(np.exp(1j * (a[:, 2] - track)))) < 0.05)
        heights = np.array([p["Z"] for p in ph]) - np.mean([z for _, _, z in t["points"].values()])
        assert np.all(np.abs(heights / 1700.0 - 1) < 0.05)
        assert 4e5 < ph[0]["X"] < 6e5 and 5.8e6 < ph[0]["Y"] < 6.2e6
        kappas.append(a[0, 2])
    assert np.ptp(kappas) > 1.0  # headings differ from seed to seed


@pytest.mark.parametrize("kwargs", [{"preset": "paper-1"}, {"preset": "paper-2"}, {"strips": 3, "models": 4}])
def test_the_left_photo_of_every_model_has_the_larger_x(tmp_path, kwargs):
    simulate(tmp_path / "b", **kwargs)
    b = load(tmp_path / "b")
    left = {r["model_id"]: r["left_photo"] for r in b["models"]}
    x = defaultdict(dict)
    for r in b["image_points"]:
        x[(r["model_id"], r["point_id"])][r["photo_id"] == left[r["model_id"]]] = float(r["x_mm"])
    parallax = [v[True] - v[False] for v in x.values()]
    assert len(parallax) > 40 and min(parallax) > 40.0  # about the 72 mm image base


def test_north_east_up_swaps_x_and_y_of_the_same_block(tmp_path):
    enu = simulate(tmp_path / "enu", seed=7)
    neu = simulate(tmp_path / "neu", seed=7, axes="north-east-up")
    assert {p: [y, x, z] for p, (x, y, z) in enu["points"].items()} == neu["points"]
    for p, ph in enu["photos"].items():
        assert (neu["photos"][p]["X"], neu["photos"][p]["Y"], neu["photos"][p]["Z"]) == (ph["Y"], ph["X"], ph["Z"])
        assert neu["photos"][p]["angles"] == ph["angles"]
    g_enu, g_neu = (read_csv(tmp_path / d / "ground_points.csv")[1] for d in ("enu", "neu"))
    assert [(r["X"], r["Y"], r["Z"]) for r in g_enu] == [(r["Y"], r["X"], r["Z"]) for r in g_neu]
    assert g_enu[0]["X"] != g_enu[0]["Y"]
    assert (tmp_path / "enu/image_points.csv").read_bytes() == (tmp_path / "neu/image_points.csv").read_bytes()


def test_omega_phi_kappa_describes_the_same_rotations(tmp_path):
    aok = simulate(tmp_path / "a", seed=2)
    opk = simulate(tmp_path / "o", seed=2, angles="omega-phi-kappa")
    for p in aok["photos"]:
        assert np.allclose(rot_aok(*aok["photos"][p]["angles"]), rot_opk(*opk["photos"][p]["angles"]), atol=1e-14)
        assert not np.allclose(aok["photos"][p]["angles"], opk["photos"][p]["angles"], atol=1e-6)
    assert (tmp_path / "a/image_points.csv").read_bytes() == (tmp_path / "o/image_points.csv").read_bytes()


def test_a_block_of_three_strips_is_tied_across_the_strips(tmp_path):
    truth = simulate(tmp_path / "b", strips=3, models=4, seed=4)
    b = load(tmp_path / "b")
    strip = {r["photo_id"]: r["strip"] for r in b["photos"]}
    assert sorted(strip) == [f"s{s}p0{i}" for s in (1, 2, 3) for i in range(1, 6)]
    assert sorted(set(strip.values())) == ["1", "2", "3"] and len(b["models"]) == 12
    m = members(b)
    model_strip = {r["model_id"]: strip[r["left_photo"]] for r in b["models"]}
    assert all(strip[r["left_photo"]] == strip[r["right_photo"]] for r in b["models"])
    assert all(10 <= len(v) <= 12 for v in m.values())
    seen_from = defaultdict(set)
    for r in b["image_points"]:
        seen_from[r["point_id"]].add(strip[r["photo_id"]])
    across = {frozenset(s) for s in seen_from.values() if len(s) > 1}
    assert across == {frozenset("12"), frozenset("23")}
    # every model shares 3 points with a model beside it in a neighbouring strip
    for a in m:
        beside = [len(m[a] & m[c]) for c in m if abs(int(model_strip[c]) - int(model_strip[a])) == 1]
        assert max(beside) == 3, a
    # the serpentine flight: strip 2 is flown the other way
    k1, k2 = truth["photos"]["s1p01"]["angles"][2], truth["photos"]["s2p01"]["angles"][2]
    assert abs(np.angle(np.exp(1j * (k2 - k1 - np.pi)))) < 0.1
    roles = [r["role"] for r in b["ground_points"]]
    assert roles.count("control") == 10 and roles.count("check") == 27
    check = {r["point_id"] for r in b["ground_points"] if r["role"] == "check"}
    assert all(sum(p in v for v in m.values()) == 1 for p in check)
    # control on the perimeter: on the outer strips' edges, or between strips at the block's
    # ends (seen from the first two or the last two photos of each strip, never the middle one)
    between = 0
    for r in b["ground_points"]:
        if r["role"] == "control":
            photos = {i["photo_id"] for i in b["image_points"] if i["point_id"] == r["point_id"]}
            if {strip[p] for p in photos} not in ({"1"}, {"3"}):
                assert not any(p.endswith("p03") for p in photos), r["point_id"]
                between += 1
    assert between == 4



def test_control_every_k_stations_on_the_perimeter_with_height_chains(tmp_path):
    truth = simulate(tmp_path / "b", strips=3, models=8, seed=2, control_every=4, height_chains=True)
    rows = [r for r in load(tmp_path / "b")["ground_points"] if r["role"] == "control"]
    full = [r for r in rows if r["X"] and r["Y"]]
    height = [r for r in rows if not r["X"] and not r["Y"]]
    # 2 outer edge lines x stations 0, 4, 8; the 5 inner lines at stations 0 and 8; height
    # on the 2 lines between strips at station 4
    assert len(full) == 6 + 10 and len(height) == 2
    assert all(float(r["Z"]) == pytest.approx(truth["points"][r["point_id"]][2], abs=1e-4) for r in height)
    with pytest.raises(ValueError):
        simulate(tmp_path / "c", strips=2, models=4, height_chains=True)


# --- errors


def test_image_errors_follow_the_documented_models(tmp_path):
    simulate(tmp_path / "d", preset="paper-2", noise_mm=0.0, smear_mm=0.0)
    k = 0.035 / 90.0**3
    for r, d in deviations(load(tmp_path / "d")):
        # radial, outward, k r^3 from the principal point (x0, y0) = (0.01, -0.01)
        reduced = np.array([float(r["x_mm"]) - 0.01, float(r["y_mm"]) + 0.01]) - d
        assert np.allclose(d, reduced * (k * (reduced @ reduced)), atol=1e-9, rtol=0)

    simulate(tmp_path / "s", preset="paper-2", noise_mm=0.0, distortion_mm=0.0)
    shift = defaultdict(set)
    for r, d in deviations(load(tmp_path / "s")):
        assert abs(d[1]) < 1e-9
        shift[r["photo_id"]].add(round(d[0], 8))
    assert all(len(s) == 1 for s in shift.values())  # one shift a photo, along x
    shifts = [s.pop() for s in shift.values()]
    assert min(shifts) >= 0.0 and max(shifts) <= 0.05 and np.ptp(shifts) > 0.005

    simulate(tmp_path / "n", preset="paper-1", seed=2, distortion_mm=0.0, noise_mm=0.01)
    dev = deviations(load(tmp_path / "n"))
    assert 0.008 < np.std([d for _, d in dev]) < 0.012
    # a tie point on a photo shared by two models is measured twice, independently
    twice = defaultdict(list)
    for r, d in dev:
        twice[(r["photo_id"], r["point_id"])].append(d)
    pairs = [v for v in twice.values() if len(v) == 2]
    assert len(pairs) == 3 * 3 and all(np.all(a != b) for a, b in pairs)  # 3 ties on each of p02, p03, p04


def test_sigma_of_the_camera_is_the_noise_or_the_default(tmp_path):
    simulate(tmp_path / "a", noise_mm=0.002)
    simulate(tmp_path / "b", noise_mm=0.0)
    assert tomllib.loads((tmp_path / "a/block.toml").read_text())["camera"]["sigma_mm"] == 0.002
    assert tomllib.loads((tmp_path / "b/block.toml").read_text())["camera"]["sigma_mm"] == 0.005


def test_shared_rows_have_one_row_per_photo_and_point_and_no_model_id(tmp_path):
    simulate(tmp_path / "m", seed=9)
    simulate(tmp_path / "s", seed=9, shared_rows=True)
    header, rows = read_csv(tmp_path / "s/image_points.csv")
    assert header == ["photo_id", "point_id", "x_mm", "y_mm"]
    pairs = [(r["photo_id"], r["point_id"]) for r in rows]
    per_model = {(r["photo_id"], r["point_id"]) for r in read_csv(tmp_path / "m/image_points.csv")[1]}
    assert len(pairs) == len(set(pairs)) and set(pairs) == per_model
    assert len(read_csv(tmp_path / "m/image_points.csv")[1]) > len(rows)  # the ties were measured per model
    for name in FILES - {"image_points.csv"}:
        assert (tmp_path / "m" / name).read_bytes() == (tmp_path / "s" / name).read_bytes()


# --- determinism and writing


def test_same_seed_same_bytes_other_seed_other_block(tmp_path):
    for name, seed in (("a", 11), ("b", 11), ("c", 12)):
        simulate(tmp_path / name, preset="paper-2", seed=seed, strips=2)
    for f in sorted(FILES):
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f
    for f in ("image_points.csv", "ground_points.csv", "truth.json"):
        assert (tmp_path / "a" / f).read_bytes() != (tmp_path / "c" / f).read_bytes(), f


def _args(*argv):
    parser = argparse.ArgumentParser()
    add_arguments(parser)
    return parser.parse_args(list(argv))


def test_refuses_a_non_empty_directory_and_leaves_it_alone(tmp_path, capsys):
    out = tmp_path / "full"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    assert run(_args("-o", str(out))) == 2
    assert capsys.readouterr().err.strip() == f"phototri simulate: {out} exists and is not empty"
    assert [p.name for p in out.iterdir()] == ["keep.txt"] and (out / "keep.txt").read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["full"]  # no temporary left behind


def test_writes_into_an_empty_directory_or_new_parents(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert run(_args("-o", str(tmp_path / "empty"))) == 0
    assert {p.name for p in (tmp_path / "empty").iterdir()} == FILES
    assert main(["-o", str(tmp_path / "x/y/z"), "--preset", "paper-3"]) == 0
    assert {p.name for p in (tmp_path / "x/y/z").iterdir()} == FILES
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 2 and "4 control, 9 check" in out[1]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty", "x"]


def test_command_line_options_reach_the_simulator(tmp_path):
    a = _args("-o", "d", "--preset", "paper-2", "--seed", "4", "--strips", "2", "--models", "3", "--noise-mm", "0",
              "--distortion-mm", "0.02", "--smear-mm", "0.01", "--axes", "north-east-up",
              "--angles", "omega-phi-kappa", "--shared-rows")
    assert (a.preset, a.seed, a.strips, a.models, a.noise_mm, a.distortion_mm, a.smear_mm, a.axes, a.angles,
            a.shared_rows) == ("paper-2", 4, 2, 3, 0.0, 0.02, 0.01, "north-east-up", "omega-phi-kappa", True)
    with pytest.raises(SystemExit):
        _args("-o", "d", "--models", "0")
    with pytest.raises(SystemExit):
        _args("--seed", "1")  # -o is required
    r = subprocess.run([sys.executable, "-m", "phototri.runtime.sim.simulate", "--preset", "paper-2", "--seed", "4",
                        "--strips", "2", "--models", "3", "--axes", "north-east-up", "-o", str(tmp_path / "cli")],
                       capture_output=True, text=True)
    assert r.returncode == 0 and len(r.stdout.splitlines()) == 1 and r.stderr == ""
    simulate(tmp_path / "api", preset="paper-2", seed=4, strips=2, models=3, axes="north-east-up")
    for f in FILES:
        assert (tmp_path / "cli" / f).read_bytes() == (tmp_path / "api" / f).read_bytes(), f

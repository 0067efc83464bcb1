"""Read and validate a block directory (docs/format.md).

Everything is checked before any work starts; every problem is reported, one line each,
as ``file:line:column: what is wrong (what was expected)``, and the reader raises
:class:`BlockError` with all of them. Ground coordinates are converted on reading to
phototri's internal right-handed east-north-up frame (see :mod:`.frames`).
"""

from __future__ import annotations

import csv
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from pyproj import CRS
from pyproj.exceptions import CRSError

from ...generated.python import ANGLE_NAMES
from .cameras import DEFAULT, CameraSpec, read_cameras, sigma_problem

ANGLE_SYSTEMS = {"alpha-omega-kappa": "aok", "omega-phi-kappa": "opk"}
AXES = ("east-north-up", "north-east-up")


def natural_key(s: str):
    """Sort ids so that p2 comes before p10."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", s)]


class BlockError(Exception):
    """Bad input: ``problems`` holds one line per problem."""

    def __init__(self, problems: list[str]):
        super().__init__("\n".join(problems))
        self.problems = problems


@dataclass(frozen=True)
class Camera:
    f_mm: float
    x0_mm: float
    y0_mm: float
    sigma_mm: float


@dataclass(frozen=True)
class Options:
    angles: str = "aok"                 # kernel suffix: aok | opk
    axes: str = "east-north-up"
    earth_curvature: bool = False
    refraction: bool = False
    tolerance_m: float = 1e-4
    max_iterations: int = 20
    shared_rows: str = "copy"           # copy | shared: how a row without model_id serves its models
    accelerate: bool = True             # the developed method's secant step (runtime/solve/secant.py); false: the plain iteration
    crs: str | None = None              # [ground] crs: the projected CRS of the ground coordinates (pyproj)
    frame: str = "local"                # [ground] frame with a crs: local (runtime/io/local_frame.py) | grid

    @property
    def angles_name(self) -> str:
        return next(k for k, v in ANGLE_SYSTEMS.items() if v == self.angles)


@dataclass(frozen=True)
class Photo:
    id: str
    strip: str
    approx: tuple[float, float, float] | None  # internal (east, north, up) frame
    line: int | None = None
    camera: str = DEFAULT
    gnss_sigma: tuple[float, float, float] | None = None  # set: approx is a GNSS observation (internal axes) [m]
    time: float | None = None                             # exposure time [s]
    imu: tuple[float, float, float] | None = None         # observed angles, the block's system [rad]
    imu_sigma: tuple[float, float, float] | None = None


STRIP_OFFSETS = ("none", "shift", "shift-drift")


@dataclass(frozen=True)
class Gnss:
    """[gnss] of block.toml (docs/format.md, "GNSS and IMU")."""

    lever_arm_m: tuple[float, float, float] = (0.0, 0.0, 0.0)   # antenna in the camera frame
    estimate_lever_arm: bool = False
    strip_offsets: str = "none"       # none | shift | shift-drift
    by_time: bool = False             # the drift is linear in photos.csv's time (else in the photo's number)


@dataclass(frozen=True)
class Imu:
    """[imu] of block.toml."""

    estimate_boresight: bool = False


@dataclass(frozen=True)
class Model:
    id: str
    left: str
    right: str
    line: int | None = None   # of models.csv, or of the right photo in photos.csv


@dataclass(frozen=True)
class ImageObs:
    photo: str
    point: str
    x: float            # mm, fiducial frame (not yet reduced to the principal point); px on a pixel camera
    y: float
    sx: float           # a-priori sigmas [mm or px] and correlation of x and y
    sy: float
    rho: float
    model: str | None   # the model this row belongs to; None: shared by every model of the photo
    line: int


def covariances(observations) -> np.ndarray:
    """The a-priori covariance of each observation's (x, y), (n, 2, 2) [its unit squared]."""
    return covariances_of(np.array([(o.sx, o.sy, o.rho) for o in observations], dtype=float).reshape(-1, 3))


def covariances_of(s: np.ndarray) -> np.ndarray:
    """covariances() from the (n, 3) sigmas of x and y and their correlation."""
    C = np.zeros((len(s), 2, 2))
    C[:, 0, 0], C[:, 1, 1] = s[:, 0] ** 2, s[:, 1] ** 2
    C[:, 0, 1] = C[:, 1, 0] = s[:, 2] * s[:, 0] * s[:, 1]
    return C


@dataclass(frozen=True)
class GroundPoint:
    id: str
    xyz: tuple[float | None, float | None, float | None]   # internal (east, north, up) frame
    sigma_xy: float
    sigma_z: float
    role: str            # control | check
    line: int

    @property
    def planimetric(self) -> bool:
        return self.xyz[0] is not None

    @property
    def height(self) -> bool:
        return self.xyz[2] is not None


@dataclass(frozen=True)
class Distance:
    """A measured distance between two ground points (distances.csv): a scale bar, a taped
    distance. Independent of the ground axes."""

    a: str
    b: str
    distance_m: float
    sigma_m: float
    line: int


@dataclass
class Block:
    """A block as read. ``camera`` is the paper's ideal film camera that every method works
    with; a block with other cameras has ``camera`` None and its observations in each
    camera's own unit until runtime/models/camera.py idealise() turns them into ideal image
    coordinates of a reference camera (and keeps the measurements in ``measured``)."""

    path: Path
    camera: Camera | None
    options: Options
    photos: dict[str, Photo]
    models: list[Model]
    observations: list[ImageObs]
    ground: dict[str, GroundPoint]
    models_given: bool = True
    warnings: list[str] = field(default_factory=list)
    cameras: dict[str, CameraSpec] = field(default_factory=dict)
    measured: list[ImageObs] | None = None   # the observations as measured, once idealised
    turns: int = 0   # quarter turns (counter-clockwise) of the camera frame to the ideal one: the base along +x
    distances: list[Distance] = field(default_factory=list)   # distances.csv, when given
    gnss: Gnss | None = None   # set when some photo has a GNSS observation
    imu: Imu | None = None     # set when some photo has IMU angles

    @property
    def ideal(self) -> bool:
        """True when every method can work with the block as it is (``camera`` set)."""
        return self.camera is not None

    @property
    def shared_rows(self) -> bool:
        """True when some image rows carry no model_id (one row serves several models)."""
        return any(o.model is None for o in self.observations)

    def control(self) -> dict[str, GroundPoint]:
        return {k: g for k, g in self.ground.items() if g.role == "control"}

    def check(self) -> dict[str, GroundPoint]:
        return {k: g for k, g in self.ground.items() if g.role == "check"}


# ----------------------------------------------------------------------------------


class Problems(list):
    def add(self, file: str, line: int | None, column: str | None, message: str) -> None:
        where = file + (f":{line}" if line is not None else "") + (f":{column}" if column else "")
        self.append(f"{where}: {message}")


def read_csv(path: Path, required: tuple[str, ...], optional: tuple[str, ...], problems: Problems,
             one_of: tuple[str, ...] = ()):
    """Rows of a CSV file as (line number, {column: text}); None if the file is unusable.

    ``one_of``: optional columns of which the header must hold at least one pair (x_mm, y_mm
    or x_px, y_px), in pairs."""
    name = path.name
    if not path.is_file():
        problems.add(name, None, None, f"missing file (expected {path})")
        return None
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        problems.add(name, None, None, f"cannot be read as UTF-8 text ({e})")
        return None
    lines = [(i + 1, ln) for i, ln in enumerate(text.splitlines()) if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        problems.add(name, None, None, f"empty file (expected a header: {','.join(required)})")
        return None
    header_line, header = lines[0]
    columns = [c.strip() for c in next(csv.reader([header]))]
    bad = False
    for c in required:
        if c not in columns:
            problems.add(name, header_line, c, f"missing column '{c}' (expected columns {','.join(required)})")
            bad = True
    pairs = [one_of[i:i + 2] for i in range(0, len(one_of), 2)]
    if pairs and not any(all(c in columns for c in p) for p in pairs):
        problems.add(name, header_line, pairs[0][0], "missing columns " + " or ".join(",".join(p) for p in pairs))
        bad = True
    for c in columns:
        if c not in required + optional:
            problems.add(name, header_line, c, f"unknown column '{c}' (allowed: {','.join(required + optional)})")
            bad = True
    if len(set(columns)) != len(columns):
        problems.add(name, header_line, None, "a column is named twice")
        bad = True
    if bad:
        return None
    rows = []
    for lineno, ln in lines[1:]:
        values = [v.strip() for v in next(csv.reader([ln]))]
        if len(values) != len(columns):
            problems.add(name, lineno, None, f"{len(values)} fields (expected {len(columns)}: {','.join(columns)})")
            continue
        rows.append((lineno, dict(zip(columns, values))))
    return rows


def parse_number(problems, file, line, column, text, *, positive=False, nonnegative=False, optional=False,
            sigma=False):
    if text == "" and optional:
        return None
    try:
        v = float(text)
    except ValueError:
        problems.add(file, line, column, f"'{text}' is not a number")
        return None
    if not math.isfinite(v):
        problems.add(file, line, column, f"'{text}' is not a finite number")
        return None
    if positive and v <= 0:
        problems.add(file, line, column, f"{text} must be > 0")
        return None
    if nonnegative and v < 0:
        problems.add(file, line, column, f"{text} must be >= 0")
        return None
    if sigma and sigma_problem(v):
        problems.add(file, line, column, sigma_problem(v))
        return None
    return v


def _to_internal(axes: str, x, y, z):
    """Input ground axes -> internal right-handed (east, north, up)."""
    return (y, x, z) if axes == "north-east-up" else (x, y, z)


def to_input_axes(axes: str, v):
    """Internal (east, north, up) -> the block's ground axes (the swap is its own inverse).

    Works on a 3-vector or on the last axis of an array; a 3x3 covariance needs
    :func:`cov_to_input_axes`."""
    v = list(v) if not hasattr(v, "shape") else v
    if axes != "north-east-up":
        return v
    return v[..., [1, 0, 2]] if hasattr(v, "shape") else [v[1], v[0], v[2]]


def cov_to_input_axes(axes: str, c):
    return c[[1, 0, 2]][:, [1, 0, 2]] if axes == "north-east-up" else c


def _toml(path: Path, problems: Problems):
    if not path.is_file():
        problems.add("block.toml", None, None, f"missing file (expected {path})")
        return None
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        problems.add("block.toml", None, None, f"not valid TOML ({e})")
        return None


# raw measurements (runtime/io/raw.py validates them) and the exchange CRS (runtime/report/geojson.py)
RAW_SETTINGS = {"interior": {"transformation", "unit_mm"},
                "stereocomparator": {"x_offset", "y_offset", "p_offset", "q_offset"},
                "ground": {"axes", "earth_curvature", "refraction", "crs", "frame"},
                "gnss": {"lever_arm_m", "estimate_lever_arm", "strip_offsets"},
                "imu": {"estimate_boresight"}}


def _settings(doc: dict, problems: Problems, base: Path | None = None):
    known = {"options": {"angles", "tolerance_m", "max_iterations", "shared_rows", "accelerate"},
             "ground": {"axes", "earth_curvature", "refraction"}}
    known.update(RAW_SETTINGS)
    for section, value in doc.items():
        if section in ("camera", "cameras"):
            continue   # runtime/io/cameras.py
        if section not in known or not isinstance(value, dict):
            problems.add("block.toml", None, section,
                         f"unknown section [{section}] (allowed: camera, cameras, {', '.join(known)})")
            continue
        for key in value:
            if key not in known[section]:
                problems.add("block.toml", None, f"{section}.{key}",
                             f"unknown setting (allowed in [{section}]: {', '.join(sorted(known[section]))})")
    cameras = read_cameras(doc, problems, base)

    def num(section, key, default=None, positive=False):
        raw = doc.get(section, {}).get(key, default)
        if raw is None:
            problems.add("block.toml", None, f"{section}.{key}", "missing (required)")
            return None
        if isinstance(raw, bool) or not isinstance(raw, (int, float)) or not math.isfinite(raw):
            problems.add("block.toml", None, f"{section}.{key}", f"{raw!r} is not a finite number")
            return None
        if positive and raw <= 0:
            problems.add("block.toml", None, f"{section}.{key}", f"{raw} must be > 0")
            return None
        if key.startswith("sigma") and sigma_problem(float(raw)):
            problems.add("block.toml", None, f"{section}.{key}", sigma_problem(float(raw)))
            return None
        return float(raw)

    opt = doc.get("options", {})
    gr = doc.get("ground", {})
    angles = opt.get("angles", "alpha-omega-kappa")
    if angles not in ANGLE_SYSTEMS:
        problems.add("block.toml", None, "options.angles", f"{angles!r} (expected one of {', '.join(ANGLE_SYSTEMS)})")
    axes = gr.get("axes", "east-north-up")
    if axes not in AXES:
        problems.add("block.toml", None, "ground.axes", f"{axes!r} (expected one of {', '.join(AXES)})")
    flags = {}
    for section, key, default in (("ground", "earth_curvature", False), ("ground", "refraction", False),
                                  ("options", "accelerate", True)):
        v = doc.get(section, {}).get(key, default)
        if not isinstance(v, bool):
            problems.add("block.toml", None, f"{section}.{key}", f"{v!r} (expected true or false)")
        flags[key] = bool(v)
    crs = crs_problem(gr.get("crs"), problems)
    frame = gr.get("frame", "local")
    if frame not in ("local", "grid"):
        problems.add("block.toml", None, "ground.frame", f"{frame!r} (expected \"local\" or \"grid\")")
    elif frame == "local" and crs and flags["earth_curvature"]:
        problems.add("block.toml", None, "ground.earth_curvature",
                     "with a crs the block is adjusted in a local Cartesian frame, which holds the earth's curvature "
                     "exactly: remove earth_curvature (it approximates it for blocks without a crs), or set frame = "
                     "\"grid\" to adjust the grid as if Cartesian")
    tol = num("options", "tolerance_m", 1e-4, positive=True)
    maxit = opt.get("max_iterations", 20)
    if not isinstance(maxit, int) or isinstance(maxit, bool) or maxit < 1:
        problems.add("block.toml", None, "options.max_iterations", f"{maxit!r} (expected an integer >= 1)")
        maxit = 20
    shared = opt.get("shared_rows", "copy")
    if shared not in ("copy", "shared"):
        problems.add("block.toml", None, "options.shared_rows", f"{shared!r} (expected \"copy\" or \"shared\")")
    if tol is None or angles not in ANGLE_SYSTEMS or axes not in AXES:
        return {}, None
    return (cameras,
            Options(ANGLE_SYSTEMS[angles], axes, flags["earth_curvature"], flags["refraction"], tol, maxit, shared,
                    flags["accelerate"], crs, frame if frame in ("local", "grid") else "local"))


def crs_problem(name, problems) -> str | None:
    """[ground] crs validated by pyproj: a projected CRS (ground coordinates in metres)."""
    if name is None:
        return None
    try:
        crs = CRS.from_user_input(name) if isinstance(name, str) else None
    except CRSError as e:
        problems.add("block.toml", None, "ground.crs", f"{name!r} is not a coordinate reference system pyproj knows ({e})")
        return None
    if crs is None or not crs.is_projected:
        problems.add("block.toml", None, "ground.crs",
                     f"{name!r} (expected a projected CRS such as \"EPSG:32633\": ground coordinates in metres)")
        return None
    return name


def read_block(path: str | Path) -> Block:
    """Read a block directory; raises BlockError listing every problem found."""
    path = Path(path)
    problems = Problems()
    if not path.is_dir():
        raise BlockError([f"{path}: not a directory (expected a block directory, see docs/format.md)"])
    doc = _toml(path / "block.toml", problems)
    cameras, options = _settings(doc, problems, path) if doc is not None else ({}, None)
    axes = options.axes if options else "east-north-up"

    photos: dict[str, Photo] = {}
    rows = read_csv(path / "photos.csv", ("photo_id", "strip"), ("X", "Y", "Z", "camera") + OBSERVED_COLUMNS, problems)
    photos_ok = rows is not None  # else every reference to a photo would repeat that one problem
    observed = _observed_columns(path / "photos.csv", rows, options, problems)
    for line, r in rows or []:
        pid = r["photo_id"]
        if not pid:
            problems.add("photos.csv", line, "photo_id", "empty id")
            continue
        if pid in photos:
            problems.add("photos.csv", line, "photo_id", f"duplicate photo '{pid}'")
            continue
        approx = None
        if any(r.get(c) for c in ("X", "Y", "Z")):
            xyz = [parse_number(problems, "photos.csv", line, c, r.get(c, "")) for c in ("X", "Y", "Z")]
            approx = _to_internal(axes, *xyz) if None not in xyz else None
        cam = r.get("camera") or DEFAULT
        if cameras and cam not in cameras:
            if r.get("camera"):
                problems.add("photos.csv", line, "camera",
                             f"camera '{cam}' is not in block.toml (its cameras: {', '.join(cameras)})")
            else:
                problems.add("photos.csv", line, "camera",
                             f"empty: the block has several cameras ({', '.join(cameras)}); name this photo's")
        photos[pid] = Photo(pid, r["strip"], approx, line, cam, *_photo_observations(r, line, axes, observed, problems))
    gnss, imu = _gnss_imu_settings(doc or {}, photos, observed, problems)

    models: list[Model] = []
    refused: set[str] = set()   # models reported once already: their rows are not reported again
    models_given = (path / "models.csv").exists()
    if models_given:
        rows = read_csv(path / "models.csv", ("model_id", "left_photo", "right_photo"), (), problems)
        models_ok = rows is not None
        seen = set()
        for line, r in rows or []:
            mid = r["model_id"]
            if mid in seen:
                problems.add("models.csv", line, "model_id", f"duplicate model '{mid}'")
                continue
            seen.add(mid)
            ok = True
            for col in ("left_photo", "right_photo"):
                if r[col] not in photos:
                    if photos_ok:
                        problems.add("models.csv", line, col, f"photo '{r[col]}' is not in photos.csv")
                    ok = False
            if ok and r["left_photo"] == r["right_photo"]:
                problems.add("models.csv", line, "right_photo", "the same photo as left_photo")
                ok = False
            if ok:
                models.append(Model(mid, r["left_photo"], r["right_photo"], line))
            else:
                refused.add(mid)
    else:
        by_strip: dict[str, list[str]] = {}
        for p in photos.values():
            by_strip.setdefault(p.strip, []).append(p.id)
        for ids in by_strip.values():
            for a, b in zip(ids, ids[1:]):
                models.append(Model(f"{a}-{b}", a, b, photos[b].line))

    model_ids = {m.id: m for m in models}
    unknown_refs: dict[tuple[str, str], list[int]] = {}   # (column, id) -> lines: reported once, at the first
    obs: list[ImageObs] = []
    units = {c.unit for c in cameras.values()} or {"mm"}
    # both units' columns are accepted, so that a row giving the other camera's is told why not
    listed = ("mm", "px")
    coordinates = tuple(f"{a}_{u}" for u in listed for a in ("x", "y"))
    sigmas = tuple(f"sigma_{a}_{u}" for u in listed for a in ("x", "y"))
    wrong_unit: dict[tuple[str, str], list[int]] = {}   # (camera, column) -> lines: reported once
    # a block of one unit requires its pair of columns; a mixed one each row's own
    required = tuple(f"{a}_{u}" for u in units for a in ("x", "y")) if len(units) == 1 else ()
    rows = read_csv(path / "image_points.csv", ("photo_id", "point_id") + required,
                     tuple(c for c in coordinates if c not in required) + sigmas + ("rho_xy", "model_id"), problems,
                     one_of=() if required else coordinates)
    image_ok = rows is not None  # else every distance's points would be reported unknown
    named = {r["point_id"] for _, r in rows or []}
    seen_obs = set()
    for line, r in rows or []:
        f = "image_points.csv"
        pid, pt = r["photo_id"], r["point_id"]
        ok = True
        if pid not in photos:
            if photos_ok:
                unknown_refs.setdefault(("photo_id", pid), []).append(line)
            ok = False
        if not pt:
            problems.add(f, line, "point_id", "empty id")
            ok = False
        cam = cameras.get(photos[pid].camera) if pid in photos else None
        unit = cam.unit if cam else "mm"
        for other in ("mm", "px"):
            given = [c for c in (f"x_{other}", f"y_{other}", f"sigma_x_{other}", f"sigma_y_{other}") if r.get(c)]
            if other != unit and cam is not None and given:
                wrong_unit.setdefault((cam.name, given[0]), []).append(line)
                ok = False
        x = parse_number(problems, f, line, f"x_{unit}", r.get(f"x_{unit}", ""))
        y = parse_number(problems, f, line, f"y_{unit}", r.get(f"y_{unit}", ""))
        default = cam.sigma if cam else 1.0
        sx = parse_number(problems, f, line, f"sigma_x_{unit}", r.get(f"sigma_x_{unit}", ""), positive=True,
                          optional=True, sigma=True)
        sy = parse_number(problems, f, line, f"sigma_y_{unit}", r.get(f"sigma_y_{unit}", ""), positive=True,
                          optional=True, sigma=True)
        rho = parse_number(problems, f, line, "rho_xy", r.get("rho_xy", ""), optional=True)
        if rho is not None and not -1 < rho < 1:
            problems.add(f, line, "rho_xy", f"{rho} must lie in (-1, 1)")
            ok = False
        mid = r.get("model_id") or None
        if mid is not None:
            m = model_ids.get(mid)
            if m is None:
                if mid not in refused and (models_ok if models_given else photos_ok):
                    unknown_refs.setdefault(("model_id", mid), []).append(line)
                ok = False
            elif pid in photos and pid not in (m.left, m.right):
                problems.add(f, line, "model_id", f"photo '{pid}' is not in model '{mid}' ({m.left}, {m.right})")
                ok = False
        if unit == "mm":
            for v, col in ((x, "x_mm"), (y, "y_mm")):
                if v is not None and abs(v) > 200:
                    problems.add(f, line, col, f"{v} mm is outside any aerial format (|x|, |y| <= 200 mm): "
                                 "are the coordinates in mm?")
                    ok = False
        elif cam is not None and cam.format:
            for v, col, size in ((x, "x_px", cam.format[0]), (y, "y_px", cam.format[1])):
                if v is not None and not 0 <= v <= size:
                    problems.add(f, line, col, f"{v} px is outside the image of camera '{cam.name}' "
                                 f"(0..{size:g} px)")
                    ok = False
        key = (pid, pt, mid)
        if ok and key in seen_obs:
            problems.add(f, line, "point_id", f"point '{pt}' measured twice on photo '{pid}'"
                         + (f" in model '{mid}'" if mid else ""))
            ok = False
        seen_obs.add(key)
        if ok and None not in (x, y):
            obs.append(ImageObs(pid, pt, x, y, sx or default, sy or default, rho or 0.0, mid, line))

    for (name, col), lines in wrong_unit.items():
        unit = cameras[name].unit
        more = f" (and on {len(lines) - 1} more rows, the last at line {lines[-1]})" if len(lines) > 1 else ""
        problems.add("image_points.csv", lines[0], col, f"camera '{name}' ({cameras[name].model}) measures in "
                     f"{unit}: give x_{unit}, y_{unit}" + more)
    for (col, ref), lines in unknown_refs.items():
        what = f"photo '{ref}' is not in photos.csv" if col == "photo_id" else f"model '{ref}' is not a model of the block"
        more = f" (and on {len(lines) - 1} more rows, the last at line {lines[-1]})" if len(lines) > 1 else ""
        problems.add("image_points.csv", lines[0], col, what + more)
    ground: dict[str, GroundPoint] = {}
    rows = read_csv(path / "ground_points.csv", ("point_id", "X", "Y", "Z", "sigma_xy", "sigma_z", "role"), (),
                     problems)
    for line, r in rows or []:
        f = "ground_points.csv"
        gid = r["point_id"]
        if gid in ground:
            problems.add(f, line, "point_id", f"duplicate point '{gid}'")
            continue
        role = r["role"]
        if role not in ("control", "check"):
            problems.add(f, line, "role", f"'{role}' (expected control or check)")
            continue
        xyz = [parse_number(problems, f, line, c, r[c], optional=True) for c in ("X", "Y", "Z")]
        if (xyz[0] is None) != (xyz[1] is None) and r["X"] + r["Y"]:
            problems.add(f, line, "X", "X and Y must be given together")
            continue
        if all(v is None for v in xyz):
            if any(r[c] for c in ("X", "Y", "Z")):
                continue  # a number error was reported
            problems.add(f, line, "X", "no coordinates")
            continue
        if role == "check" and None in xyz:
            problems.add(f, line, "Z" if xyz[2] is None else "X", "a check point needs X, Y and Z")
            continue
        sxy = parse_number(problems, f, line, "sigma_xy", r["sigma_xy"] or "0", nonnegative=True, sigma=True)
        sz = parse_number(problems, f, line, "sigma_z", r["sigma_z"] or "0", nonnegative=True, sigma=True)
        if sxy is None or sz is None:
            continue
        ground[gid] = GroundPoint(gid, _to_internal(axes, *xyz), sxy, sz, role, line)

    distances = read_distances(path / "distances.csv", named, problems) if image_ok else []
    if problems:
        raise BlockError(list(problems))
    only = next(iter(cameras.values()))
    camera = (Camera(only.value("f"), only.value("x0"), only.value("y0"), only.sigma)
              if len(cameras) == 1 and only.ideal else None)
    block = Block(path, camera, options, photos, models, obs, ground, models_given, cameras=cameras,
                  distances=distances, gnss=gnss, imu=imu)
    _check_consistency(block)
    return block


def read_distances(path: Path, measured: set[str], problems: Problems) -> list[Distance]:
    """distances.csv (optional): point_a,point_b,distance_m,sigma_m; both points measured on
    a photo, the distance and its sigma > 0."""
    if not path.exists():
        return []
    f = path.name
    out = []
    for line, r in read_csv(path, ("point_a", "point_b", "distance_m", "sigma_m"), (), problems) or []:
        ok = True
        for col in ("point_a", "point_b"):
            if not r[col]:
                problems.add(f, line, col, "empty id")
                ok = False
            elif r[col] not in measured:
                problems.add(f, line, col, f"point '{r[col]}' is measured on no photo (image_points.csv)")
                ok = False
        if ok and r["point_a"] == r["point_b"]:
            problems.add(f, line, "point_b", f"the same point as point_a ('{r['point_a']}')")
            ok = False
        d = parse_number(problems, f, line, "distance_m", r["distance_m"], positive=True)
        sigma = parse_number(problems, f, line, "sigma_m", r["sigma_m"], positive=True, sigma=True)
        if ok and d is not None and sigma is not None:
            out.append(Distance(r["point_a"], r["point_b"], d, sigma, line))
    return out


GNSS_SIGMAS = (("sigma_X", "sigma_Y", "sigma_Z"), ("sigma_xy", "sigma_z"))
ALL_ANGLES = tuple(dict.fromkeys(a for names in ANGLE_NAMES.values() for a in names))
OBSERVED_COLUMNS = (tuple(c for s in GNSS_SIGMAS for c in s) + ("time",) + ALL_ANGLES
                    + tuple(f"sigma_{a}" for a in ALL_ANGLES))


@dataclass(frozen=True)
class _Observed:
    """Which observations photos.csv's header gives: the GNSS sigmas' form, the time, the IMU's angles."""

    gnss: tuple[str, ...] = ()      # the sigma columns (one of GNSS_SIGMAS), () without GNSS
    time: bool = False
    angles: tuple[str, ...] = ()    # the block's angle names, () without IMU
    refused: tuple[str, ...] = ()   # "gnss", "imu": columns reported bad, not to be reported again


def _header_line(path: Path) -> int | None:
    try:
        for i, ln in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if ln.strip() and not ln.lstrip().startswith("#"):
                return i
    except (OSError, UnicodeDecodeError):
        pass
    return None


def _observed_columns(path: Path, rows, options: Options | None, problems: Problems) -> _Observed:
    if not rows:
        return _Observed()
    cols = set(rows[0][1])
    f, line = "photos.csv", _header_line(path)
    forms = [s for s in GNSS_SIGMAS if any(c in cols for c in s)]
    gnss: tuple[str, ...] = ()
    refused = []
    if len(forms) == 2:
        problems.add(f, line, "sigma_xy", "give the GNSS sigmas as sigma_X,sigma_Y,sigma_Z or as sigma_xy,sigma_z, "
                     "not both")
        refused.append("gnss")
    elif forms:
        missing = [c for c in forms[0] + ("X", "Y", "Z") if c not in cols]
        if missing:
            problems.add(f, line, missing[0], f"missing column '{missing[0]}' (GNSS centres need X,Y,Z and "
                         f"{','.join(forms[0])})")
            refused.append("gnss")
        else:
            gnss = forms[0]
    if "time" in cols and not gnss and not refused:
        problems.add(f, line, "time", "a time column without GNSS observations (expected sigma_X,sigma_Y,sigma_Z or "
                     "sigma_xy,sigma_z with X,Y,Z)")
    angles: tuple[str, ...] = ()
    given = [c for c in OBSERVED_COLUMNS if c.removeprefix("sigma_") in ALL_ANGLES and c in cols]
    if given and options is not None:
        names = ANGLE_NAMES[options.angles]
        wrong = [c for c in given if c.removeprefix("sigma_") not in names]
        missing = [c for c in names + tuple(f"sigma_{a}" for a in names) if c not in cols]
        if wrong:
            problems.add(f, line, wrong[0], f"'{wrong[0]}' is not an angle of the block's system "
                         f"{options.angles_name} (IMU columns: {','.join(names)} with sigma_{',sigma_'.join(names)})")
            refused.append("imu")
        elif missing:
            problems.add(f, line, missing[0], f"missing column '{missing[0]}' (IMU attitudes need "
                         f"{','.join(names)} with sigma_{',sigma_'.join(names)})")
            refused.append("imu")
        else:
            angles = names
    return _Observed(gnss, gnss != () and "time" in cols, angles, tuple(refused))


def _photo_observations(r: dict, line: int, axes: str, observed: _Observed, problems: Problems):
    """A photos.csv row's GNSS sigmas (internal axes), time, IMU angles and their sigmas."""
    f = "photos.csv"

    def given(c, why, **kw):
        if not r[c]:
            problems.add(f, line, c, f"empty: {why}")
            return None
        return parse_number(problems, f, line, c, r[c], **kw)

    sigma = time = imu = imu_sigma = None
    if observed.gnss and any(r.get(c) for c in ("X", "Y", "Z")):
        s = [given(c, f"a photo with X,Y,Z needs its GNSS sigma {c} (> 0)", positive=True, sigma=True)
             for c in observed.gnss]
        if None not in s:
            sigma = tuple(_to_internal(axes, *(s if len(s) == 3 else (s[0], s[0], s[1]))))
        if observed.time:
            time = given("time", "the drift is linear in time (give every GNSS photo its time)")
    names = observed.angles
    if names and any(r.get(c) for c in names + tuple(f"sigma_{a}" for a in names)):
        why = "give the three IMU angles and their sigmas together"
        a = [given(c, why) for c in names]
        s = [given(f"sigma_{c}", why, positive=True, sigma=True) for c in names]
        if None not in a and None not in s:
            imu, imu_sigma = tuple(a), tuple(s)
    return sigma, time, imu, imu_sigma


def _gnss_imu_settings(doc: dict, photos: dict[str, Photo], observed: _Observed, problems: Problems):
    """[gnss] and [imu] of block.toml against what photos.csv observes."""
    f = "block.toml"
    gnss_doc, imu_doc = doc.get("gnss", {}), doc.get("imu", {})
    have_gnss = any(p.gnss_sigma is not None for p in photos.values())
    have_imu = any(p.imu is not None for p in photos.values())
    if not isinstance(gnss_doc, dict) or not isinstance(imu_doc, dict):
        return None, None   # reported by _settings
    gnss = imu = None
    if gnss_doc and not have_gnss and "gnss" not in observed.refused:
        key = "lever_arm_m" if "lever_arm_m" in gnss_doc else next(iter(gnss_doc))
        problems.add(f, None, f"gnss.{key}", "[gnss] without GNSS observations (expected photos.csv columns X,Y,Z "
                     "with sigma_X,sigma_Y,sigma_Z or sigma_xy,sigma_z)")
    elif have_gnss:
        lever = gnss_doc.get("lever_arm_m", [0.0, 0.0, 0.0])
        if (not isinstance(lever, list) or len(lever) != 3
                or any(isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) for v in lever)):
            problems.add(f, None, "gnss.lever_arm_m", f"{lever!r} (expected [dx, dy, dz], three numbers in metres)")
            lever = [0.0, 0.0, 0.0]
        estimate = gnss_doc.get("estimate_lever_arm", False)
        if not isinstance(estimate, bool):
            problems.add(f, None, "gnss.estimate_lever_arm", f"{estimate!r} (expected true or false)")
        offsets = gnss_doc.get("strip_offsets", "none")
        if offsets not in STRIP_OFFSETS:
            problems.add(f, None, "gnss.strip_offsets", f"{offsets!r} (expected one of {', '.join(STRIP_OFFSETS)})")
        if offsets == "shift-drift":
            by_strip: dict[str, list[Photo]] = {}
            for p in photos.values():
                if p.gnss_sigma is not None:
                    by_strip.setdefault(p.strip, []).append(p)
            for strip, ps in by_strip.items():
                taus = {p.time for p in ps} if observed.time else {p.id for p in ps}
                if len(taus) < 2:
                    problems.add("photos.csv", ps[0].line, "time" if observed.time else "strip",
                                 f"strip '{strip}' has {'GNSS photos at one time' if observed.time else 'one GNSS photo'}"
                                 ": its drift is not determined (expected strip_offsets = \"shift\" or more photos)")
        gnss = Gnss(tuple(float(v) for v in lever), bool(estimate), offsets if offsets in STRIP_OFFSETS else "none",
                    observed.time)
    if imu_doc and not have_imu and "imu" not in observed.refused:
        problems.add(f, None, f"imu.{next(iter(imu_doc))}", "[imu] without IMU observations (expected photos.csv "
                     "columns with the block's angle names and their sigma_ columns)")
    elif have_imu:
        bore = imu_doc.get("estimate_boresight", False)
        if not isinstance(bore, bool):
            problems.add(f, None, "imu.estimate_boresight", f"{bore!r} (expected true or false)")
        imu = Imu(bool(bore))
    return gnss, imu


def _check_consistency(block: Block) -> None:
    """Problems that need the whole block: points used nowhere, models without points."""
    problems = Problems()
    seen_points = {o.point for o in block.observations}
    for g in block.ground.values():
        if g.id not in seen_points:
            if g.role == "check":
                problems.add("ground_points.csv", g.line, "point_id",
                             f"check point '{g.id}' is measured on no photo (image_points.csv)")
            else:
                block.warnings.append(f"ground_points.csv:{g.line}: control point '{g.id}' is measured on no photo; ignored")
    if not block.models:
        problems.add("models.csv" if block.models_given else "photos.csv", None, None,
                     "the block has no stereo model (expected at least two photos in a strip)")
    in_models = {p for m in block.models for p in (m.left, m.right)}
    for p in block.photos.values():
        if p.id not in in_models:
            block.warnings.append(f"photos.csv: photo '{p.id}' is in no model; the independent-model methods ignore it")
    if problems:
        raise BlockError(list(problems))

"""Raw readings for a simulated block (``phototri simulate --raw comparator|stereocomparator``).

The image coordinates the simulator measured (with its lens distortion, smear and noise)
are read as an instrument would: each photo lies on the stage at its own place and turn,
on film that has shrunk by a different amount along and across (an affinity), and its
fiducial marks (calibrated positions, no distortion: they define the frame) are read
with their own noise. block.toml gets the calibration -- the fiducials and the
simulator's distortion, as a certificate table (comparator) or as its polynomial
coefficient (stereocomparator) -- so that ``phototri prepare`` recovers the image
coordinates without the distortion. Everything here is drawn after the simulator's own
draws, so a raw block has the same geometry and image noise as the plain one of its seed.

* comparator: readings in micrometres (``unit_mm = 0.001``), one stage setting per photo
  (per model and photo when the rows carry model_id);
* stereocomparator: left photo x, y and parallaxes p = x - x', q = y - y' in mm with
  reading offsets (``[stereocomparator]``); both photos are laid anew for every model.
"""

from __future__ import annotations

import numpy as np

FIDUCIALS = {"F1": (-100.0, -100.0), "F2": (100.0, -100.0), "F3": (100.0, 100.0), "F4": (-100.0, 100.0),
             "F5": (-105.0, 0.0), "F6": (105.0, 0.0), "F7": (0.0, -105.0), "F8": (0.0, 105.0)}
SHRINK = (1e-4, 6e-4)          # film shrinkage, per axis
SHEAR = 2e-4
STAGE_TURN_RAD = 0.03
OFFSETS = {"x_offset": 12.5, "y_offset": -7.25, "p_offset": 50.0, "q_offset": 20.0}
CERTIFICATE_RADII = tuple(float(r) for r in range(10, 141, 10))
KINDS = ("comparator", "stereocomparator")


def _stage(rng):
    """A stage setting: comparator = A @ fiducial-frame + t, A with turn, shrinkage and shear."""
    a = rng.uniform(-STAGE_TURN_RAD, STAGE_TURN_RAD)
    R = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    S = np.array([[1 - rng.uniform(*SHRINK), rng.uniform(-SHEAR, SHEAR)], [0.0, 1 - rng.uniform(*SHRINK)]])
    return R @ S, rng.uniform(100.0, 150.0, 2)


def readings(rng, kind: str, rows, models: dict[str, tuple[str, str]], fiducial_noise_mm: float,
             distortion_k: float, shared: bool) -> tuple[str, str, str]:
    """(file name, CSV text, block.toml addition) from the simulator's image rows
    (model_id or None, photo_id, point_id, x_mm, y_mm)."""
    fid = np.array(list(FIDUCIALS.values()))
    names = list(FIDUCIALS)
    stages: dict[tuple, tuple] = {}

    def stage(key):
        if key not in stages:
            stages[key] = _stage(rng)
        return stages[key]

    def noisy_fiducials(key):
        A, t = stage(key)
        return fid @ A.T + t + rng.normal(0.0, fiducial_noise_mm, fid.shape)

    rows = sorted(rows, key=lambda r: (str(r[0]), r[1], r[2]))
    if kind == "comparator":
        # a photo is laid on the comparator once; its fiducial rows carry no model_id
        L = [("photo_id,point_id,x,y" if shared else "model_id,photo_id,point_id,x,y")]
        for ph in sorted({ph for _, ph, *_ in rows}):
            A, t = stage(ph)
            pre = "" if shared else ","
            for n, c in zip(names, noisy_fiducials(ph)):
                L.append(f"{pre}{ph},{n},{c[0] * 1000:.3f},{c[1] * 1000:.3f}")
            for rm, rph, pt, x, y in rows:
                if rph == ph:
                    c = A @ [x, y] + t
                    L.append(f"{'' if shared else rm + ','}{ph},{pt},{c[0] * 1000:.9f},{c[1] * 1000:.9f}")
        table = ", ".join(f"{r:g}" for r in CERTIFICATE_RADII)
        drs = ", ".join(f"{distortion_k * r**3:.7f}" for r in CERTIFICATE_RADII)
        toml = (f"distortion_radii_mm = [{table}]\ndistortion_dr_mm = [{drs}]\n", "[interior]\n"
                "transformation = \"affine\"\nunit_mm = 0.001     # the comparator reads micrometres\n")
        return "comparator.csv", "\n".join(L) + "\n", toml
    if shared:
        raise ValueError("stereocomparator readings are per model: not with shared rows")
    by = {(m, ph, pt): (x, y) for m, ph, pt, x, y in rows}
    o = OFFSETS
    L = ["model_id,point_id,x,y,p,q"]
    for mid, (left, right) in sorted(models.items()):
        fl, fr = noisy_fiducials((mid, left)), noisy_fiducials((mid, right))
        for n, cl, cr in zip(names, fl, fr):
            L.append(f"{mid},{n},{cl[0] + o['x_offset']:.9f},{cl[1] + o['y_offset']:.9f},"
                     f"{cl[0] - cr[0] + o['p_offset']:.9f},{cl[1] - cr[1] + o['q_offset']:.9f}")
        (Al, tl), (Ar, tr) = stage((mid, left)), stage((mid, right))
        for pt in sorted({pt for m, ph, pt in by if m == mid}):
            cl = Al @ by[(mid, left, pt)] + tl
            cr = Ar @ by[(mid, right, pt)] + tr
            L.append(f"{mid},{pt},{cl[0] + o['x_offset']:.9f},{cl[1] + o['y_offset']:.9f},"
                     f"{cl[0] - cr[0] + o['p_offset']:.9f},{cl[1] - cr[1] + o['q_offset']:.9f}")
    toml = (f"distortion_k = [{distortion_k!r}]   # dr = k1 r^3 [mm]\n", "[interior]\ntransformation = \"affine\"\n\n"
            "[stereocomparator]   # reading offsets, subtracted from the readings [mm]\n"
            + "".join(f"{k} = {v!r}\n" for k, v in o.items()))
    return "stereocomparator.csv", "\n".join(L) + "\n", toml


def fiducial_toml() -> str:
    return "fiducials = { " + ", ".join(f"{n} = [{x!r}, {y!r}]" for n, (x, y) in FIDUCIALS.items()) + " }\n"

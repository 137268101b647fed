"""The numba kernel against the slow reference (tests/reference.py), and the paper's claims."""

from __future__ import annotations

import math
import tomllib
from functools import lru_cache

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import reference as ref
from sbeh_yield.harvest import kernel as K
from sbeh_yield.inputs.design import load_design
from sbeh_yield.paths import data_dir

from sbeh_yield.harvest.axles import DEFAULT_STEP_PER_OMEGA
from sbeh_yield.harvest.layout import design_params

STEP = DEFAULT_STEP_PER_OMEGA  # the kernel as the product runs it
DESIGN = load_design("paper-prototype")
PAPER_AXLE = tomllib.loads((data_dir() / "vehicles" / "paper-sedan.toml").read_text())["axle"]


def axle(ms, mu, ks, cs, ku) -> dict:
    return {"sprung_mass_kg": ms, "unsprung_mass_kg": mu, "suspension_stiffness_n_per_m": ks,
            "suspension_damping_ns_per_m": cs, "tire_stiffness_n_per_m": ku}


# From a motorcycle wheel (150 kg on the axle, light unsprung mass, soft tire) to a loaded truck
# axle (10 t, 2 MN/m dual tires, 700 kg unsprung).
AXLES = {
    "motorcycle": axle(130.0, 20.0, 20000.0, 1200.0, 140000.0),
    "paper-sedan": PAPER_AXLE,
    "car": axle(650.0, 80.0, 40000.0, 3000.0, 400000.0),
    "truck": axle(9300.0, 700.0, 1.2e6, 20000.0, 2.0e6),
}
SPEEDS_KMH = (2.0, 5.0, 10.0, 20.0, 40.0)
DRIVES = ("mmr", "rigid")


def _cases() -> dict[str, tuple[str, list]]:
    cases = {}
    for drive in DRIVES:
        for name, a in AXLES.items():
            for kmh in SPEEDS_KMH:
                cases[f"{drive}-{name}-{kmh:g}kmh"] = (drive, [(0.0, kmh / 3.6, a)])
        for kmh in SPEEDS_KMH:  # close tandem: two truck axles 1.3 m apart, state carried over
            v = kmh / 3.6
            cases[f"{drive}-tandem-{kmh:g}kmh"] = (drive, [(0.0, v, AXLES["truck"]), (1.3 / v, v, AXLES["truck"])])
        for kmh in (5.0, 10.0, 20.0):  # two sedans (2.7 m wheelbase) 0.5 s apart: generator spinning
            v = kmh / 3.6
            rear = 2.7 / v
            arrivals = [(0.0, v, AXLES["car"]), (rear, v, AXLES["car"]),
                        (rear + 0.5, v, AXLES["car"]), (2 * rear + 0.5, v, AXLES["car"])]
            cases[f"{drive}-two-cars-{kmh:g}kmh"] = (drive, arrivals)
        # docs/physics.md edge case: the next axle arrives while the previous tire is on the cover
        v = 5.0 / 3.6
        cases[f"{drive}-overlap-5kmh"] = (drive, [(0.0, v, PAPER_AXLE), (0.2 / v, v, AXLES["car"])])
    return cases


CASES = _cases()


def axle_row(a: dict) -> np.ndarray:
    row = np.zeros(K.N_AXLE)
    row[K.A_MS] = a["sprung_mass_kg"]
    row[K.A_MU] = a["unsprung_mass_kg"]
    row[K.A_KS] = a["suspension_stiffness_n_per_m"]
    row[K.A_CS] = a["suspension_damping_ns_per_m"]
    row[K.A_KU] = a["tire_stiffness_n_per_m"]
    row[K.A_PATCH] = a.get("contact_length_m", 0.0)
    return row


def kernel_streams(streams: list[tuple[np.ndarray, str, list]]) -> list[list[dict]]:
    """Run many bumps' streams in ONE simulate_streams call; per stream a list of row dicts."""
    offsets = np.zeros(len(streams) + 1, np.int64)
    offsets[1:] = np.cumsum([len(arr) for _, _, arr in streams])
    params = np.array([p for p, _, _ in streams])
    mmr = np.array([drive == "mmr" for _, drive, _ in streams])
    flat = [a for _, _, arr in streams for a in arr]
    out = K.simulate_streams(offsets, params, mmr, np.array([a[0] for a in flat]),
                             np.array([a[1] for a in flat]), np.array([axle_row(a[2]) for a in flat]), STEP)
    rows = [dict(zip(K.OUTPUT_NAMES, r)) for r in out]
    return [rows[offsets[i]:offsets[i + 1]] for i in range(len(streams))]


@lru_cache(maxsize=None)
def kernel_results() -> dict[str, list[dict]]:
    names = list(CASES)
    res = kernel_streams([(design_params(DESIGN), *CASES[n]) for n in names])
    return dict(zip(names, res))


@lru_cache(maxsize=None)
def reference_results(name: str) -> list[dict]:
    drive, arrivals = CASES[name]
    return ref.reference_stream(DESIGN, drive, arrivals)


def ledger_residual(r: dict) -> float:
    return (r["tire_work_j"] + r["stored_start_j"]
            - (r["energy_j"] + r["mechanical_loss_j"] + r["impact_loss_j"] + r["stored_end_j"]))


def _pairs(name):
    return list(zip(kernel_results()[name], reference_results(name)))


# ------------------------------------------------------------------ kernel vs reference
@pytest.mark.parametrize("name", list(CASES))
def test_kernel_matches_reference(name):
    """Electrical energy and tire work within 1 %, peak power within 3 %, same bottoming."""
    for i, (k, r) in enumerate(_pairs(name)):
        scale = max(abs(r["tire_work_j"]), 1.0)
        where = f"{name} axle {i}: kernel {k} vs reference {r}"
        assert abs(k["energy_j"] - r["energy_j"]) <= 0.01 * abs(r["energy_j"]) + 1e-6 * scale, where
        assert abs(k["energy_load_j"] - r["energy_load_j"]) <= 0.01 * abs(r["energy_load_j"]) + 1e-6 * scale, where
        assert abs(k["tire_work_j"] - r["tire_work_j"]) <= 0.01 * abs(r["tire_work_j"]) + 1e-6, where
        assert k["peak_power_w"] == pytest.approx(r["peak_power_w"], rel=0.03, abs=1e-3), where
        assert bool(k["bottomed_out"]) == r["bottomed_out"], where
        assert k["stored_start_j"] == pytest.approx(r["stored_start_j"], rel=0.01, abs=1e-3 * scale), where
        assert k["body_peak_accel_mps2"] == pytest.approx(r["body_peak_accel_mps2"], rel=0.03), where


@pytest.mark.parametrize("name", list(CASES))
def test_ledger_closes(name):
    """tire work + stored start = electrical + mechanical + impact + stored end, within 0.5 %
    of the tire work, in both implementations, axle by axle."""
    for i, (k, r) in enumerate(_pairs(name)):
        for who, row in (("kernel", k), ("reference", r)):
            tol = 0.005 * max(abs(row["tire_work_j"]), 1e-3)
            assert abs(ledger_residual(row)) <= tol, f"{who} {name} axle {i}: {row}"


def test_grid_spans_the_regimes():
    """The grid really exercises bottoming, no bottoming, and carried-over generator energy."""
    rows = [r for n in CASES for r in reference_results(n)]
    assert any(r["bottomed_out"] for r in rows) and not all(r["bottomed_out"] for r in rows)
    # the second car's front axle, 0.5 s after the first car's rear axle: generator still spinning
    carried = [reference_results(n)[2] for n in CASES if "two-cars" in n and n.startswith("mmr")]
    assert min(r["stored_start_j"] for r in carried) > 1.0


def test_batched_bumps_equal_single_bumps():
    """Bumps are independent: one call with every stream gives what each stream gives alone."""
    for name in ("mmr-tandem-10kmh", "rigid-two-cars-10kmh", "mmr-motorcycle-2kmh"):
        (alone,) = kernel_streams([(design_params(DESIGN), *CASES[name])])
        for a, b in zip(alone, kernel_results()[name]):
            assert a == b


# ------------------------------------------------------------------ the paper's claims
def _paper(drive: str, kmh: float) -> tuple[dict, dict]:
    v = kmh / 3.6
    (k,) = kernel_streams([(design_params(DESIGN), drive, [(0.0, v, PAPER_AXLE)])])[0]
    (r,) = ref.reference_stream(DESIGN, drive, [(0.0, v, PAPER_AXLE)])
    return k, r


@pytest.mark.parametrize("kmh", [5.0, 10.0])
def test_paper_mmr_harvests_4_to_5_times_rigid(kmh):
    """Paper Sec. 4.1 / conclusions: the MMR design harvests about 4-5 times the rigid one."""
    km, rm = _paper("mmr", kmh)
    kr, rr = _paper("rigid", kmh)
    for mmr, rigid in ((km, kr), (rm, rr)):
        ratio = mmr["energy_j"] / rigid["energy_j"]
        assert 3.5 <= ratio <= 6.0, ratio


def test_paper_peak_power_at_2kmh_of_order_200w():
    """Paper: up to about 200 W peak (one phase of three, measured) for a sedan at 2 km/h. The
    model gives the whole machine's C_e w^2 with Table 1's lumped axle, so 'of the order' is
    taken as 100-600 W."""
    for row in _paper("mmr", 2.0):
        assert 100.0 <= row["peak_power_w"] <= 600.0, row["peak_power_w"]


def _axle_modes_hz(a: dict) -> tuple[np.ndarray, np.ndarray]:
    """Natural and damped frequencies [Hz] of the linear two-mass axle on a fixed road."""
    ms, mu = a["sprung_mass_kg"], a["unsprung_mass_kg"]
    ks, cs, ku = a["suspension_stiffness_n_per_m"], a["suspension_damping_ns_per_m"], a["tire_stiffness_n_per_m"]
    m = np.diag([ms, mu])
    k = np.array([[ks, -ks], [-ks, ks + ku]])
    c = np.array([[cs, -cs], [-cs, cs]])
    a_mat = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    lam = np.linalg.eig(a_mat)[0]
    lam = lam[lam.imag > 0]
    order = np.argsort(np.abs(lam))
    return np.abs(lam[order]) / (2 * math.pi), lam[order].imag / (2 * math.pi)


def test_paper_axle_modes_near_1_and_10_hz():
    """Paper Sec. 4.1: body and wheel vibrate near 1 Hz and 10 Hz. Table 1's axle gives
    0.94 Hz and 8.0 Hz (undamped); 'near' is taken as 0.7-1.4 Hz and 7-13 Hz."""
    natural, damped = _axle_modes_hz(PAPER_AXLE)
    assert len(natural) == 2
    assert 0.7 <= natural[0] <= 1.4, natural
    assert 7.0 <= natural[1] <= 13.0, natural
    assert np.all(damped > 0)


def test_kernel_body_rings_at_the_body_mode():
    """The kernel's body, left on a fixed road after a step input, rings at the axle's damped
    body frequency. The kernel stops the vehicle once the tire is past L, so a long flat top
    (5 m; the cover sits on its lower stop, a fixed road) gives the free ringing to observe."""
    p = design_params(DESIGN)
    p[K.D_L2] = 5.0
    v = 2.0 / 3.6
    out, tr = K.trace_stream(p, True, np.array([0.0]), np.array([v]), axle_row(PAPER_AXLE)[None, :], STEP, 200000)
    t, ys = tr[:, K.TRACE_NAMES.index("time_s")], tr[:, K.TRACE_NAMES.index("body_disp_m")]
    xb = tr[:, K.TRACE_NAMES.index("cover_disp_m")]
    on_top = (t > (DESIGN.ramp_length_m + 0.3) / v) & (t < (DESIGN.ramp_length_m + 5.0) / v)
    assert np.all(np.abs(xb[on_top] - DESIGN.stroke_m) < 1e-9)  # the cover rests on its lower stop
    tt, yy = t[on_top], ys[on_top]
    rest = DESIGN.height_m - DESIGN.stroke_m  # the top of the held cover above the road [m]
    dev = yy - rest
    crossings = tt[1:][np.sign(dev[1:]) != np.sign(dev[:-1])]
    assert len(crossings) >= 3, crossings
    half_periods = np.diff(crossings[:3])
    f_measured = 1.0 / (2.0 * half_periods.mean())
    f_damped = _axle_modes_hz(PAPER_AXLE)[1][0]
    assert f_measured == pytest.approx(f_damped, rel=0.05)
    assert 0.7 <= f_measured <= 1.4


# ------------------------------------------------------------------ property tests
positive = dict(allow_nan=False, allow_infinity=False)


@st.composite
def axle_model(draw) -> dict:
    """A sane axle: 150 kg to 12 t, body mode 0.7-3 Hz, wheel mode 5-20 Hz, damping ratio 0.1-0.8."""
    ms = draw(st.floats(120.0, 12000.0, **positive))
    mu = ms / draw(st.floats(3.0, 20.0, **positive))
    ks = ms * (2 * math.pi * draw(st.floats(0.7, 3.0, **positive))) ** 2
    cs = 2.0 * draw(st.floats(0.1, 0.8, **positive)) * math.sqrt(ks * ms)
    ku = max(mu * (2 * math.pi * draw(st.floats(5.0, 20.0, **positive))) ** 2 - ks, 2.0 * ks)
    return axle(ms, mu, ks, cs, ku)


@st.composite
def bump_stream(draw):
    """A random valid design and a time-ordered stream of 1-3 random axles on it."""
    h = draw(st.floats(0.03, 0.12, **positive))
    p = np.zeros(K.N_DESIGN)
    p[K.D_MB] = draw(st.floats(40.0, 400.0, **positive))
    p[K.D_KB] = draw(st.floats(5e4, 1e6, **positive))
    p[K.D_FP] = draw(st.floats(100.0, 5000.0, **positive))
    p[K.D_X] = draw(st.floats(0.05, 1.0, **positive)) * h
    p[K.D_ME] = draw(st.floats(100.0, 3000.0, **positive))
    p[K.D_CE] = draw(st.floats(50.0, 5000.0, **positive))
    zeta = draw(st.floats(0.0, 0.3, **positive))
    p[K.D_CM] = 2.0 * zeta * math.sqrt(p[K.D_KB] * (p[K.D_MB] + p[K.D_ME]))
    p[K.D_L1] = draw(st.floats(0.05, 0.5, **positive))
    p[K.D_L2] = draw(st.floats(0.0, 0.5, **positive))
    p[K.D_H] = h
    p[K.D_LOAD] = draw(st.floats(0.5, 1.0, **positive))
    p[[K.D_W_SPEED, K.D_W_VOLTAGE, K.D_W_CURRENT, K.D_P_MAX]] = np.inf   # no ratings
    drive = draw(st.sampled_from(DRIVES))
    t, arrivals = 0.0, []
    for _ in range(draw(st.integers(1, 3))):
        arrivals.append((t, draw(st.floats(0.5, 12.0, **positive)), draw(axle_model())))
        t += draw(st.floats(0.3, 3.0, **positive))
    return p, drive, arrivals


def _check_physical(rows, where):
    for i, r in enumerate(rows):
        vals = np.array([r[k] for k in ref.OUTPUTS], dtype=float)
        assert np.all(np.isfinite(vals)), (where, i, r)
        for key in ("energy_j", "energy_load_j", "peak_power_w", "mechanical_loss_j", "impact_loss_j",
                    "stored_start_j", "stored_end_j"):
            assert r[key] >= -1e-9, (where, i, key, r)
        budget = r["tire_work_j"] + r["stored_start_j"]
        assert r["energy_j"] <= budget + 1e-6 * max(1.0, abs(budget)), (where, i, r)
        assert r["energy_load_j"] <= r["energy_j"] * (1 + 1e-12) + 1e-12, (where, i, r)
        # 0.5 % of the energy that flows: the tire work, plus what the axle found stored (a
        # cover held down by an axle after the previous one sees almost no tire work)
        flow = abs(r["tire_work_j"]) + r["stored_start_j"]
        assert abs(ledger_residual(r)) <= 0.005 * max(flow, 1e-3), (where, i, r)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(bump_stream())
def test_kernel_physical_for_any_valid_parameters(case):
    """No NaN, no negative energy, electrical energy <= tire work + stored energy at the start."""
    p, drive, arrivals = case
    (rows,) = kernel_streams([(p, drive, arrivals)])
    _check_physical(rows, (drive, p.tolist(), arrivals))


class _Design:
    """The attributes reference.Harvester reads, from a kernel parameter row."""

    def __init__(self, p):
        self.cover_mass_kg, self.spring_stiffness_n_per_m, self.preload_n = p[K.D_MB], p[K.D_KB], p[K.D_FP]
        self.stroke_m, self.equivalent_mass_kg = p[K.D_X], p[K.D_ME]
        self.electrical_damping_ns_per_m, self.mechanical_damping_ns_per_m = p[K.D_CE], p[K.D_CM]
        self.ramp_length_m, self.top_length_m, self.height_m = p[K.D_L1], p[K.D_L2], p[K.D_H]
        self.load_share = p[K.D_LOAD]
        self.rated_speed_mps, self.voltage_limit_speed_mps = p[K.D_W_SPEED], p[K.D_W_VOLTAGE]
        self.current_limit_speed_mps, self.converter_max_power_w = p[K.D_W_CURRENT], p[K.D_P_MAX]
        self.clamp_damping_ns_per_m = p[K.D_CE_CLAMP]


# no shrinking: a failure reports the example as drawn, and the test stays within its time budget
@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow],
          phases=[Phase.explicit, Phase.reuse, Phase.generate])
@given(bump_stream())
def test_kernel_matches_reference_for_random_parameters(case):
    """Random designs and axles: the reference is physical, and the kernel agrees within 1 %."""
    p, drive, arrivals = case
    (rows,) = kernel_streams([(p, drive, arrivals)])
    refs = ref.reference_stream(_Design(p), drive, arrivals)
    _check_physical(refs, ("reference", drive, p.tolist(), arrivals))
    for i, (k, r) in enumerate(zip(rows, refs)):
        scale = max(abs(r["tire_work_j"]) + r["stored_start_j"], 1.0)
        assert abs(k["energy_j"] - r["energy_j"]) <= 0.01 * r["energy_j"] + 1e-6 * scale, (i, k, r, p.tolist(), drive, arrivals)


# ------------------------------------------------------------------ hard cases found by the property tests
def _light_cover(**kw) -> np.ndarray:
    p = np.zeros(K.N_DESIGN)
    p[[K.D_W_SPEED, K.D_W_VOLTAGE, K.D_W_CURRENT, K.D_P_MAX]] = np.inf   # no ratings
    vals = dict(D_MB=40.0, D_KB=5e4, D_FP=100.0, D_X=0.03125, D_ME=100.0, D_CE=50.0, D_CM=0.0,
                D_L1=0.5, D_L2=0.0, D_H=0.0625, D_LOAD=1.0) | kw
    for key, v in vals.items():
        p[getattr(K, key)] = v
    return p


def _no_ratings(values) -> np.ndarray:
    """A design row from its first 11 values (written before the ratings existed), without ratings."""
    p = np.full(K.N_DESIGN, np.inf)
    p[:len(values)] = values
    return p


HARD_CASES = {
    # the cover reverses inside one kernel step with the clutch engaged (slip then re-engage)
    "clutch-reversal": (_light_cover(D_FP=2442.0, D_X=0.09375, D_L1=0.0625, D_H=0.09375), "mmr",
                        [(0.0, 1.0, axle(120.0, 30.0, 18949.64, 1507.96, 37899.28))]),
    # tire and light cover alternate contact every few ms while the clutch slips and re-engages
    "contact-chatter": (_light_cover(), "mmr", [(0.0, 0.5, axle(174.0, 58.0, 6869.244663158193, 1093.274243449248, 50374.460863160086))]),
    # a 9 t axle pushes the cover down as fast as its ramp rises: reference's FLUSH sliding mode
    "flush-sliding": (_no_ratings([199.730472, 85843.0177, 3600.0, 0.0365311883, 1657.16507, 3600.0, 4524.61845,
                                   0.27846096, 0.401782929, 0.0732159563, 0.836367389]), "mmr",
                      [(0.0, 0.5, axle(806.0, 134.3, 129592.6, 8919.35, 552523.0)),
                       (1 / 3, 1.8202, axle(7992.8, 1124.3, 1158772.8, 106090.9, 2317545.6)),
                       (2.0133, 1.2190, axle(2717.7, 905.9, 199634.0, 8190.7, 694441.5))]),
    # a fast light axle on a light preloaded cover: tiny energy flows (29 mJ of tire work), where
    # the RK4 error of the energy terms is largest relative to the work (ledger 0.50 %, as h^4)
    "light-fast-axle": (_light_cover(D_FP=3795.0, D_ME=102.0, D_L1=0.0625, D_L2=0.5), "mmr",
                        [(0.0, 5.0, axle(120.0, 13.33, 4737.0, 754.0, 113698.0))]),
    # stroke = height: the bottomed cover is flush with the road on its top (grazing contact)
    "stroke-equals-height": (_no_ratings([130.935686, 65484.8149, 4390.16703, 0.0418445691, 2917.39475, 2471.79179,
                                          2739.78441, 0.266118661, 0.286638205, 0.0418445691, 0.695357993]), "rigid",
                             [(0.0, 6.567084351563259, axle(9680.353535681064, 985.0250240438376, 462419.69772171654,
                                                             84156.7070965735, 2449778.8629185855))]),
}


@pytest.mark.parametrize("name", list(HARD_CASES))
def test_kernel_matches_reference_on_hard_cases(name):
    """Cases where the fixed-step kernel and the event-exact reference once disagreed; the kernel
    converges to the reference as its step shrinks (checked by hand: step_per_omega 0.01)."""
    p, drive, arrivals = HARD_CASES[name]
    (rows,) = kernel_streams([(p, drive, arrivals)])
    refs = ref.reference_stream(_Design(p), drive, arrivals)
    for i, (k, r) in enumerate(zip(rows, refs)):
        assert abs(ledger_residual(r)) < 1e-6 * (abs(r["tire_work_j"]) + r["stored_start_j"] + 1.0)
        assert k["energy_j"] == pytest.approx(r["energy_j"], rel=0.01), (name, i, k["energy_j"], r["energy_j"])
        # the kernel's own ledger: within 1 % of the work here (0.5 % on the grid of ordinary cases)
        assert abs(ledger_residual(k)) <= 0.01 * (abs(k["tire_work_j"]) + k["stored_start_j"]) + 1e-9, (name, i)


@pytest.mark.parametrize("name", [
    pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=(
        "a 40 kg cover chattering on a 58 kg wheel at 0.5 m/s: hundreds of micro-impacts whose "
        "summed loss (and so the tire work) moves by ~2 % with the kernel step until step 0.05; "
        "the electrical energy agrees within 0.2 %"))) if n == "contact-chatter" else n
    for n in HARD_CASES])
def test_kernel_tire_work_matches_reference_on_hard_cases(name):
    p, drive, arrivals = HARD_CASES[name]
    (rows,) = kernel_streams([(p, drive, arrivals)])
    refs = ref.reference_stream(_Design(p), drive, arrivals)
    for i, (k, r) in enumerate(zip(rows, refs)):
        assert k["tire_work_j"] == pytest.approx(r["tire_work_j"], rel=0.01), (name, i)


def test_kernel_finite_with_heavy_suspension_damping():
    """A valid (if extreme, damping ratio ~12) axle: the explicit kernel must stay finite.
    The reference gives 0.7715 J here."""
    p = _light_cover(D_L2=0.0, D_X=0.0625, D_CE=20.0)
    arrivals = [(0.0, 1.0, axle(50.0, 10.0, 10000.0, 17000.0, 100000.0))]
    (rows,) = kernel_streams([(p, "mmr", arrivals)])
    (r,) = ref.reference_stream(_Design(p), "mmr", arrivals)
    assert all(np.isfinite(rows[0][k]) for k in ref.OUTPUTS)
    assert rows[0]["energy_j"] == pytest.approx(r["energy_j"], rel=0.01)

"""The vectorized storage model (sbeh_yield/budgets/storage.py) against a slow, obviously correct
reference: the hour-by-hour loop with if/else, bisection for the steady state and the smallest
battery. The simulation must agree to the bit (batched or alone), the closed-form steady state
with the bisection, and nothing in the sizing may import numba."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from sbeh_yield.budgets import storage
from sbeh_yield.budgets.sizing import Battery, minimum_capacities_wh, minimum_capacity_wh, run_storage


# --- the reference -------------------------------------------------------------------------------

def ref_step(e, h, l, usable, ce, de, r):
    x = e * r + ce * h - l / de
    if x > usable:
        return usable, 0.0, (x - usable) / ce
    if x < 0.0:
        return 0.0, -x * de, 0.0
    return x, 0.0, 0.0


def ref_simulate(h, l, usable, ce, de, r, e0):
    out, e = [], e0
    for hk, lk in zip(h, l):
        e, s, p = ref_step(e, hk, lk, usable, ce, de, r)
        out.append((e, s, p))
    return tuple(np.array(c) for c in zip(*out))


def ref_period_end(h, l, usable, ce, de, r, e0):
    return ref_simulate(h, l, usable, ce, de, r, e0)[0][-1]


def ref_steady(h, l, usable, ce, de, r):
    """Largest E with F(E) >= E, by bisection (F(E) - E is non-increasing)."""
    lo, hi = 0.0, usable
    while hi - lo > 1e-13 * max(usable, 1e-300):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ref_period_end(h, l, usable, ce, de, r, mid) >= mid else (lo, mid)
    return lo


def ref_minimum_capacity(h, l, b: Battery, rel_tol):
    ce, de, r, dod = b.charge_efficiency, b.discharge_efficiency, b.hourly_retention, b.depth_of_discharge

    def lol(cap):
        u = cap * dod
        return int(np.count_nonzero(ref_simulate(h, l, u, ce, de, r, ref_steady(h, l, u, ce, de, r))[1] > 0))

    if not (l.sum() == 0 or ce * de * h.sum() > l.sum()):
        return math.inf
    if lol(0.0) == 0:
        return 0.0
    hi = max(l.sum() / (dod * de), 1e-9)
    while lol(hi) > 0:
        hi *= 2.0
    lo = 0.0
    while hi - lo > rel_tol * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if lol(mid) == 0 else (mid, hi)
    return hi


def series(rng, batch, n, sparse=0.4):
    harvest = rng.exponential(3.0, (batch, n)) * (rng.random((batch, n)) < sparse)
    load = rng.uniform(0.2, 1.2, (batch, n))
    return harvest, load


# --- the tests -----------------------------------------------------------------------------------

def test_the_simulation_is_the_reference_loop_to_the_bit_batched_or_alone():
    rng = np.random.default_rng(11)
    harvest, load = series(rng, 6, 60)
    usable = rng.uniform(0.0, 20.0, 6)
    usable[0] = 0.0  # no battery at all: everything spills or falls short
    initial = usable * rng.random(6)
    ce, de, r = 0.93, 0.88, 0.9995
    batch = storage.simulate_storage(harvest, load, usable, ce, de, r, initial)
    for i in range(6):
        ref = ref_simulate(harvest[i], load[i], usable[i], ce, de, r, initial[i])
        alone = storage.simulate_storage(harvest[i], load[i], usable[i], ce, de, r, initial[i])
        for got, one, want in zip(batch, alone, ref):
            assert one.shape == (60,)
            assert np.array_equal(got[i], want) and np.array_equal(one, want)
    # one step alone (scalars) is the reference step
    assert storage.storage_step(8.0, 1.0, 4.0, 8.0, 0.9, 0.8, 0.99) == ref_step(8.0, 1.0, 4.0, 8.0, 0.9, 0.8, 0.99)


def test_the_period_map_is_the_composition_of_the_hours():
    rng = np.random.default_rng(5)
    harvest, load = series(rng, 4, 48)
    usable, ce, de, r = np.array([5.0, 12.0, 30.0, 0.5]), 0.9, 0.9, 0.9999
    a, b, lo, hi = storage.period_map(ce * harvest, load / de, usable, r)
    assert a == pytest.approx(r ** 48, rel=1e-13)
    for i in range(4):
        assert 0.0 <= lo[i] <= hi[i] <= usable[i]
        for e0 in np.linspace(0.0, usable[i], 21):
            want = ref_period_end(harvest[i], load[i], usable[i], ce, de, r, e0)
            assert min(max(a * e0 + b[i], lo[i]), hi[i]) == pytest.approx(want, abs=1e-12 * usable[i])


@pytest.mark.parametrize("retention", [1.0, 0.99995, 0.995])
def test_the_steady_start_is_the_reference_bisection_and_a_fixed_point(retention):
    rng = np.random.default_rng(int(retention * 1e5))
    harvest, load = series(rng, 8, 72)
    load *= rng.uniform(0.3, 2.0, (8, 1))  # some series drain, some fill
    usable, ce, de = rng.uniform(1.0, 40.0, 8), 0.92, 0.9
    e0 = storage.steady_start_wh(harvest, load, usable, ce, de, retention)
    for i in range(8):
        want = ref_steady(harvest[i], load[i], usable[i], ce, de, retention)
        assert e0[i] == pytest.approx(want, abs=1e-10 * usable[i])
        end = ref_period_end(harvest[i], load[i], usable[i], ce, de, retention, e0[i])
        assert end == pytest.approx(e0[i], abs=1e-10 * usable[i])


def test_the_steady_start_of_the_limiting_cases():
    ce = de = 1.0
    h = np.array([2.0, 0.0, 1.0, 0.0])
    # every hour's harvest equals its load, no self-discharge: every E is a fixed point; the largest
    assert storage.steady_start_wh(h, h, 10.0, ce, de, 1.0) == 10.0
    # more load than harvest over the period: the steady state starts (and ends) empty
    assert storage.steady_start_wh(h, h + 0.1, 10.0, ce, de, 1.0) == 0.0
    # more harvest: full
    assert storage.steady_start_wh(h + 0.1, h, 10.0, ce, de, 1.0) == 10.0
    # self-discharge with nothing in or out: empty
    assert storage.steady_start_wh(np.zeros(4), np.zeros(4), 10.0, ce, de, 0.999) == 0.0
    # a surplus in the last hour only, with self-discharge: the fixed point lies inside [0, U]
    e = storage.steady_start_wh(np.array([0.0, 0.0, 3.0]), np.array([1.0, 1.0, 0.0]), 10.0, ce, de, 0.9)
    assert 0.0 < e < 10.0 and e == pytest.approx(ref_steady(np.array([0.0, 0.0, 3.0]), np.array([1.0, 1.0, 0.0]),
                                                            10.0, ce, de, 0.9), abs=1e-11)


def test_the_batched_smallest_batteries_are_each_series_alone_and_the_reference():
    rng = np.random.default_rng(3)
    harvest, load = series(rng, 7, 24, sparse=0.3)
    load *= np.array([0.05, 0.2, 0.5, 0.8, 1.0, 3.0, 0.0])[:, None]  # from tiny to impossible, and none
    b = Battery("t", 50.0, 0.95, 0.9, 0.8, 0.03)
    batch = minimum_capacities_wh(harvest, load, b, rel_tol=1e-4)
    assert math.isinf(batch[5]) and batch[6] == 0.0
    for i in range(7):
        assert minimum_capacity_wh(harvest[i], load[i], b, rel_tol=1e-4) == batch[i]
        want = ref_minimum_capacity(harvest[i], load[i], b, 1e-4)
        assert batch[i] == pytest.approx(want, rel=2e-4) or batch[i] == want
        if 0 < batch[i] < math.inf:
            assert run_storage(harvest[i], load[i], b.with_capacity(batch[i])).loss_of_load_hours == 0


def test_sizing_never_imports_numba():
    code = """
import json, sys
import numpy as np, pandas as pd
from sbeh_yield.budgets.sizing import load_devices, size_devices
from sbeh_yield.budgets.losses import storage_ledger
devices, battery = load_devices()
hourly = pd.DataFrame(dict(seed=1, bump_id="b", day=0, hour=np.arange(24), duration_s=3600.0,
                           energy_delivered_wh=np.where(np.arange(24) % 8 == 0, 40.0, 0.0)))
sizing, soc = size_devices(hourly, devices, battery)
ledger = storage_ledger(hourly["energy_delivered_wh"].to_numpy(), np.full(24, 1.0), battery)
print(json.dumps({"numba": "numba" in sys.modules, "rows": len(sizing), "soc": len(soc)}))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]
    got = json.loads(out.stdout.strip().splitlines()[-1])
    assert not got["numba"], "the sizing imported numba"
    assert got["rows"] > 0 and got["soc"] > 0

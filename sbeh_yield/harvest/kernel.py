"""Numba kernel: axles rolling over speed-bump energy harvesters (MMR or rigid drive).

Arrays only. The model is ``docs/physics.md``: a two-mass axle with one-sided tire contact on
a trapezoid cover, the cover on preloaded springs between two hard stops (inelastic impacts),
a rack-pinion generator that is either rigidly geared to the cover or driven through a
mechanical motion rectifier (two one-way clutches) so that it coasts when the cover stops, and
the rated chain behind the generator (a DC bus held at its limit by a brake chopper, a converter
drawing up to its rated current and power).

Numerics
--------
The system is piecewise linear: between *events* (tire contact gained or lost, the tire
moving between the road and the cover, the cover hitting or leaving a stop, a clutch engaging
or slipping, the bus clamp engaging or releasing) every force is linear in the state and the
profile input is linear in time. So:

* classical RK4 with a fixed step set from the axle's stiffest mode (``h = step_per_omega /
  omega_max``), steps aligned with the profile's corners (known times at constant speed), so
  the input is smooth inside every step;
* events located on the cubic Hermite interpolant of each step (free: it uses the first
  stage of the next step), then the step is redone exactly to the event, so the discrete mode
  (contact, stop, clutch, clamp) is frozen inside every step and the ledger closes; an event
  function that dips below zero and back inside a step (grazing) is found at the minimum of its
  own cubic along the step, and a redo that ends after another event has fired is redone to that
  one (nearly simultaneous events in the right order);
* the right-hand side and the event functions are written on scalars, not on the scratch
  arrays: numba keeps the stages in registers (benchmarks/README.md has the figures);
* what every step runs (the RK4 stages and the rates at the step's end, the event functions, the
  step's peak speed) is inlined at numba's IR level (``inline="always"``) at one site each: the
  RK4 stages are one loop around one right-hand side (numba compiles it once, LLVM unrolls it),
  a new mode's rates and events are a step of zero length (:func:`_mode_start`); the root
  finders' interpolant and the end slopes of the grazing check (:func:`_first_event`) evaluate
  the event functions through one compiled copy (:func:`_events_of`, a call: a second inlined
  copy lengthens the first compile, benchmarks/README.md);
  what only an event runs (:func:`_settle`, :func:`_switch`, :func:`_redo_to_event`, the root
  finders, the stop and clutch impacts, the rated chain's pieces) is a call;
* energy terms (electrical, mechanical, tire work) integrated as extra RK4 states, impact
  losses booked exactly at each impact;
* once the tire has left, the cover rests on the upper stop and the bus is below its clamp, the
  coasting generator decays in closed form until the next axle arrives (paper eq. 10).

The enveloping tire (``A_PATCH`` > 0, docs/physics.md) is one smooth contact mode ``PATCH``:
its force on the wheel and on the cover is a closed-form integral over the contact patch,
continuous in the state, so it needs no contact events; the corners passed by both ends of
the patch are step ends, and the step follows the stiffest rate of the cover's mode
(:func:`_patch_steps`). Its code is a compile-time switch (``patch``: None or True, see
:func:`simulate_streams`): the point follower's loop has none of it.

The rated chain (docs/physics.md, Rated chain): below the clamp the bus energy is the load's
share of the electrical energy (the RK4 state); the converter's share of a step is computed only
for steps that reach a kink of its law or run with the bus clamped (:func:`_step_chain`: exact on
one piece of the law, Gauss-Legendre on the step's interpolant split at the kinks otherwise).

Streams of axles (one per bump) are independent and run in parallel (``prange``); the cover
and generator state carries from axle to axle within a stream.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange


GRAVITY_MPS2 = 9.80665

from sbeh_yield.harvest.layout import (  # noqa: E402,F401 (the kernel's own names too)
    A_CS, A_KS, A_KU, A_MS, A_MU, A_PATCH, D_CE, D_CE_CLAMP, D_CM, D_FP, D_H, D_KB, D_L1, D_L2, D_LOAD, D_MB,
    D_ME, D_P_MAX, D_W_CURRENT, D_W_CUTIN, D_W_SPEED, D_W_VOLTAGE, D_X, N_AXLE, N_DESIGN, N_OUT,
    O_ACTIVE_END_GEN_SPEED, O_ACTIVE_TIME, O_BODY_ACCEL, O_BOTTOMED, O_BUS_ENERGY, O_CLIPPED, O_CLIPPED_CUTIN,
    O_CLIPPED_POWER, O_END_GEN_SPEED,
    O_ENERGY, O_ENERGY_LOAD, O_IMPACT_LOSS, O_MECH_LOSS, O_PEAK_GEN_SPEED, O_PEAK_POWER, O_STORED_END,
    O_STORED_START, O_TIRE_WORK, OUTPUT_NAMES, OUTPUT_UNITS)

# state vector: vehicle, cover, generator, and the integrated energy terms (electrical,
# mechanical, tire work); the rated chain's energies are summed per step (_step_chain)
S_YS, S_VS, S_YU, S_VU, S_XB, S_VB, S_W, S_EE, S_EM, S_WT = range(10)
N_STATE = 10
EPS_X_M = 1e-12  # a cover surface within this of the road still carries the tire [m]
ZENO_V_MPS = 1e-4  # tire-cover relative speed below which alternating contact becomes FLUSH
CLAMP_SLACK = 1e-9  # relative speed band around the clamp's speed inside which the clamp keeps its state

# discrete modes
AIR, ROAD, COVER, FLUSH, PATCH = 0, 1, 2, 3, 4   # PATCH: the enveloping tire (one smooth mode)
FREE, HELD_TOP, HELD_BOTTOM = 0, 1, 2
# events: each fires when its function (:func:`_events_x`) goes from > 0 to <= 0 within a step
EV_CONTACT = 0      # the tire lifts off (its surface) or lands
EV_SURFACE = 1      # the tire moves between the road and the cover (FLUSH: the cover gives way to the road)
EV_TOP = 2          # the cover reaches the upper stop, or the tire releases it from there
EV_BOTTOM = 3       # the cover reaches the lower stop, or the springs release it from there
EV_CLUTCH = 4       # the MMR clutch slips, or the cover catches up with the coasting generator
EV_FLUSH_COVER = 5  # FLUSH: the tire can no longer hold the cover level with the road
EV_CLAMP = 6        # the generator speed crosses the bus clamp's speed (the clamp engages or releases)
N_EVENTS = 7
# carried state between axles
C_XB, C_VB, C_W, C_COVER, C_CLUTCH, C_SIGN = range(6)
N_CARRY = 6
# trace columns
(T_TIME, T_XB, T_VB, T_W, T_YS, T_YU, T_SURFACE, T_POWER, T_TIRE_FORCE, T_CONTACT,
 T_COVER, T_CLUTCH) = range(12)
N_TRACE = 12
TRACE_NAMES = ("time_s", "cover_disp_m", "cover_vel_mps", "generator_speed_mps", "body_disp_m",
               "wheel_disp_m", "surface_height_m", "power_w", "cover_force_n", "contact", "cover_mode",
               "clutch_engaged")
N_SCRATCH = 9       # rows of N_STATE floats of scratch space per stream (see _simulate_axle)

MAX_ACTIVE_S = 20.0  # guard: no crossing keeps the cover busy this long

# rated chain: the converter law is at most N_PIECES pieces over the generator speed; piece j
# ends at P_END + j [m/s] and has kind P_KIND + j (TAKES_ALL: the converter takes the whole bus
# power; CURRENT_CAP / POWER_CAP: it takes ``P_LIN + j`` x speed + ``P_CON + j`` [W], its rating;
# CUT_IN: the bus voltage is below the converter's start-up voltage, it takes nothing)
TAKES_ALL, CURRENT_CAP, POWER_CAP, CUT_IN = 0, 1, 2, 3
N_PIECES = 7

# per-axle constants, precomputed once so the right-hand side has no divisions
(P_KU, P_KS, P_CS, P_IMS, P_IMU, P_GU, P_D0, P_W0, P_FP, P_KB, P_IMB, P_IMBE, P_CB, P_CBME,
 P_CE, P_CM, P_HL1, P_H, P_L, P_X, P_V, P_MB, P_ME, P_A, P_KP, P_L1, P_IHL1, P_SHARE, P_WB, P_DC, P_DCME,
 P_BUS_LIN, P_BUS_CON, P_FIRST_KINK, P_RATED, P_CLAMPED, P_DCL, P_DCLME, P_WBL, P_END, P_KIND, P_LIN, P_CON) = (
    tuple(range(39)) + (39, 39 + N_PIECES, 39 + 2 * N_PIECES, 39 + 3 * N_PIECES))
N_CONST = 39 + 4 * N_PIECES
# P_CLAMPED (1 while the bus is clamped) and P_DCL, P_DCLME, P_WBL (P_DC, P_DCME, P_WB while clamped,
# else 0) carry the clamp's state into the right-hand side without a branch (_set_clamp)
N_BREAKS = 8  # profile corners seen by the tire: 3 (point follower) or up to 8 (both patch ends)

# Gauss-Legendre nodes and weights on [0, 1], 4 points (exact for polynomials of degree 7)
_GL_X = (0.0694318442029737, 0.3300094782075719, 0.6699905217924281, 0.9305681557970263)
_GL_W = (0.1739274225687269, 0.3260725774312731, 0.3260725774312731, 0.1739274225687269)


# ---------------------------------------------------------------------------- constants
@njit(cache=True)
def _constants(dp, ap, V, c):
    """Fill the constant vector ``c`` (``P_*``) for one axle on one design at speed V [m/s]."""
    ms = ap[A_MS]
    mu = ap[A_MU]
    c[P_KU] = ap[A_KU]
    c[P_KS] = ap[A_KS]
    c[P_CS] = ap[A_CS]
    c[P_IMS] = 1.0 / ms
    c[P_IMU] = 1.0 / mu
    c[P_W0] = (ms + mu) * GRAVITY_MPS2
    c[P_GU] = c[P_W0] / mu
    c[P_D0] = c[P_W0] / ap[A_KU]
    c[P_FP] = dp[D_FP]
    c[P_KB] = dp[D_KB]
    c[P_IMB] = 1.0 / dp[D_MB]
    c[P_IMBE] = 1.0 / (dp[D_MB] + dp[D_ME])
    c[P_CB] = dp[D_CE] + dp[D_CM]
    c[P_CBME] = c[P_CB] / dp[D_ME]
    c[P_CE] = dp[D_CE]
    c[P_CM] = dp[D_CM]
    c[P_HL1] = dp[D_H] / dp[D_L1]
    c[P_H] = dp[D_H]
    c[P_L] = 2.0 * dp[D_L1] + dp[D_L2]
    c[P_X] = dp[D_X]
    c[P_V] = V
    c[P_MB] = dp[D_MB]
    c[P_ME] = dp[D_ME]
    c[P_IHL1] = dp[D_L1] / dp[D_H]
    c[P_A] = 0.5 * ap[A_PATCH]
    c[P_KP] = ap[A_KU] / ap[A_PATCH] if ap[A_PATCH] > 0.0 else 0.0
    c[P_L1] = dp[D_L1]
    _chain_constants(dp, c)


@njit(cache=True)
def _chain_constants(dp, c):
    """The rated chain (docs/physics.md, Rated chain) as constants of the generator speed ``g`` [m/s].

    Below the clamp's speed ``P_WB = min(D_W_SPEED, D_W_VOLTAGE)`` the generator works on its load
    line (electrical damping ``C_e``) and the bus takes the share ``s = D_LOAD`` of its power; above
    it the brake chopper holds the bus voltage and the damping is ``D_CE_CLAMP`` (the extra current
    flows through the winding alone): the generator force gains ``P_DC (g - P_WB)`` and the bus
    power is ``P_BUS_LIN g + P_BUS_CON``. The converter takes the bus power up to its input current
    (``D_W_CURRENT`` on the load line) and power (``D_P_MAX``) limits (:func:`_law_pieces`).
    """
    s = dp[D_LOAD]
    ce = dp[D_CE]
    wb = min(dp[D_W_SPEED], dp[D_W_VOLTAGE])
    c[P_SHARE] = s
    c[P_WB] = wb
    if wb < np.inf:
        dc = dp[D_CE_CLAMP] - ce
        c[P_DC] = dc
        c[P_DCME] = dc / dp[D_ME]
        ci = dp[D_CE_CLAMP]
        c[P_BUS_LIN] = s * ci * wb
        c[P_BUS_CON] = -s * s * ci * wb * wb
    else:
        c[P_DC] = 0.0
        c[P_DCME] = 0.0
        c[P_BUS_LIN] = 0.0
        c[P_BUS_CON] = 0.0
    _set_clamp(c, False)
    rated = wb < np.inf or dp[D_W_CURRENT] < np.inf or dp[D_P_MAX] < np.inf or dp[D_W_CUTIN] > 0.0
    c[P_RATED] = 1.0 if rated else 0.0
    _law_pieces(s * ce, dp[D_W_CUTIN], dp[D_W_CURRENT], dp[D_P_MAX], wb, c[P_BUS_LIN], c[P_BUS_CON], c)
    first = wb
    for j in range(N_PIECES):
        if c[P_KIND + j] != TAKES_ALL:
            first = min(first, c[P_END + j - 1] if j > 0 else 0.0)
            break
    c[P_FIRST_KINK] = first


@njit(cache=True)
def _law_pieces(k, wc, wi, pmax, wb, bus_lin, bus_con, c):
    """The converter law as pieces over the generator speed (``P_END``, ``P_KIND``, ``P_LIN``, ``P_CON``).

    Below the clamp (``g <= wb``) the bus power is ``k g^2`` (``k = s C_e``); the converter takes
    nothing below its start-up voltage (``g < wc``), then the bus power up to its current limit
    (``k wi g``: the current held at its limit, the voltage on the load line) and its power
    ``pmax``. Above the clamp the bus power is ``bus_lin g + bus_con`` at the held voltage and the
    converter takes it up to the smaller of ``k wi wb`` (its current at that voltage) and ``pmax``.
    Every piece is cut at ``wb``; the last piece ends at infinity.
    """
    n = 0
    for j in range(N_PIECES):
        c[P_END + j] = np.inf
        c[P_KIND + j] = TAKES_ALL
        c[P_LIN + j] = 0.0
        c[P_CON + j] = 0.0
    if wc > 0.0:
        c[P_END] = min(wc, wb)
        c[P_KIND] = CUT_IN
        n = 1
    # below the clamp: (end, kind, linear, constant)
    wp1 = math.sqrt(pmax / k) if (k > 0.0 and pmax < np.inf) else np.inf       # k g^2 = pmax
    if wi < wp1:
        wp2 = pmax / (k * wi) if pmax < np.inf else np.inf                      # k wi g = pmax
        ends = (wi, wp2, np.inf)
        kinds = (TAKES_ALL, CURRENT_CAP, POWER_CAP)
        lins = (0.0, k * wi, 0.0)
        cons = (0.0, 0.0, pmax)
    else:
        ends = (wp1, np.inf, np.inf)
        kinds = (TAKES_ALL, POWER_CAP, POWER_CAP)
        lins = (0.0, 0.0, 0.0)
        cons = (0.0, pmax, pmax)
    lo = c[P_END] if n == 1 else 0.0
    for j in range(3):
        if lo >= wb:
            break
        end = min(ends[j], wb)
        if end > lo:
            c[P_END + n] = end
            c[P_KIND + n] = kinds[j]
            c[P_LIN + n] = lins[j]
            c[P_CON + n] = cons[j]
            n += 1
            lo = end
    if wb == np.inf:
        c[P_END + n - 1] = np.inf
        return
    # above the clamp: the converter takes the bus power until its rating at the held voltage
    cap = min(k * wi * wb, pmax)
    kind = CURRENT_CAP if k * wi * wb < pmax else POWER_CAP
    gx = (cap - bus_con) / bus_lin if bus_lin > 0.0 else wb
    if gx > wb:
        c[P_END + n] = gx
        c[P_KIND + n] = TAKES_ALL
        n += 1
    c[P_END + n] = np.inf
    c[P_KIND + n] = kind
    c[P_CON + n] = cap


# ---------------------------------------------------------------------------- forces and rates
@njit(cache=True)
def _patch_forces(t, xb, yu, c):
    """Enveloping tire: (total tire force, force on the cover) [N].

    A contact patch of length ``2a`` centred under the wheel, a uniform bed of radial springs
    (``K_u / 2a`` per metre), each pressed onto the higher of the road and the cover surface
    under it (docs/physics.md, Enveloping tire). Everything is linear between the profile's
    corners, so the integral over the patch is exact in closed form.
    """
    xi = c[P_V] * t
    a = c[P_A]
    lo = xi - a
    hi = xi + a
    delta = c[P_D0] - yu                       # spring compression over the road level
    slope = c[P_HL1]
    l1 = c[P_L1]
    L = c[P_L]
    h = c[P_H]
    # cover springs carry load where the cover is above the road AND compressed: p(u) > xb + theta
    theta = max(0.0, -delta)
    level = xb + theta
    f_tc = 0.0
    if level < h:
        u1 = level * c[P_IHL1]
        p0 = max(lo, u1)
        p1 = min(hi, l1)
        if p1 > p0:   # rising ramp: compression delta + slope u - xb
            f_tc += (p1 - p0) * (delta - xb + slope * 0.5 * (p0 + p1))
        p0 = max(lo, l1)
        p1 = min(hi, L - l1)
        if p1 > p0:   # flat top
            f_tc += (p1 - p0) * (delta + h - xb)
        p0 = max(lo, L - l1)
        p1 = min(hi, L - u1)
        if p1 > p0:   # falling ramp: compression delta + slope (L - u) - xb
            f_tc += (p1 - p0) * (delta - xb + slope * (L - 0.5 * (p0 + p1)))
        f_tc *= c[P_KP]
    f_road = 0.0
    if delta > 0.0:
        ua = xb * c[P_IHL1]                    # the cover is above the road on (ua, L - ua)
        inside = max(0.0, min(hi, L - ua) - max(lo, ua))
        f_road = c[P_KP] * delta * (2.0 * a - inside)
    return f_road + f_tc, f_tc


@njit(cache=True, inline="always")
def _profile(t, c):
    """Cover profile height [m] under a tire ``t`` seconds after it reached the leading edge."""
    xi = c[P_V] * t
    return max(0.0, min(c[P_H], c[P_HL1] * xi, c[P_HL1] * (c[P_L] - xi)))


@njit(cache=True)
def _set_clamp(c, clamped):
    """Put the clamp's state into the constants the right-hand side reads (``P_CLAMPED`` and the
    clamp terms ``P_DCL``, ``P_DCLME``, ``P_WBL``: their values while clamped, else 0)."""
    c[P_CLAMPED] = 1.0 if clamped else 0.0
    c[P_DCL] = c[P_DC] if clamped else 0.0
    c[P_DCLME] = c[P_DCME] if clamped else 0.0
    c[P_WBL] = c[P_WB] if clamped else 0.0


@njit(cache=True, inline="always")
def _gen_force(g, c):
    """Generator-side damping force [N] at generator speed ``g`` >= 0 [m/s]: mechanical and
    electrical, with the clamp's extra current while the bus is clamped (:func:`_set_clamp`)."""
    return c[P_CB] * g + c[P_DCL] * (g - c[P_WBL])


@njit(cache=True, inline="always")
def _gen_power(g, c):
    """Electrical power [W] of the generator at speed ``g`` [m/s] (EMF x current)."""
    return c[P_CE] * (g * g) + c[P_DCL] * (g - c[P_WBL]) * g


@njit(cache=True, inline="always")
def _signed_gen_force(vb, c):
    """The generator force [N] on a cover moving at ``vb`` [m/s] with the generator locked to it."""
    return c[P_CB] * vb + c[P_DCL] * (vb - math.copysign(c[P_WBL], vb))


@njit(cache=True, inline="always")
def _clutch_force(sgn, f_net, w, c):
    """The engaged clutch's force times (M_b + M_e) [N kg]: >= 0 while it drives the generator
    (``sgn`` the locked side, ``f_net`` the net force on the cover [N], ``w`` the generator speed [m/s])."""
    return c[P_ME] * sgn * f_net + c[P_MB] * c[P_CB] * w + c[P_MB] * c[P_DCL] * (w - c[P_WBL])


@njit(cache=True, inline="always")
def _rates(ys, vs, yu, vu, xb, vb, w, t, c, mmr, contact, cover, engaged, sgn, veh, patch):
    """Right-hand side of the frozen-mode ODE (docs/physics.md) as a tuple in ``S_*`` order, and the
    tire force on the cover [N] as its last entry (for the event functions at this state).

    Scalars in, a tuple out: numba keeps them in registers (arrays that may alias cost a
    store and reload per term).
    """
    f_tc = 0.0
    dys = 0.0
    dvs = 0.0
    dyu = 0.0
    dvu = 0.0
    if veh:
        if patch is not None and contact == PATCH:
            f_t, f_tc = _patch_forces(t, xb, yu, c)
        elif contact == COVER:
            f_t = c[P_KU] * (c[P_D0] + _profile(t, c) - xb - yu)
            f_tc = f_t
        elif contact == FLUSH:
            f_t = c[P_KU] * (c[P_D0] - yu)
            f_tc = _flush_force_x(xb, vb, c, mmr, engaged)
        elif contact == ROAD:
            f_t = c[P_KU] * (c[P_D0] - yu)
        else:
            f_t = 0.0
        fs = c[P_KS] * (ys - yu) + c[P_CS] * (vs - vu)
        dys = vs
        dvs = -fs * c[P_IMS]
        dyu = vu
        dvu = (fs + f_t) * c[P_IMU] - c[P_GU]
    coasting_dw = -c[P_CBME] * w - c[P_DCLME] * (w - c[P_WBL]) if mmr else 0.0
    if cover != FREE:
        dxb = 0.0
        dvb = 0.0
        dw = coasting_dw
    elif veh and contact == FLUSH:
        dxb = vb       # moves with the (piecewise linear) profile
        dvb = 0.0
        dw = coasting_dw if (mmr and not engaged) else 0.0
    else:
        f_net = f_tc - c[P_FP] - c[P_KB] * xb
        dxb = vb
        if mmr and not engaged:
            dvb = f_net * c[P_IMB]
            dw = coasting_dw
        else:
            dvb = (f_net - _signed_gen_force(vb, c)) * c[P_IMBE]
            dw = sgn * dvb if mmr else 0.0
    g = w if mmr else abs(vb)
    g2 = g * g if mmr else vb * vb
    p_e = c[P_CE] * g2 + c[P_DCL] * (g - c[P_WBL]) * g
    return (dys, dvs, dyu, dvu, dxb, dvb, dw, p_e, c[P_CM] * g2, f_tc * vb, f_tc)


@njit(cache=True, inline="always")
def _deriv(s, t, c, mmr, contact, cover, engaged, sgn, veh, patch, f):
    """Right-hand side of the frozen-mode ODE at state ``s`` into ``f``; returns the tire force on
    the cover there [N] (computed on the way)."""
    r = _rates(s[S_YS], s[S_VS], s[S_YU], s[S_VU], s[S_XB], s[S_VB], s[S_W], t, c, mmr, contact, cover, engaged,
               sgn, veh, patch)
    for i in range(N_STATE):
        f[i] = r[i]
    return r[N_STATE]


@njit(cache=True, inline="always")
def _flush_force_x(xb, vb, c, mmr, engaged):
    """Force [N] the tire puts on a FLUSH cover to keep it level with the road (the road takes the rest)."""
    damping = _signed_gen_force(vb, c) if (engaged or not mmr) else 0.0
    return c[P_FP] + c[P_KB] * xb + damping


@njit(cache=True, inline="always")
def _cover_force_x(yu, xb, vb, t, c, contact, veh, patch, mmr, engaged):
    """Tire force on the cover [N] in the given contact mode (unclamped, for events)."""
    if not veh:
        return 0.0
    if patch is not None and contact == PATCH:
        return _patch_forces(t, xb, yu, c)[1]
    if contact == FLUSH:
        return _flush_force_x(xb, vb, c, mmr, engaged)
    if contact != COVER:
        return 0.0
    return c[P_KU] * (c[P_D0] + _profile(t, c) - xb - yu)


@njit(cache=True, inline="always")
def _cover_force(s, t, c, contact, veh, patch, mmr, engaged):
    """:func:`_cover_force_x` at state ``s``."""
    return _cover_force_x(s[S_YU], s[S_XB], s[S_VB], t, c, contact, veh, patch, mmr, engaged)


@njit(cache=True, inline="always")
def _profile_rate(t, c):
    """Rate of rise of the profile under the tire [m/s] on the piece the tire is on at time t."""
    xi = c[P_V] * t
    top_start = c[P_H] / c[P_HL1]
    if xi < top_start:
        return c[P_HL1] * c[P_V]
    if xi < c[P_L] - top_start:
        return 0.0
    return -c[P_HL1] * c[P_V]


# ---------------------------------------------------------------------------- events
@njit(cache=True, inline="always")
def _events_x(yu, xb, vb, w, t, c, mmr, contact, cover, engaged, sgn, veh, patch, f_known):
    """Event functions (a tuple of N_EVENTS, ``EV_*`` order); an event fires when one goes from > 0
    to <= 0 within a step.

    ``f_known`` is the tire force on the cover at this state if the caller has it (the
    right-hand side computes it), else NaN: it is then computed only where an event function
    needs it (a held cover, an engaged clutch), which matters for the enveloping tire.
    """
    g_contact = 1.0
    g_surface = 1.0
    g_top = 1.0
    g_bottom = 1.0
    g_clutch = 1.0
    g_flush = 1.0
    g_clamp = 1.0
    d0 = c[P_D0]
    if veh:
        if patch is not None and contact == PATCH:
            pass                               # the patch force is continuous: no contact events
        else:
            z_c = _profile(t, c) - xb
            if contact == COVER:
                g_contact = d0 + z_c - yu          # tire lifts off the cover
                g_surface = z_c + EPS_X_M          # cover surface sinks below the road (level: still on it)
            elif contact == ROAD:
                g_contact = d0 - yu                # tire lifts off the road
                g_surface = -z_c                   # cover surface rises above the road
            elif contact == FLUSH:
                g_contact = d0 - yu                # tire lifts off
                need = _flush_force_x(xb, vb, c, mmr, engaged)
                g_surface = need                   # the springs alone would lift the cover: road
                g_flush = c[P_KU] * (d0 - yu) - need   # the tire cannot hold it flush: cover
            else:
                g_contact = -(d0 + max(z_c, 0.0) - yu)   # tire lands
    if cover == FREE:
        g_top = xb                             # reaches the upper stop
        g_bottom = c[P_X] - xb                 # reaches the lower stop
        if mmr:
            if engaged:
                if not (veh and contact == FLUSH):   # flush, the clutch only drives: it never slips
                    f_tc = f_known if f_known == f_known else _cover_force_x(yu, xb, vb, t, c, contact, veh, patch,
                                                                              mmr, engaged)
                    f_net = f_tc - c[P_FP] - c[P_KB] * xb
                    # the locked side sgn: a cover reversing inside a step must not look driven
                    g_clutch = _clutch_force(sgn, f_net, w, c)
            else:
                g_clutch = w - abs(vb)         # cover catches up with the generator
    else:
        f_tc = f_known if f_known == f_known else _cover_force_x(yu, xb, vb, t, c, contact, veh, patch, mmr, engaged)
        if cover == HELD_TOP:
            g_top = c[P_FP] - f_tc                 # tire force overcomes the preload
        else:
            g_bottom = f_tc - c[P_FP] - c[P_KB] * c[P_X]  # springs overcome the tire force
    if c[P_WB] < np.inf:
        g = w if mmr else abs(vb)
        g_clamp = g - c[P_WB] if c[P_CLAMPED] > 0.5 else c[P_WB] - g
    return (g_contact, g_surface, g_top, g_bottom, g_clutch, g_flush, g_clamp)


@njit(cache=True, inline="always")
def _events(s, t, c, mmr, contact, cover, engaged, sgn, veh, patch, g, f_known):
    """Event functions at state ``s`` into ``g`` (``f_known``: see :func:`_events_x`)."""
    r = _events_x(s[S_YU], s[S_XB], s[S_VB], s[S_W], t, c, mmr, contact, cover, engaged, sgn, veh, patch,
                  f_known)
    for k in range(N_EVENTS):
        g[k] = r[k]


@njit(cache=True, inline="always")
def _rk4(s, f0, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, out, f1):
    """One classical RK4 step of size h from (s, t) with first stage f0 given: the state in ``out``
    and the rates there in ``f1``; returns ``(mid-step, end)`` tire forces on the cover [N] (the
    mean of the two mid-step stages' and the end's).

    The three later stages and the rates at the end are one loop around one right-hand side
    (LLVM unrolls it; numba compiles the right-hand side once)."""
    hh = 0.5 * h
    x0, x1, x2, x3, x4, x5, x6 = s[S_YS], s[S_VS], s[S_YU], s[S_VU], s[S_XB], s[S_VB], s[S_W]
    k = (f0[0], f0[1], f0[2], f0[3], f0[4], f0[5], f0[6], f0[7], f0[8], f0[9], 0.0)
    acc = k
    f_mid = 0.0
    for stage in range(4):
        if stage < 3:
            if h == 0.0:
                continue   # a step of zero length (a new mode's start): only the rates at its end
            a = h if stage == 2 else hh
            k = _rates(x0 + a * k[0], x1 + a * k[1], x2 + a * k[2], x3 + a * k[3], x4 + a * k[4],
                       x5 + a * k[5], x6 + a * k[6], t + a, c, mmr, contact, cover, engaged, sgn, veh, patch)
        else:
            h6 = h / 6.0
            for i in range(N_STATE):
                out[i] = s[i] + h6 * acc[i]
            k = _rates(out[S_YS], out[S_VS], out[S_YU], out[S_VU], out[S_XB], out[S_VB], out[S_W], t + h, c, mmr,
                       contact, cover, engaged, sgn, veh, patch)
            for i in range(N_STATE):
                f1[i] = k[i]
            break
        wgt = 1.0 if stage == 2 else 2.0
        acc = (acc[0] + wgt * k[0], acc[1] + wgt * k[1], acc[2] + wgt * k[2], acc[3] + wgt * k[3],
               acc[4] + wgt * k[4], acc[5] + wgt * k[5], acc[6] + wgt * k[6], acc[7] + wgt * k[7],
               acc[8] + wgt * k[8], acc[9] + wgt * k[9], 0.0)
        if stage < 2:
            f_mid += 0.5 * k[N_STATE]
    return f_mid, k[N_STATE]


@njit(cache=True)
def _advance(s, f0, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, s1, f1, g1):
    """One RK4 step of ``h`` [s] from ``(s, t)`` into ``s1``, with the rates ``f1`` and the event
    functions ``g1`` at its end; returns ``(mid-step, end)`` tire forces on the cover [N] (the one
    site of the step's code: the full step and its redo to an event share it)."""
    f_mid, f_tc1 = _rk4(s, f0, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, s1, f1)
    _events(s1, t + h, c, mmr, contact, cover, engaged, sgn, veh, patch, g1, f_tc1)
    return f_mid, f_tc1


@njit(cache=True)
def _mode_start(s, t, c, mmr, contact, cover, engaged, sgn, veh, patch, f0, g0, s1):
    """The rates ``f0`` and the event functions ``g0`` at ``(s, t)`` in a new mode; returns the tire
    force on the cover there [N]. A step of zero length: its end is its start (``s1``: scratch),
    so the one site of the step's code serves (called at events only)."""
    for i in range(N_STATE):
        f0[i] = 0.0
    f_tc0 = _advance(s, f0, t, 0.0, c, mmr, contact, cover, engaged, sgn, veh, patch, s1, f0, g0)[1]
    return f_tc0


@njit(cache=True)
def _events_of(yu, xb, vb, w, t, c, mmr, contact, cover, engaged, sgn, veh, patch, f_known):
    """:func:`_events_x` as a call: the root finders' evaluations on the interpolant and the end
    slopes of :func:`_first_event` (the step's own event functions, in :func:`_advance`, are inline)."""
    return _events_x(yu, xb, vb, w, t, c, mmr, contact, cover, engaged, sgn, veh, patch, f_known)


@njit(cache=True, inline="always")
def _hermite(s0, f0, s1, f1, h, theta, i):
    """Cubic Hermite interpolant of state component i at fraction theta of a step."""
    t2 = theta * theta
    t3 = t2 * theta
    h00 = 2.0 * t3 - 3.0 * t2 + 1.0
    h10 = t3 - 2.0 * t2 + theta
    h01 = -2.0 * t3 + 3.0 * t2
    h11 = t3 - t2
    return h00 * s0[i] + h10 * h * f0[i] + h01 * s1[i] + h11 * h * f1[i]


@njit(cache=True)
def _event_at(k, x, s0, f0, s1, f1, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, g):
    """Event function k on the step's cubic Hermite interpolant at fraction x (``g`` gets all of them)."""
    # the event functions read only these components
    r = _events_of(_hermite(s0, f0, s1, f1, h, x, S_YU), _hermite(s0, f0, s1, f1, h, x, S_XB),
                  _hermite(s0, f0, s1, f1, h, x, S_VB), _hermite(s0, f0, s1, f1, h, x, S_W), t + x * h, c, mmr,
                  contact, cover, engaged, sgn, veh, patch, np.nan)
    for j in range(N_EVENTS):
        g[j] = r[j]
    return r[k]


@njit(cache=True)
def _cubic_dip(g0, hd0, g1, hd1):
    """Fraction of a step at which the cubic Hermite through ``g0``, ``g1`` with end slopes
    ``hd0``, ``hd1`` (per step) has an interior minimum <= 0, or -1 if it has none.

    An event function that is affine in the state follows this cubic along the step's
    interpolant exactly (the profile is linear inside a step), so a grazing touch that ends
    inside the step, invisible at its ends and middle, is found here.
    """
    a = 6.0 * (g0 - g1) + 3.0 * (hd0 + hd1)   # p'(x) = a x^2 + b x + c
    b = 6.0 * (g1 - g0) - 4.0 * hd0 - 2.0 * hd1
    cc = hd0
    best = -1.0
    low = 0.0
    disc = b * b - 4.0 * a * cc
    if disc < 0.0:
        return -1.0
    q = -0.5 * (b + math.copysign(math.sqrt(disc), b))
    for r in (q / a if a != 0.0 else -1.0, cc / q if q != 0.0 else -1.0):
        if 0.0 < r < 1.0:
            r2 = r * r
            r3 = r2 * r
            val = ((2.0 * r3 - 3.0 * r2 + 1.0) * g0 + (r3 - 2.0 * r2 + r) * hd0 + (-2.0 * r3 + 3.0 * r2) * g1
                   + (r3 - r2) * hd1)
            if val <= low:
                low = val
                best = r
    return best


@njit(cache=True)
def _event_root(k, g_start, g_end, b_end, s0, f0, s1, f1, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, g):
    """Fraction of the step at which event k fires (its function falls to <= 0).

    The function is ``g_start`` at the step's start and ``g_end`` at fraction ``b_end``.
    With ``g_start > 0`` the root is bracketed by ``[0, b_end]``. Otherwise (the step starts on the
    boundary, just after a mode switch, and the function ends <= 0) the interpolant is sampled
    for a positive excursion to bracket the later crossing; if there is none, the mode was
    inconsistent from the start and 1.0 is returned (the switch is applied at the step's end).
    Illinois regula falsi on the interpolant; ``g`` is scratch space.
    """
    a = 0.0
    b = b_end
    ga = g_start
    gb = g_end
    if ga <= 0.0:
        found = False
        for j in range(1, 8):
            x = b_end * j / 8.0
            gx = _event_at(k, x, s0, f0, s1, f1, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, g)
            if not found:
                if gx > 0.0:
                    found = True
                    a = x
                    ga = gx
            elif gx <= 0.0:
                b = x
                gb = gx
                break
            else:
                a = x
                ga = gx
        if not found:
            # a short excursion right after the switch: halve towards the start until positive
            x_hi = b_end / 8.0
            g_hi = _event_at(k, x_hi, s0, f0, s1, f1, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch,
                             g)
            for _ in range(30):
                x = 0.5 * x_hi
                gx = _event_at(k, x, s0, f0, s1, f1, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch,
                               g)
                if gx > 0.0:
                    found = True
                    a, ga, b, gb = x, gx, x_hi, g_hi
                    break
                x_hi = x
                g_hi = gx
                if x * h < 1e-10:
                    break
        if not found:
            return b_end
    side = 0
    for _ in range(50):
        x = b - gb * (b - a) / (gb - ga) if gb != ga else 0.5 * (a + b)
        if not (a < x < b):
            x = 0.5 * (a + b)
        gx = _event_at(k, x, s0, f0, s1, f1, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, g)
        if gx > 0.0:
            a = x
            ga = gx
            if side == -1:
                gb *= 0.5
            side = -1
        else:
            b = x
            gb = gx
            if side == 1:
                ga *= 0.5
            side = 1
        if (b - a) * h < 1e-10:
            break
    return b


@njit(cache=True)
def _first_event(s, f0, s1, f1, g0, g1, f_tc0, f_mid, f_tc1, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, gs):
    """The first event inside a full step and its fraction of the step, or (-1, 2.0) if none fires.

    An event function may dip below zero and come back inside one step (a grazing contact or
    stop): the minimum of its cubic along the step is looked at; the end slopes are differences
    over the step (exact for the affine event functions; the patch force's from the parabola
    through its start, mid-step and end values)."""
    first = -1
    theta_min = 2.0
    for k in range(N_EVENTS):
        if g1[k] <= 0.0:
            th = _event_root(k, g0[k], g1[k], 1.0, s, f0, s1, f1, t, h, c, mmr, contact, cover, engaged, sgn, veh,
                             patch, gs)
            if th < theta_min:
                theta_min = th
                first = k
    if first >= 0:
        return first, theta_min
    fa = np.nan
    fb = np.nan
    if patch is not None and veh and contact == PATCH:
        fa = f_tc0 + (4.0 * f_mid - 3.0 * f_tc0 - f_tc1)
        fb = f_tc1 - (f_tc0 - 4.0 * f_mid + 3.0 * f_tc1)
    # the event functions one Euler step past each end (their end slopes): one site, two passes
    ga = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    gb = ga
    for end in range(2):
        x, r, sign = (s, f0, 1.0) if end == 0 else (s1, f1, -1.0)
        gx = _events_of(x[S_YU] + sign * h * r[S_YU], x[S_XB] + sign * h * r[S_XB], x[S_VB] + sign * h * r[S_VB],
                       x[S_W] + sign * h * r[S_W], t + h if end == 0 else t, c, mmr, contact, cover, engaged, sgn,
                       veh, patch, fa if end == 0 else fb)
        if end == 0:
            ga = gx
        else:
            gb = gx
    for k in range(N_EVENTS):
        if g0[k] <= 0.0:
            continue
        hd0 = ga[k] - g0[k]
        hd1 = g1[k] - gb[k]
        rise = g1[k] - g0[k]
        # the cubic is the chord plus x (1 - x) times a bracket bounded by its end slopes' excess
        if min(g0[k], g1[k]) > 0.25 * max(abs(hd0 - rise), abs(hd1 - rise)):
            continue
        th_dip = _cubic_dip(g0[k], hd0, g1[k], hd1)
        if th_dip > 0.0:
            g_dip = _event_at(k, th_dip, s, f0, s1, f1, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, gs)
            if g_dip <= 0.0:
                th = _event_root(k, g0[k], g_dip, th_dip, s, f0, s1, f1, t, h, c, mmr, contact, cover, engaged, sgn,
                                 veh, patch, gs)
                if th < theta_min:
                    theta_min = th
                    first = k
    return first, theta_min


@njit(cache=True)
def _redo_to_event(first, theta, s, f0, s1, f1, g0, g1, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, gs):
    """Redo a step exactly to its first event; returns ``(event, step)``.

    The interpolant may order two nearly simultaneous events wrongly (a cover grazing its stop
    as the tire lifts off): if another event has fired by the end of a redo, it came first, so
    the step is redone again to it (up to 4 redos). ``s1``, ``f1``, ``g1`` end at the event."""
    hs = theta * h
    for redo in range(5):
        _advance(s, f0, t, hs, c, mmr, contact, cover, engaged, sgn, veh, patch, s1, f1, g1)
        if redo == 4:
            break
        again = -1
        th_again = 2.0
        for k in range(N_EVENTS):
            if k != first and g0[k] > 0.0 and g1[k] <= 0.0:
                th = _event_root(k, g0[k], g1[k], 1.0, s, f0, s1, f1, t, hs, c, mmr, contact, cover, engaged, sgn,
                                 veh, patch, gs)
                if th < th_again:
                    th_again = th
                    again = k
        if again < 0:
            break
        first = again
        hs *= th_again
    return first, hs


# ---------------------------------------------------------------------------- mode changes
@njit(cache=True)
def _flush_ok(s, t, c, mmr, engaged):
    """Whether the tire can hold the cover flush with the road: 0 <= force needed <= tire force."""
    need = _flush_force_x(s[S_XB], s[S_VB], c, mmr, engaged)
    return 0.0 <= need <= c[P_KU] * (c[P_D0] - s[S_YU])


@njit(cache=True)
def _try_flush(s, t, c, mmr, engaged):
    """Enter FLUSH after a tire switch between cover and road if the contact has become a Zeno
    sequence (relative speed below ZENO_V_MPS) and the tire can hold the cover flush.

    Returns ``(entered, loss)``: on entry the cover is set on the profile's rate of rise and
    ``loss`` is the kinetic energy booked as impact loss [J] (at most the last ZENO_V_MPS of
    relative speed); otherwise ``s`` is left alone.
    """
    rate = _profile_rate(t, c)
    if abs(s[S_VB] - rate) > ZENO_V_MPS or not _flush_ok(s, t, c, mmr, engaged):
        return False, 0.0
    moving = c[P_MB] + (c[P_ME] if (engaged or not mmr) else 0.0)
    loss = 0.5 * moving * (s[S_VB] * s[S_VB] - rate * rate)
    s[S_VB] = rate
    if mmr and engaged:
        s[S_W] = abs(rate)
    return True, loss


@njit(cache=True)
def _engage(s, mb, me):
    """Lock the clutch: cover and generator take their common speed (momentum kept).

    Returns the kinetic energy lost [J]; it is zero when the speeds already match, as at an
    exactly located engagement, and keeps the ledger closed when they differ by a rounding.
    """
    vb = s[S_VB]
    sg = 1.0 if vb >= 0.0 else -1.0
    u = abs(vb)
    w = s[S_W]
    common = (mb * u + me * w) / (mb + me)
    s[S_VB] = sg * common
    s[S_W] = common
    return 0.5 * mb * me / (mb + me) * (u - w) ** 2


@njit(cache=True)
def _hit_stop(s, dp, mmr, engaged, lower):
    """A free cover hits its lower (``lower``) or upper stop: inelastic, it stops there; an
    engaged MMR generator goes on coasting at the cover's speed. Returns the loss [J]: the
    cover's kinetic energy (and the generator's, rigid drive), plus the tiny spring energy of
    clamping the position onto the stop. The caller holds the cover and frees the clutch."""
    v = s[S_VB]
    u_before = _stored(s, dp, mmr)
    s[S_VB] = 0.0
    s[S_XB] = dp[D_X] if lower else 0.0
    if mmr and engaged:
        s[S_W] = abs(v)
    return u_before - _stored(s, dp, mmr)


@njit(cache=True)
def _clamp_state(s, c, mmr, clamped):
    """Whether the bus clamp holds at state ``s``: the generator speed above the clamp's speed
    (a band of CLAMP_SLACK around it keeps the state it has, as right after its event)."""
    wb = c[P_WB]
    if wb == np.inf:
        return False
    g = s[S_W] if mmr else abs(s[S_VB])
    if clamped:
        return g >= wb * (1.0 - CLAMP_SLACK)
    return g > wb * (1.0 + CLAMP_SLACK)


@njit(cache=True)
def _settle(s, t, c, mmr, contact, cover, engaged, sgn, veh, patch, clamped):
    """Make the discrete mode consistent with the state after an event or a force jump (a tire
    stepping on or off, the tire leaving the cover): a FLUSH the tire cannot hold, a held cover the
    new force releases, a clutch that must slip or engage, the clamp.

    Returns ``(contact, cover, engaged, sgn, clamped, loss)`` with ``loss`` the kinetic energy [J]
    of an engagement (``s`` gets the common speed)."""
    loss = 0.0
    clamped = _clamp_state(s, c, mmr, clamped)
    _set_clamp(c, clamped)
    if veh and contact == FLUSH:
        need = _flush_force_x(s[S_XB], s[S_VB], c, mmr, engaged)
        if need > c[P_KU] * (c[P_D0] - s[S_YU]):
            contact = COVER
        elif need < 0.0:
            contact = ROAD
    f_tc = _cover_force(s, t, c, contact, veh, patch, mmr, engaged)
    if cover == HELD_TOP and f_tc - c[P_FP] > 0.0:
        cover = FREE
    elif cover == HELD_BOTTOM and f_tc - c[P_FP] - c[P_KB] * c[P_X] < 0.0:
        cover = FREE
    if cover == FREE and mmr:
        f_net = f_tc - c[P_FP] - c[P_KB] * s[S_XB]
        vb = s[S_VB]
        if vb == 0.0 and s[S_W] <= 1e-12:
            s[S_W] = 0.0
            engaged = True
            sgn = 1.0 if f_net >= 0.0 else -1.0
        elif engaged and _clutch_force(sgn, f_net, s[S_W], c) < 0.0:
            engaged = False    # a force jump (load transfer) made the clutch slip
        elif (not engaged) and abs(vb) > s[S_W]:
            loss += _engage(s, c[P_MB], c[P_ME])
            engaged = True
            sgn = 1.0 if vb >= 0.0 else -1.0
            clamped = _clamp_state(s, c, mmr, clamped)
            _set_clamp(c, clamped)
    return contact, cover, engaged, sgn, clamped, loss


@njit(cache=True)
def _switch(event, s, t, c, dp, mmr, contact, cover, engaged, sgn, clamped):
    """Apply ``event`` (``EV_*``) at state ``s`` exactly as docs/physics.md says.

    Returns ``(contact, cover, engaged, sgn, clamped, loss, bottomed)``: ``loss`` the impact loss
    [J] booked at the switch, ``bottomed`` whether the cover hit its lower stop."""
    loss = 0.0
    bottomed = False
    if event == EV_CONTACT:
        if contact == AIR:
            z_c = _profile(t, c) - s[S_XB]
            contact = COVER if z_c >= 0.0 else ROAD
        else:
            contact = AIR
    elif event == EV_SURFACE:
        if contact == FLUSH:
            contact = ROAD
        else:
            contact = ROAD if contact == COVER else COVER
            if cover == FREE:
                entered, zeno = _try_flush(s, t, c, mmr, engaged)
                loss += zeno
                if entered:
                    contact = FLUSH
    elif event == EV_FLUSH_COVER:
        contact = COVER
    elif event == EV_TOP or event == EV_BOTTOM:
        if contact == FLUSH:
            contact = COVER
        if cover == FREE:
            lower = event == EV_BOTTOM
            loss += _hit_stop(s, dp, mmr, engaged, lower)
            cover = HELD_BOTTOM if lower else HELD_TOP
            bottomed = lower
            engaged = False
        else:
            cover = FREE
            s[S_VB] = 0.0
    elif event == EV_CLUTCH:
        if engaged:
            engaged = False
        else:
            sgn = 1.0 if s[S_VB] >= 0.0 else -1.0
            loss += _engage(s, c[P_MB], c[P_ME])
            engaged = True
    else:   # EV_CLAMP
        clamped = not clamped
        _set_clamp(c, clamped)
    if cover == FREE and event != EV_TOP and event != EV_BOTTOM:
        # the step redone to an earlier event may end a hair past a stop that the interpolant
        # put later (the cover grazing its stop): the cover hits that stop at the same instant
        lower = s[S_XB] > c[P_X] and s[S_VB] > 0.0
        if lower or (s[S_XB] < 0.0 and s[S_VB] < 0.0):
            loss += _hit_stop(s, dp, mmr, engaged, lower)
            cover = HELD_BOTTOM if lower else HELD_TOP
            bottomed = bottomed or lower
            engaged = False
    return contact, cover, engaged, sgn, clamped, loss, bottomed


# ---------------------------------------------------------------------------- the rated chain
@njit(cache=True, inline="always")
def _piece(g, c):
    """Index of the converter law's piece holding generator speed ``g`` [m/s]."""
    j = 0
    while j < N_PIECES - 1 and g > c[P_END + j]:
        j += 1
    return j


@njit(cache=True, inline="always")
def _bus_power(g, c, clamped):
    """Power into the bus [W] at generator speed ``g`` [m/s]: the load's share on the load line,
    the held voltage times the current while clamped."""
    if clamped:
        return c[P_BUS_LIN] * g + c[P_BUS_CON]
    return c[P_SHARE] * c[P_CE] * g * g


@njit(cache=True, inline="always")
def _cubic_at(x0, x1, hd0, hd1, theta):
    """The cubic Hermite through ``x0``, ``x1`` with end slopes ``hd0``, ``hd1`` (per step) at ``theta``."""
    t2 = theta * theta
    t3 = t2 * theta
    return (2.0 * t3 - 3.0 * t2 + 1.0) * x0 + (t3 - 2.0 * t2 + theta) * hd0 + (-2.0 * t3 + 3.0 * t2) * x1 \
        + (t3 - t2) * hd1


@njit(cache=True)
def _step_chain(x0, x1, hd0, hd1, h, dee, mmr, clamped, c, cuts):
    """The rated chain over one accepted step: ``(bus_extra, clipped, clipped_power, clipped_cutin)`` [J].

    ``bus_extra`` is the step's bus energy less the load's share of its electrical energy ``dee``
    (that share is booked for the whole axle at once; it differs only while clamped),
    ``clipped`` what the converter cannot take of it (burnt in the brake chopper), and
    ``clipped_power`` and ``clipped_cutin`` the parts of that clipped at the converter's power
    rating and below its start-up voltage (the rest at its current rating). The generator speed on the step is the cubic Hermite of ``x`` (MMR: ``w``;
    rigid: ``v_b``, whose magnitude is the speed) through ``x0``, ``x1`` with end slopes ``hd0``,
    ``hd1`` (per step of ``h`` s). On one piece of the law the energies are exact from the states
    (the speed's integral on the interpolant in closed form); a step across kinks is split where
    the interpolated speed crosses each (bisection) and each part integrated by 4-point
    Gauss-Legendre (``cuts``: scratch space for the crossing fractions, N_PIECES + 1 floats).
    """
    g0 = x0 if mmr else abs(x0)
    g1 = x1 if mmr else abs(x1)
    sg = 1.0 if (mmr or x0 + x1 >= 0.0) else -1.0
    int_g = sg * h * (0.5 * (x0 + x1) + (hd0 - hd1) / 12.0)   # integral of the speed over the step
    if clamped:
        bus = c[P_BUS_LIN] * int_g + c[P_BUS_CON] * h
    else:
        bus = c[P_SHARE] * dee
    j = _piece(g0, c)
    if j == _piece(g1, c) and (mmr or x0 * x1 >= 0.0):
        kind = c[P_KIND + j]
        if kind == TAKES_ALL:
            return bus - c[P_SHARE] * dee, 0.0, 0.0, 0.0
        clip = min(max(bus - (c[P_LIN + j] * int_g + c[P_CON + j] * h), 0.0), max(bus, 0.0))
        return (bus - c[P_SHARE] * dee, clip, clip if kind == POWER_CAP else 0.0,
                clip if kind == CUT_IN else 0.0)
    # across kinks: the crossing fractions, sorted
    lo = min(g0, g1)
    hi = max(g0, g1)
    n = 0
    for m in range(N_PIECES - 1):
        wk = c[P_END + m]
        if not (lo < wk < hi):
            continue
        a = 0.0
        b = 1.0
        ga = g0 - wk
        for _ in range(40):
            mid = 0.5 * (a + b)
            xm = _cubic_at(x0, x1, hd0, hd1, mid)
            gm = (xm if mmr else abs(xm)) - wk
            if (gm > 0.0) == (ga > 0.0):
                a = mid
                ga = gm
            else:
                b = mid
        x = 0.5 * (a + b)
        j = n - 1
        while j >= 0 and cuts[j] > x:   # insertion sort of a handful of values
            cuts[j + 1] = cuts[j]
            j -= 1
        cuts[j + 1] = x
        n += 1
    cuts[n] = 1.0
    n += 1
    conv = 0.0
    clip_power = 0.0
    clip_cutin = 0.0
    clip_gl = 0.0
    start = 0.0
    for m in range(n):
        dx = cuts[m] - start
        if dx > 0.0:
            for q in range(4):
                xq = _cubic_at(x0, x1, hd0, hd1, start + _GL_X[q] * dx)
                gq = xq if mmr else abs(xq)
                pb = _bus_power(gq, c, clamped)
                jq = _piece(gq, c)
                kind = c[P_KIND + jq]
                pc = pb if kind == TAKES_ALL else min(pb, c[P_LIN + jq] * gq + c[P_CON + jq])
                wq = _GL_W[q] * dx * h
                conv += wq * pc
                clip_gl += wq * (pb - pc)
                if kind == POWER_CAP:
                    clip_power += wq * (pb - pc)
                elif kind == CUT_IN:
                    clip_cutin += wq * (pb - pc)
            start = cuts[m]
    clip = min(max(bus - conv, 0.0), max(bus, 0.0))
    if clip_gl > 0.0:
        return bus - c[P_SHARE] * dee, clip, clip * clip_power / clip_gl, clip * clip_cutin / clip_gl
    return bus - c[P_SHARE] * dee, clip, 0.0, 0.0


@njit(cache=True)
def _coast_chain(w1, w2, tau, c):
    """The rated chain while the generator coasts below the clamp from ``w1`` to ``w2`` [m/s] with
    time constant ``tau`` [s] (``w = w1 exp(-t / tau)``): ``(clipped, clipped_power, clipped_cutin)``
    [J], in closed form on each piece (``tau * integral_{w2}^{w1} P(w) / w dw``); the bus takes the
    load's share."""
    clip = 0.0
    clip_power = 0.0
    clip_cutin = 0.0
    k = c[P_SHARE] * c[P_CE]
    lo = w2
    for j in range(N_PIECES):
        hi = min(c[P_END + j], w1)
        if hi > lo:
            kind = c[P_KIND + j]
            if kind != TAKES_ALL:
                bus = k * 0.5 * (hi * hi - lo * lo)
                conv = c[P_LIN + j] * (hi - lo)
                if c[P_CON + j] != 0.0:
                    conv += c[P_CON + j] * math.log(hi / lo)
                part = max(bus - conv, 0.0) * tau
                clip += part
                if kind == POWER_CAP:
                    clip_power += part
                elif kind == CUT_IN:
                    clip_cutin += part
        lo = max(lo, hi)
        if lo >= w1:
            break
    return clip, clip_power, clip_cutin


# ---------------------------------------------------------------------------- geometry, energy, steps
@njit(cache=True)
def _corner_times(l1, l2, a, V, bp):
    """Times [s] (sorted into ``bp``, their number returned) at which an end of the tire's contact
    (the point itself for ``a = 0``) passes a corner of the profile; the clock starts at -a / V."""
    L = 2.0 * l1 + l2
    n = 0
    if a > 0.0:
        for x in (0.0, l1, l1 + l2, L):
            for e in (-a, a):
                if x + e > -a:    # all but the start itself
                    bp[n] = (x + e) / V
                    n += 1
    else:
        for x in (l1, l1 + l2, L):
            bp[n] = x / V
            n += 1
    for i in range(1, n):   # insertion sort of a handful of values
        v = bp[i]
        j = i - 1
        while j >= 0 and bp[j] > v:
            bp[j + 1] = bp[j]
            j -= 1
        bp[j + 1] = v
    return n


@njit(cache=True)
def _stored(s, dp, mmr):
    """Energy stored in springs, cover and generator [J]."""
    x = s[S_XB]
    v = s[S_VB]
    u = 0.5 * dp[D_KB] * x * x + dp[D_FP] * x + 0.5 * dp[D_MB] * v * v
    if mmr:
        u += 0.5 * dp[D_ME] * s[S_W] * s[S_W]
    else:
        u += 0.5 * dp[D_ME] * v * v
    return u


@njit(cache=True)
def _omega_max(ap, dp):
    """Upper bound of the stiffest natural frequency [rad/s] (Gershgorin-type bound)."""
    w2 = ((ap[A_KS] + ap[A_KU]) / ap[A_MU] + ap[A_KU] / dp[D_MB] + dp[D_KB] / dp[D_MB]
          + ap[A_KS] / ap[A_MS])
    # heavy damping makes a fast real mode: its rate bounds the step as well
    damping_rate = ap[A_CS] * (1.0 / ap[A_MU] + 1.0 / ap[A_MS])
    return max(math.sqrt(w2), damping_rate, _omega_cover(dp))


@njit(cache=True)
def _patch_steps(ap, dp, step_per_omega):
    """RK4 steps [s] of the enveloping tire with the cover moving with the generator (MMR engaged,
    or the rigid drive) and with the cover held on a stop.

    :func:`_omega_max` bounds the stiffest rate by the trace of the stiffness over the masses
    with the whole tire on the bare cover; that is the enveloping tire's bound only while the
    clutch slips. Engaged, the cover moves with the generator's equivalent mass (``M_b + M_e``);
    held, it does not move at all. The point follower keeps the single bound (its results stay
    as they were); the smooth patch force has no contact events that a longer step could miss.
    """
    w2_axle = ap[A_KS] / ap[A_MS] + (ap[A_KS] + ap[A_KU]) / ap[A_MU]
    floor = max(ap[A_CS] * (1.0 / ap[A_MU] + 1.0 / ap[A_MS]), _omega_cover(dp))
    w_engaged = math.sqrt(w2_axle + (ap[A_KU] + dp[D_KB]) / (dp[D_MB] + dp[D_ME]))
    return step_per_omega / max(w_engaged, floor), step_per_omega / max(math.sqrt(w2_axle), floor)


@njit(cache=True)
def _omega_cover(dp):
    """Upper bound of the fastest rate [1/s] of the cover and generator without a tire."""
    cb = dp[D_CE] + dp[D_CM]
    return max(math.sqrt(dp[D_KB] / dp[D_MB]), cb / dp[D_ME], cb / (dp[D_MB] + dp[D_ME]))


@njit(cache=True)
def _clamp_rate(dp):
    """Fastest rate [1/s] of the generator while the bus is clamped (0 without a clamp)."""
    if min(dp[D_W_SPEED], dp[D_W_VOLTAGE]) == np.inf:
        return 0.0
    return (dp[D_CE_CLAMP] + dp[D_CM]) / dp[D_ME]


@njit(cache=True, inline="always")
def _peak_inside(s0, f0, s1, f1, h, mmr):
    """Generator speed [m/s] at a maximum inside a step, or 0 if the step brackets none.

    The generator speed (MMR: ``w``; rigid: ``|v_b|``) peaks inside the step when its rate of
    change turns from rising to falling; the peak is found by golden-section search on the
    step's cubic Hermite interpolant.
    """
    i = S_W if mmr else S_VB
    if mmr:
        r0 = f0[i]
        r1 = f1[i]
    else:
        r0 = s0[i] * f0[i]
        r1 = s1[i] * f1[i]
    if not (r0 > 0.0 and r1 < 0.0):
        return 0.0
    a = 0.0
    b = 1.0
    g = 0.6180339887498949
    x1 = b - g * (b - a)
    x2 = a + g * (b - a)
    q1 = abs(_hermite(s0, f0, s1, f1, h, x1, i))
    q2 = abs(_hermite(s0, f0, s1, f1, h, x2, i))
    for _ in range(20):
        if q1 > q2:
            b = x2
            x2 = x1
            q2 = q1
            x1 = b - g * (b - a)
            q1 = abs(_hermite(s0, f0, s1, f1, h, x1, i))
        else:
            a = x1
            x1 = x2
            q1 = q2
            x2 = a + g * (b - a)
            q2 = abs(_hermite(s0, f0, s1, f1, h, x2, i))
    return max(q1, q2)


@njit(cache=True)
def _record(trace, nt, t_abs, t, s, c, mmr, contact, cover, engaged, veh, patch):
    """Write trace row ``nt`` (``T_*`` columns) at time ``t`` after arrival (``t_abs`` absolute) [s]."""
    g = s[S_W] if mmr else abs(s[S_VB])
    trace[nt, T_TIME] = t_abs
    trace[nt, T_XB] = s[S_XB]
    trace[nt, T_VB] = s[S_VB]
    trace[nt, T_W] = g
    trace[nt, T_YS] = s[S_YS]
    trace[nt, T_YU] = s[S_YU]
    if patch is not None and veh and contact == PATCH:   # the height a point follower would need for the same tire force
        trace[nt, T_SURFACE] = _patch_forces(t, s[S_XB], s[S_YU], c)[0] / c[P_KU] - c[P_D0] + s[S_YU]
    elif veh:
        z_c = _profile(t, c) - s[S_XB]
        trace[nt, T_SURFACE] = z_c if contact == COVER else (max(z_c, 0.0) if contact == AIR else 0.0)
    else:
        trace[nt, T_SURFACE] = 0.0
    trace[nt, T_POWER] = _gen_power(g, c)
    trace[nt, T_TIRE_FORCE] = max(_cover_force(s, t, c, contact, veh, patch, mmr, engaged), 0.0)
    trace[nt, T_CONTACT] = contact if veh else -1
    trace[nt, T_COVER] = cover
    trace[nt, T_CLUTCH] = 1.0 if (engaged or not mmr) else 0.0


# ---------------------------------------------------------------------------- one axle
@njit(cache=True)
def _simulate_axle(dp, mmr, t_arr, V, ap, t_next, carry, out, step_per_omega, trace, n_trace, w, c, patch):
    """Simulate one axle from its arrival to the next arrival; updates ``carry`` and ``out``.

    Parameters
    ----------
    dp : float64[N_DESIGN]
        The bump's design (``D_*``) [SI].
    mmr : bool
        MMR drive (else rigid).
    t_arr : float
        Time the wheel centre reaches the cover's leading edge [s].
    V : float
        Axle speed [m/s], > 0.
    ap : float64[N_AXLE]
        The axle (``A_*``) [SI].
    t_next : float
        Time [s, on the axle's own clock: after ``t_arr``] at which the next axle's interval
        begins (infinity: none follows).
    carry : float64[N_CARRY]
        Cover and generator state from the previous axle (``C_*``), updated in place.
    out : float64[N_OUT]
        The axle's results (``O_*``), written.
    step_per_omega : float
        RK4 step x stiffest rate (0.1-0.3 is accurate).
    trace : float64[n, N_TRACE]
        Trace rows of every accepted step, from row ``n_trace`` (an empty array: no trace).
    n_trace : int
        First free trace row.
    w : float64[N_SCRATCH, N_STATE]
        Scratch space.
    c : float64[N_CONST]
        Space for the axle's constants.
    patch : None or True
        Compile-time switch (see :func:`simulate_streams`): None compiles the point follower
        alone (``A_PATCH`` is ignored), True adds the enveloping tire.

    Returns the new number of trace rows.
    """
    _constants(dp, ap, V, c)
    s = w[0]
    f0 = w[1]
    f1 = w[2]
    s1 = w[3]
    bp = w[4]
    g0 = w[5]
    g1 = w[6]
    gs = w[7]
    cuts = w[8]
    me = dp[D_ME]
    cb = dp[D_CE] + dp[D_CM]
    ce = dp[D_CE]
    l1 = dp[D_L1]
    l2 = dp[D_L2]
    L = 2.0 * l1 + l2

    for i in range(N_STATE):
        s[i] = 0.0
    s[S_XB] = carry[C_XB]
    s[S_VB] = carry[C_VB]
    s[S_W] = carry[C_W]
    cover = int(carry[C_COVER])
    engaged = carry[C_CLUTCH] > 0.5
    sgn = carry[C_SIGN]
    clamped = _clamp_state(s, c, mmr, False)
    _set_clamp(c, clamped)
    u_start = _stored(s, dp, mmr)
    # the rated chain: only steps that reach the law's first kink or run clamped need work
    rated = c[P_RATED] > 0.5
    k1 = c[P_FIRST_KINK]
    bus_extra = 0.0
    clipped = 0.0
    clipped_power = 0.0
    clipped_cutin = 0.0
    veh = True
    a = c[P_A] if patch is not None else 0.0
    if a > 0.0:
        contact = PATCH
    else:
        contact = COVER if (s[S_XB] <= 0.0) else ROAD
    impact = 0.0
    bottomed = False
    g_peak = s[S_W] if mmr else abs(s[S_VB])
    peak_acc = 0.0
    h_act = step_per_omega / _omega_max(ap, dp)
    h_engaged = h_act
    h_held = h_act
    if patch is not None and a > 0.0:
        h_engaged, h_held = _patch_steps(ap, dp, step_per_omega)
    h_free = step_per_omega / _omega_cover(dp)
    clamp_rate = _clamp_rate(dp)
    h_clamped = step_per_omega / clamp_rate if clamp_rate > 0.0 else np.inf
    t_lim = t_next - t_arr
    t_guard = L / V + MAX_ACTIVE_S
    # the tire reaches the cover when its contact's leading end does: t0 = -a / V (0 for a point)
    t0 = -a / V if a > 0.0 else 0.0
    # the profile's corners passed by the contact's ends (the point itself): steps end on them;
    # the next one is held in a scalar and advanced as time passes it (not a loop over all)
    n_bp = _corner_times(l1, l2, a, V, bp)
    i_bp = 0
    t_corner = bp[0]
    t = t0
    # mode consistency at the start (a held cover may be released by the new tire at once)
    need_check = True
    nt = n_trace
    cap = trace.shape[0]
    t_leave = (L + a) / V
    # after an event the step may not exceed twice the time since the event before it, doubling
    # with every step: a burst of switches (contact chatter) is resolved, a lone event costs nothing
    h_cap = np.inf
    t_event = -np.inf
    f_tc0 = 0.0    # tire force on the cover at the step's start (set with f0 at every mode check)
    while True:
        if veh and t >= t_leave * (1.0 - 1e-13):
            veh = False    # the tire has left the cover (however the last step ended)
            need_check = True
        if need_check:
            need_check = False
            contact, cover, engaged, sgn, clamped, loss = _settle(s, t, c, mmr, contact, cover, engaged, sgn, veh,
                                                                  patch, clamped)
            impact += loss
            f_tc0 = _mode_start(s, t, c, mmr, contact, cover, engaged, sgn, veh, patch, f0, g0, s1)
        if veh:
            acc = abs(f0[S_VS])
            if acc > peak_acc:
                peak_acc = acc
        g_now = s[S_W] if mmr else abs(s[S_VB])
        if g_now > g_peak:
            g_peak = g_now
        if nt < cap:
            _record(trace, nt, t_arr + t, t, s, c, mmr, contact, cover, engaged, veh, patch)
            nt += 1
        if (not veh) and cover == HELD_TOP and not clamped:
            break
        if t >= t_lim or t >= t_guard:
            break
        if patch is not None and veh and contact == PATCH:
            # the enveloping tire: the stiffest rate of the mode the cover is in
            h = min(h_held if cover != FREE else (h_engaged if (engaged or not mmr) else h_act), h_cap)
        else:
            h = min(h_act if veh else h_free, h_cap)
        if clamped:
            h = min(h, h_clamped)
        t_stop = t_lim
        corner = False
        if veh:
            # end steps on the profile's corners: the input is smooth inside a step
            while t_corner <= t + 1e-15:
                i_bp += 1
                t_corner = bp[i_bp] if i_bp < n_bp else np.inf
            if t_corner < t_stop:
                t_stop = t_corner
                corner = True
        if t + h >= t_stop:
            h = t_stop - t
        else:
            corner = False
        f_mid, f_tc1 = _advance(s, f0, t, h, c, mmr, contact, cover, engaged, sgn, veh, patch, s1, f1, g1)
        first, theta = _first_event(s, f0, s1, f1, g0, g1, f_tc0, f_mid, f_tc1, t, h, c, mmr, contact, cover,
                                    engaged, sgn, veh, patch, gs)
        if first >= 0:
            first, h = _redo_to_event(first, theta, s, f0, s1, f1, g0, g1, t, h, c, mmr, contact, cover, engaged,
                                      sgn, veh, patch, gs)
        gi = S_W if mmr else S_VB
        if rated and (clamped or max(abs(s[gi]), abs(s1[gi])) > k1):
            dbus, dclip, dpow, dcut = _step_chain(s[gi], s1[gi], h * f0[gi], h * f1[gi], h, s1[S_EE] - s[S_EE], mmr,
                                            clamped, c, cuts)
            bus_extra += dbus
            clipped += dclip
            clipped_power += dpow
            clipped_cutin += dcut
        g_in = _peak_inside(s, f0, s1, f1, h, mmr)
        if g_in > g_peak:
            g_peak = g_in
        if first < 0:
            for i in range(N_STATE):
                s[i] = s1[i]
                f0[i] = f1[i]
            for k in range(N_EVENTS):
                g0[k] = g1[k]
            f_tc0 = f_tc1
            t += h
            h_cap *= 2.0
            if corner and contact == FLUSH:
                # the profile's slope changes: the cover goes on by its inertia
                contact = COVER if _profile_rate(t * (1.0 + 1e-12) + 1e-15, c) > s[S_VB] else ROAD
                need_check = True
            continue
        # the step ends at the event: switch the mode there (the speed just before an impact
        # stops a rigid generator dead)
        g_end = s1[S_W] if mmr else abs(s1[S_VB])
        if g_end > g_peak:
            g_peak = g_end
        for i in range(N_STATE):
            s[i] = s1[i]
        t += h
        h_cap = max(2.0 * (t - t_event), 1e-3 * h_act)
        t_event = t
        need_check = True
        contact, cover, engaged, sgn, clamped, loss, hit_bottom = _switch(first, s, t, c, dp, mmr, contact, cover,
                                                                         engaged, sgn, clamped)
        impact += loss
        bottomed = bottomed or hit_bottom

    # closed-form coasting of the generator until the next arrival (or for good)
    e_elec = s[S_EE]
    e_mech = s[S_EM]
    t_active = t - t0
    out[O_ACTIVE_END_GEN_SPEED] = s[S_W] if mmr else abs(s[S_VB])
    if (not veh) and cover == HELD_TOP and mmr and s[S_W] > 0.0:
        w1 = s[S_W]
        dt = t_lim - t
        decay = math.exp(-2.0 * cb * dt / me) if dt < 1e300 else 0.0
        de = 0.5 * me * w1 * w1 * (1.0 - decay)
        e_elec += de * ce / cb
        e_mech += de * (cb - ce) / cb
        s[S_W] = w1 * math.sqrt(decay)
        if rated and w1 > k1:
            dclip, dpow, dcut = _coast_chain(w1, s[S_W], me / cb, c)
            clipped += dclip
            clipped_power += dpow
            clipped_cutin += dcut
    bus = max(dp[D_LOAD] * e_elec + bus_extra, 0.0)
    clipped = min(clipped, bus)
    out[O_ENERGY] = e_elec
    out[O_BUS_ENERGY] = bus
    out[O_ENERGY_LOAD] = bus - clipped
    out[O_CLIPPED] = clipped
    out[O_CLIPPED_POWER] = min(clipped_power, clipped)
    out[O_CLIPPED_CUTIN] = min(clipped_cutin, clipped - out[O_CLIPPED_POWER])
    out[O_PEAK_GEN_SPEED] = g_peak
    out[O_PEAK_POWER] = c[P_CE] * (g_peak * g_peak) + (c[P_DC] * (g_peak - c[P_WB]) * g_peak if g_peak > c[P_WB] else 0.0)
    out[O_TIRE_WORK] = s[S_WT]
    out[O_MECH_LOSS] = e_mech
    out[O_IMPACT_LOSS] = impact
    out[O_STORED_START] = u_start
    out[O_STORED_END] = _stored(s, dp, mmr)
    out[O_BOTTOMED] = 1.0 if bottomed else 0.0
    out[O_BODY_ACCEL] = peak_acc
    out[O_ACTIVE_TIME] = t_active
    out[O_END_GEN_SPEED] = s[S_W] if mmr else abs(s[S_VB])
    carry[C_XB] = s[S_XB]
    carry[C_VB] = s[S_VB]
    carry[C_W] = s[S_W] if mmr else 0.0
    carry[C_COVER] = cover
    carry[C_CLUTCH] = 1.0 if engaged else 0.0
    carry[C_SIGN] = sgn
    return nt


# ---------------------------------------------------------------------------- streams
@njit(cache=True)
def _check_shapes(design_params, axle_params):
    """Refuse parameter rows of the wrong length (the kernel reads them without bounds checks)."""
    if design_params.shape[-1] != N_DESIGN:
        raise ValueError("design_params rows must have N_DESIGN values (kernel.D_* indices)")
    if axle_params.shape[-1] != N_AXLE:
        raise ValueError("axle_params rows must have N_AXLE values (kernel.A_* indices)")


@njit(cache=True, inline="always")
def _next_start(arrival_s, speed_mps, axle_params, i, end, patch):
    """When axle i's interval ends [s]: the next axle's tire reaches the cover (its contact's
    leading end, half its contact length before the wheel centre), not before axle i's own start."""
    if i + 1 >= end:
        return np.inf
    if patch is None:
        return arrival_s[i + 1]
    start_next = arrival_s[i + 1] - 0.5 * axle_params[i + 1, A_PATCH] / speed_mps[i + 1]
    start_this = arrival_s[i] - 0.5 * axle_params[i, A_PATCH] / speed_mps[i]
    return max(start_next, start_this)


def _patch_switch(axle_params):
    """The kernel's compile-time tire switch for these axles: True (enveloping tire compiled in)
    when any axle has a contact length, else None (the point follower alone)."""
    ap = np.asarray(axle_params)
    if ap.ndim >= 1 and ap.shape[-1] == N_AXLE and ap.size and bool(np.any(ap[..., A_PATCH] > 0.0)):
        return True
    return None


def simulate_streams(offsets, design_params, mmr, arrival_s, speed_mps, axle_params, step_per_omega):
    """Simulate every bump's stream of axle arrivals (:func:`_simulate_streams`).

    The kernel is compiled in two specialisations, chosen here from the axles: the point
    follower alone (every contact length 0: no enveloping-tire code in the hot loop) or with
    the enveloping tire (docs/physics.md, Kernel numerics per tire model).
    """
    return _simulate_streams(offsets, design_params, mmr, arrival_s, speed_mps, axle_params, step_per_omega,
                             _patch_switch(axle_params))


@njit(cache=True, parallel=True)
def _simulate_streams(offsets, design_params, mmr, arrival_s, speed_mps, axle_params, step_per_omega, patch):
    """Simulate every bump's stream of axle arrivals.

    Parameters
    ----------
    offsets : int64[n_bumps + 1]
        Axles of bump ``b`` are rows ``offsets[b]:offsets[b + 1]``, sorted by arrival time.
    design_params : float64[n_bumps, N_DESIGN]
        Each bump's design (``D_*`` indices) [SI].
    mmr : bool[n_bumps]
        True for the MMR drive, False for the rigid drive.
    arrival_s : float64[n_axles]
        Time the axle's tire reaches the bump's leading edge [s].
    speed_mps : float64[n_axles]
        Axle speed over the bump [m/s], > 0.
    axle_params : float64[n_axles, N_AXLE]
        Sprung and unsprung mass [kg], suspension stiffness [N/m] and damping [N s/m], tire
        stiffness [N/m] and contact length [m] (0: point follower) of the axle (``A_*`` indices).
    step_per_omega : float
        RK4 step times the stiffest natural frequency (0.1-0.3 is accurate).
    patch : None or True
        Compile-time switch (its numba type selects the specialisation): None for the point
        follower alone (contact lengths ignored), True to compile the enveloping tire in.

    Returns
    -------
    float64[n_axles, N_OUT]
        Per-axle results (``O_*`` indices, names in ``OUTPUT_NAMES``).
    """
    _check_shapes(design_params, axle_params)
    n_b = offsets.shape[0] - 1
    out = np.zeros((arrival_s.shape[0], N_OUT))
    for b in prange(n_b):
        scratch = np.zeros((N_SCRATCH, N_STATE))
        carry = np.zeros(N_CARRY)
        carry[C_COVER] = HELD_TOP
        carry[C_SIGN] = 1.0
        no_trace = np.zeros((0, N_TRACE))
        consts = np.zeros(N_CONST)
        dp = design_params[b]
        for i in range(offsets[b], offsets[b + 1]):
            t_next = _next_start(arrival_s, speed_mps, axle_params, i, offsets[b + 1], patch)
            _simulate_axle(dp, mmr[b], arrival_s[i], speed_mps[i], axle_params[i], t_next, carry,
                           out[i], step_per_omega, no_trace, 0, scratch, consts, patch)
    return out


@njit(cache=True, parallel=True)
def unsort_columns(out_sorted, order):
    """Results back in input order, one contiguous column per output: ``columns[j, order[i]] =
    out_sorted[i, j]`` (float64[N_OUT, n])."""
    n = order.shape[0]
    columns = np.empty((out_sorted.shape[1], n))
    for i in prange(n):
        r = order[i]
        for j in range(out_sorted.shape[1]):
            columns[j, r] = out_sorted[i, j]
    return columns


def trace_stream(design_params, mmr, arrival_s, speed_mps, axle_params, step_per_omega, capacity):
    """One bump's stream with a time trace of every accepted step (for plots and checks).

    Returns ``(out, trace)`` with ``trace`` float64[n_rows, N_TRACE] (``T_*`` columns).
    """
    return _trace_stream(design_params, mmr, arrival_s, speed_mps, axle_params, step_per_omega, capacity,
                         _patch_switch(axle_params))


@njit(cache=True)
def _trace_stream(design_params, mmr, arrival_s, speed_mps, axle_params, step_per_omega, capacity, patch):
    """:func:`trace_stream` with the compile-time tire switch ``patch`` (:func:`_simulate_streams`)."""
    _check_shapes(design_params, axle_params)
    n = arrival_s.shape[0]
    out = np.zeros((n, N_OUT))
    trace = np.zeros((capacity, N_TRACE))
    scratch = np.zeros((N_SCRATCH, N_STATE))
    consts = np.zeros(N_CONST)
    carry = np.zeros(N_CARRY)
    carry[C_COVER] = HELD_TOP
    carry[C_SIGN] = 1.0
    nt = 0
    for i in range(n):
        t_next = _next_start(arrival_s, speed_mps, axle_params, i, n, patch)
        nt = _simulate_axle(design_params, mmr, arrival_s[i], speed_mps[i], axle_params[i], t_next,
                            carry, out[i], step_per_omega, trace, nt, scratch, consts, patch)
    return out, trace[:nt]


def fresh_crossings(design_params, mmr, speed_mps, axle_params, start_gen_speed_mps, step_per_omega):
    """Independent crossings of a cover at rest on its upper stop, the MMR generator coasting at
    ``start_gen_speed_mps`` [m/s] when the tire arrives; nothing follows (t_next = infinity).

    Used to build the crossing tables (``sbeh_yield.tables``). Returns float64[n, N_OUT].
    """
    return _fresh_crossings(design_params, mmr, speed_mps, axle_params, start_gen_speed_mps, step_per_omega,
                            _patch_switch(axle_params))


@njit(cache=True, parallel=True)
def _fresh_crossings(design_params, mmr, speed_mps, axle_params, start_gen_speed_mps, step_per_omega, patch):
    """:func:`fresh_crossings` with the compile-time tire switch ``patch`` (:func:`_simulate_streams`)."""
    _check_shapes(design_params, axle_params)
    n = speed_mps.shape[0]
    out = np.zeros((n, N_OUT))
    for i in prange(n):
        scratch = np.zeros((N_SCRATCH, N_STATE))
        consts = np.zeros(N_CONST)
        carry = np.zeros(N_CARRY)
        carry[C_COVER] = HELD_TOP
        carry[C_SIGN] = 1.0
        carry[C_W] = start_gen_speed_mps[i] if mmr else 0.0
        no_trace = np.zeros((0, N_TRACE))
        _simulate_axle(design_params, mmr, 0.0, speed_mps[i], axle_params[i], np.inf, carry, out[i],
                       step_per_omega, no_trace, 0, scratch, consts, patch)
    return out

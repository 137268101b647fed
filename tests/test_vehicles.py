"""Vehicle classes, axle models and the vType -> axles mapping."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sbeh_yield.inputs import vehicles as V
from sbeh_yield.errors import InputError
from sbeh_yield.paths import data_dir

REQUIRED_CLASSES = {"passenger_car", "suv", "van", "bus", "coach", "rigid_truck", "articulated_truck",
                    "motorcycle", "emergency"}
REQUIRED_MODELS = {"car-front", "car-rear", "suv-front", "suv-rear", "van-front", "van-rear", "bus-front",
                   "bus-rear", "coach-front", "coach-drive", "truck-steer", "truck-drive", "trailer",
                   "motorcycle-front", "motorcycle-rear"}
MODEL_FILES = sorted((data_dir() / "vehicles").glob("*.toml"))


@pytest.fixture(scope="module")
def classes():
    return V.load_vehicle_classes()


def one_line(err: pytest.ExceptionInfo) -> str:
    text = str(err.value)
    assert "\n" not in text
    return text


# ----------------------------------------------------------------------------- data


def test_every_class_loads_and_names_existing_models(classes):
    assert REQUIRED_CLASSES <= set(classes)
    for vc in classes.values():
        assert len(vc.axle_models) == len(vc.axle_offsets_m) == len(vc.load_shares_empty)
        for name in vc.axle_models:
            assert (data_dir() / "vehicles" / f"{name}.toml").is_file()
        lo, hi = vc.mass_range_kg
        assert 0 < lo <= hi
        assert vc.axle_offsets_m[-1] <= vc.length_m


def test_required_axle_models_exist():
    assert REQUIRED_MODELS <= {p.stem for p in MODEL_FILES}


@pytest.mark.parametrize("path", MODEL_FILES, ids=lambda p: p.stem)
def test_axle_model_natural_frequencies_are_plausible(path):
    """Physics check on the data: body 0.8-2.5 Hz, wheel hop 6-20 Hz."""
    m = V.load_axle_model(path.stem)
    ks, ku = m.suspension_stiffness_n_per_m, m.tire_stiffness_n_per_m
    body_hz = math.sqrt(ks * ku / (ks + ku) / m.sprung_mass_kg) / (2 * math.pi)
    wheel_hz = math.sqrt((ks + ku) / m.unsprung_mass_kg) / (2 * math.pi)
    assert 0.8 <= body_hz <= 2.5, body_hz
    assert 6.0 <= wheel_hz <= 20.0, wheel_hz
    assert m.unsprung_mass_kg < m.sprung_mass_kg


def test_load_axle_model_by_path_equals_by_name():
    by_name = V.load_axle_model("car-front")
    by_path = V.load_axle_model(str(data_dir() / "vehicles" / "car-front.toml"))
    assert by_name == by_path and by_name.name == "car-front"


def test_every_vclass_maps_once(classes):
    mapping = V.vclass_map(classes)
    for vclass, key in {"passenger": "passenger_car", "delivery": "van", "truck": "rigid_truck",
                        "trailer": "articulated_truck", "bus": "bus", "coach": "coach",
                        "motorcycle": "motorcycle", "emergency": "emergency"}.items():
        assert mapping[vclass] == key


# ----------------------------------------------------------------------------- classify


@pytest.mark.parametrize("vclass,length,expected", [
    ("passenger", 4.5, "passenger_car"),
    ("passenger", 8.0, "rigid_truck"),
    ("passenger", 16.5, "articulated_truck"),
    ("delivery", 6.5, "van"),
    ("delivery", 9.0, "rigid_truck"),
    ("truck", 7.1, "rigid_truck"),
    ("truck", 16.0, "articulated_truck"),
    ("trailer", 16.5, "articulated_truck"),
    ("bus", 18.0, "bus"),
    ("coach", 14.0, "coach"),
    ("motorcycle", 2.2, "motorcycle"),
    ("emergency", 6.5, "emergency"),
    ("emergency", 9.5, "rigid_truck"),
])
def test_classify_by_vclass_and_length(classes, vclass, length, expected):
    assert V.classify(vclass, length, classes=classes) == expected


def test_classify_param_overrides(classes):
    assert V.classify("passenger", 4.6, {"sbeh.class": "suv"}) == "suv"
    assert V.classify("passenger", 16.0, {"sbeh.class": "bus"}) == "bus"
    with pytest.raises(InputError) as err:
        V.classify("passenger", 4.6, {"sbeh.class": "tank"}, vtype_id="t1")
    assert "sbeh.class" in one_line(err) and "t1" in str(err.value)


def test_classify_unmapped_vclass_is_an_input_error():
    with pytest.raises(InputError) as err:
        V.classify("bicycle", 1.6)
    assert "bicycle" in one_line(err)


# ----------------------------------------------------------------------------- masses and loads


def test_loads_sum_to_mass_and_masses_stay_in_class_bounds(classes):
    for key, vc in classes.items():
        lo, hi = vc.mass_range_kg
        for i in range(40):
            ax = V.vehicle_axles(classes, key, vehicle_id=f"v{i}", seed=3)
            assert lo <= ax.mass_kg <= hi
            assert math.fsum(ax.loads_kg) == pytest.approx(ax.mass_kg, rel=1e-12)
            assert all(load > 0 for load in ax.loads_kg)
            assert ax.models == vc.axle_models and ax.offsets_m == vc.axle_offsets_m


def test_masses_deterministic_and_varying(classes):
    def mass(vid, seed):
        return V.vehicle_axles(classes, "articulated_truck", vehicle_id=vid, seed=seed).mass_kg

    assert mass("truck.7", 1) == mass("truck.7", 1)
    across_ids = {mass(f"truck.{i}", 1) for i in range(50)}
    across_seeds = {mass("truck.7", s) for s in range(50)}
    assert len(across_ids) == 50 and len(across_seeds) == 50
    # laden and unladen trucks both occur (bimodal class draw)
    masses = np.array([mass(f"t{i}", 5) for i in range(400)])
    assert (masses < 20000).mean() > 0.2 and (masses > 34000).mean() > 0.2


def test_load_split_moves_with_mass(classes):
    """Heavier trucks carry a smaller share on the steer axle (empty -> laden shares)."""
    light = V.vehicle_axles(classes, "articulated_truck", vehicle_id="x", seed=1, vtype_mass_kg=15000.0)
    heavy = V.vehicle_axles(classes, "articulated_truck", vehicle_id="x", seed=1, vtype_mass_kg=40000.0)
    assert light.loads_kg[0] / light.mass_kg > heavy.loads_kg[0] / heavy.mass_kg
    assert heavy.loads_kg[1] <= 11500.0  # EU driving-axle limit at the class's maximum mass


def test_vtype_mass_and_params_override(classes):
    ax = V.vehicle_axles(classes, "passenger_car", vehicle_id="a", seed=1, vtype_mass_kg=1234.0)
    assert ax.mass_kg == 1234.0
    assert V.vehicle_axles(classes, "passenger_car", vehicle_id="a", seed=1,
                           vtype_mass_kg=float("nan")).mass_kg != 1234.0  # NaN means unset
    params = {"sbeh.mass_kg": "2000", "sbeh.axle_offsets_m": "1.0 3.7 5.0",
              "sbeh.axle_load_shares": "0.5 0.3 0.2", "sbeh.axle_models": "van-front van-rear van-rear"}
    ax = V.vehicle_axles(classes, "passenger_car", vehicle_id="a", seed=1, vtype_mass_kg=1234.0,
                         params=params, length_m=6.0)
    assert ax.mass_kg == 2000.0
    assert ax.offsets_m == (1.0, 3.7, 5.0)
    assert ax.loads_kg == pytest.approx((1000.0, 600.0, 400.0))
    assert ax.models == ("van-front", "van-rear", "van-rear")
    ranged = [V.vehicle_axles(classes, "rigid_truck", vehicle_id=f"r{i}", seed=1, vtype_mass_kg=9999.0,
                              params={"sbeh.mass_range_kg": "8000 9000"}).mass_kg for i in range(30)]
    assert all(8000 <= m <= 9000 for m in ranged) and len(set(ranged)) == 30


def test_offsets_scale_with_length(classes):
    vc = classes["bus"]
    ax = V.vehicle_axles(classes, "bus", vehicle_id="b", seed=1, length_m=18.0)
    assert ax.offsets_m == pytest.approx(tuple(o * 18.0 / vc.length_m for o in vc.axle_offsets_m))
    assert ax.offsets_m[-1] < 18.0


@pytest.mark.parametrize("params,vtype_mass,key", [
    ({"sbeh.mass_kg": "-5"}, None, "sbeh.mass_kg"),
    ({"sbeh.mass_kg": "nan"}, None, "sbeh.mass_kg"),
    ({"sbeh.mass_kg": "heavy"}, None, "sbeh.mass_kg"),
    ({"sbeh.mass_range_kg": "2000 1000"}, None, "sbeh.mass_range_kg"),
    ({"sbeh.axle_load_shares": "0.6 0.5"}, None, "sbeh.axle_load_shares"),
    ({"sbeh.axle_load_shares": "1.2 -0.2"}, None, "sbeh.axle_load_shares"),
    ({"sbeh.axle_models": "car-front warp-drive"}, None, "sbeh.axle_models"),
    ({"sbeh.axle_offsets_m": "3.0 1.0"}, None, "sbeh.axle_offsets_m"),
    ({"sbeh.axle_offsets_m": "1.0 3.0 4.0"}, None, "sbeh.axle_offsets_m"),  # 3 axles, 2 shares/models
    ({"sbeh.axle_offsets_m": "1.0 30.0"}, None, "sbeh.axle_offsets_m"),     # behind the rear bumper
    ({"sbeh.mas_kg": "1500"}, None, "sbeh.mas_kg"),                        # typo
    ({}, -1500.0, "mass"),
    ({}, 100.0, "mass"),                                                   # lighter than the wheels
])
def test_bad_vtype_values_are_one_line_errors(classes, params, vtype_mass, key):
    with pytest.raises(InputError) as err:
        V.vehicle_axles(classes, "passenger_car", vehicle_id="a", seed=1, vtype_mass_kg=vtype_mass,
                        params=params, length_m=4.5, vtype_id="car1", source="routes.rou.xml")
    text = one_line(err)
    assert key in text and "car1" in text and "routes.rou.xml" in text


def test_non_sbeh_params_are_ignored(classes):
    ax = V.vehicle_axles(classes, "passenger_car", vehicle_id="a", seed=1, params={"color": "red"})
    assert ax.axle_count == 2


# ----------------------------------------------------------------------------- bad files


GOOD_AXLE = """description = "test axle"
[axle]
sprung_mass_kg = 500.0
unsprung_mass_kg = 60.0
suspension_stiffness_n_per_m = 30000.0
suspension_damping_ns_per_m = 2000.0
tire_stiffness_n_per_m = 380000.0
suspension = "steel"
tire = "enveloping"
tire_unloaded_radius_m = 0.316
[sources]
sprung_mass_kg = "a"
unsprung_mass_kg = "b"
suspension_stiffness_n_per_m = "c"
suspension_damping_ns_per_m = "d"
tire_stiffness_n_per_m = "e"
suspension = "f"
tire = "g"
tire_unloaded_radius_m = "h"
"""


def test_good_axle_file_loads(tmp_path):
    path = tmp_path / "my-axle.toml"
    path.write_text(GOOD_AXLE)
    model = V.load_axle_model(str(path))
    assert model.name == "my-axle" and model.tire_stiffness_n_per_m == 380000.0


@pytest.mark.parametrize("old,new,field", [
    ("sprung_mass_kg = 500.0\n", "", "axle.sprung_mass_kg"),                         # missing
    ("unsprung_mass_kg = 60.0", "unsprung_mass_kg = -60.0", "axle.unsprung_mass_kg"),  # negative
    ("tire_stiffness_n_per_m = 380000.0", "tire_stiffness_n_per_m = 0.0", "axle.tire_stiffness_n_per_m"),
    ("suspension_damping_ns_per_m = 2000.0", "suspension_damping_ns_per_m = nan",
     "axle.suspension_damping_ns_per_m"),
    ("[sources]", "wheel_count = 2\n[sources]", "axle.wheel_count"),                # unknown key
    ('tire_stiffness_n_per_m = "e"', "", "sources.tire_stiffness_n_per_m"),          # unsourced
    ('suspension = "steel"', 'suspension = "hydro"', "axle.suspension"),           # unknown spring type
    ('tire = "enveloping"', 'tire = "brush"', "axle.tire"),                          # unknown tire model
    ("tire_unloaded_radius_m = 0.316", "tire_unloaded_radius_m = 3.16", "axle.tire_unloaded_radius_m"),
    ('tire_unloaded_radius_m = "h"', "", "sources.tire_unloaded_radius_m"),
])
def test_bad_axle_file_names_file_and_field(tmp_path, old, new, field):
    path = tmp_path / "bad.toml"
    assert old in GOOD_AXLE
    path.write_text(GOOD_AXLE.replace(old, new, 1))
    with pytest.raises(InputError) as err:
        V.load_axle_model(str(path))
    text = one_line(err)
    assert str(path) in text and field in text


def test_missing_axle_model_name():
    with pytest.raises(InputError) as err:
        V.load_axle_model("no-such-axle")
    assert "no-such-axle" in one_line(err)


def _class_file(tmp_path: Path, **override) -> Path:
    table = {
        "description": '"test car"', "vclasses": '["passenger"]', "length_m": "4.4", "curb_mass_kg": "1300.0",
        "mass_range_kg": "[1100.0, 1900.0]", "mass_shape": "[2.0, 3.0]", "axle_offsets_m": "[0.9, 3.5]",
        "load_shares_empty": "[0.6, 0.4]", "load_shares_laden": "[0.55, 0.45]",
        "axle_models": '["car-front", "car-rear"]',
    }
    table.update(override)
    lines = ["[car]"] + [f"{k} = {v}" for k, v in table.items() if v is not None] + ["[car.sources]"]
    lines += [f'{k} = "src"' for k in V.CLASS_KEYS]
    path = tmp_path / "classes.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_custom_class_file_loads(tmp_path):
    classes = V.load_vehicle_classes(_class_file(tmp_path))
    assert list(classes) == ["car"] and classes["car"].axle_count == 2
    assert V.classify("passenger", 4.0, classes=classes) == "car"


@pytest.mark.parametrize("override,field", [
    ({"mass_range_kg": "[1900.0, 1100.0]"}, "car.mass_range_kg"),
    ({"mass_range_kg": "[-1.0, 1100.0]"}, "car.mass_range_kg"),
    ({"mass_shape": "[2.0, nan]"}, "car.mass_shape"),
    ({"load_shares_empty": "[0.6, 0.5]"}, "car.load_shares_empty"),
    ({"axle_models": '["car-front", "hover-pad"]'}, "car.axle_models"),
    ({"axle_offsets_m": "[0.9, 3.5, 4.0]"}, "car.load_shares_empty"),
    ({"axle_offsets_m": "[0.9, 5.5]"}, "car.axle_offsets_m"),
    ({"length_m": None}, "car.length_m"),
    ({"colour": '"red"'}, "car.colour"),
    ({"mass_range_kg": "[150.0, 1900.0]"}, "car.load_shares_empty"),  # axle lighter than its wheels
])
def test_bad_class_file_names_file_and_field(tmp_path, override, field):
    path = _class_file(tmp_path, **override)
    with pytest.raises(InputError) as err:
        V.load_vehicle_classes(path)
    text = one_line(err)
    assert str(path) in text and field in text


def test_class_file_with_unsourced_value(tmp_path):
    path = _class_file(tmp_path)
    path.write_text(path.read_text().replace('mass_shape = "src"\n', ""))
    with pytest.raises(InputError) as err:
        V.load_vehicle_classes(path)
    assert "car.sources.mass_shape" in one_line(err)


# ----------------------------------------------------------------------------- tables


def _crossings(n: int = 200, seed: int = 0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    kinds = np.array(["passenger_car", "bus", "articulated_truck", "motorcycle"])
    vid = rng.integers(0, 60, n)
    return pd.DataFrame({
        "bump_id": rng.choice(["b1", "b2", "b3"], n),
        "vehicle_id": [f"veh{i}" for i in vid],
        "class_key": kinds[vid % 4],
        "vtype_id": np.where(vid % 4 == 0, np.where(vid % 8 == 0, "car_heavy", "car"), kinds[vid % 4]),
        "time_s": rng.uniform(0, 3600, n),
        "speed_mps": rng.uniform(1, 8, n),
        "length_m": np.select([vid % 4 == 1, vid % 4 == 2], [12.0, 16.5], 4.5),
        "vtype_mass_kg": np.where(vid % 8 == 0, 1900.0, np.nan),
    })


def test_axles_table_matches_vehicle_axles(classes):
    crossings = _crossings()
    params = {"bus": {"sbeh.mass_range_kg": "12000 13000"}}
    out, axles = V.axles_table(crossings, classes, seed=11, vtype_params=params)
    assert len(out) == len(crossings) and out["axle_count"].sum() == len(axles)
    assert list(axles.columns) == list(V.AXLE_COLUMNS)
    sums = axles.groupby(np.repeat(np.arange(len(out)), out["axle_count"]))["axle_load_kg"].sum().to_numpy()
    np.testing.assert_allclose(sums, out["mass_kg"].to_numpy(), rtol=1e-12)
    # each vehicle weighs the same at every bump
    assert (out.groupby("vehicle_id")["mass_kg"].nunique() == 1).all()
    for i in (0, 7, 42, 199):
        row = crossings.iloc[i]
        vm = None if np.isnan(row.vtype_mass_kg) else row.vtype_mass_kg
        ref = V.vehicle_axles(classes, row.class_key, vehicle_id=row.vehicle_id, seed=11, vtype_mass_kg=vm,
                              params=params.get(row.vtype_id), length_m=row.length_m)
        start = int(out["axle_count"].iloc[:i].sum())
        mine = axles.iloc[start:start + ref.axle_count]
        assert out["mass_kg"].iloc[i] == pytest.approx(ref.mass_kg, rel=1e-12)
        np.testing.assert_allclose(mine["axle_load_kg"], ref.loads_kg, rtol=1e-12)
        np.testing.assert_allclose(mine["offset_m"], ref.offsets_m)
        assert list(mine["axle_index"]) == list(range(ref.axle_count))
        assert list(mine["axle_model"]) == list(ref.models)
        np.testing.assert_allclose(mine["time_s"], row.time_s + np.array(ref.offsets_m) / row.speed_mps)
    heavy = out[out["vtype_id"] == "car_heavy"]["mass_kg"]
    assert len(heavy) and (heavy == 1900.0).all()
    bus = out[out["vtype_id"] == "bus"]["mass_kg"]
    assert bus.between(12000, 13000).all()


def test_axles_table_is_deterministic_and_seeded(classes):
    crossings = _crossings()
    a = V.axles_table(crossings, classes, seed=1)[1]
    b = V.axles_table(crossings, classes, seed=1)[1]
    c = V.axles_table(crossings, classes, seed=2)[1]
    pd.testing.assert_frame_equal(a, b)
    assert not np.allclose(a["axle_load_kg"], c["axle_load_kg"])


def test_axles_table_bad_input(classes):
    crossings = _crossings()
    with pytest.raises(InputError) as err:
        V.axles_table(crossings.drop(columns="speed_mps"), classes, seed=1)
    assert "speed_mps" in one_line(err)
    bad = crossings.copy()
    bad.loc[3, "speed_mps"] = np.nan
    with pytest.raises(InputError) as err:
        V.axles_table(bad, classes, seed=1)
    assert "speed_mps" in one_line(err) and "row 3" in str(err.value)
    with pytest.raises(InputError) as err:
        V.axles_table(crossings, classes, seed=1, vtype_params={"bus": {"sbeh.mass_kg": "-3"}})
    assert "sbeh.mass_kg" in one_line(err) and "bus" in str(err.value)


def test_axles_table_empty(classes):
    out, axles = V.axles_table(_crossings().iloc[:0], classes, seed=1)
    assert len(out) == 0 and len(axles) == 0 and list(axles.columns) == list(V.AXLE_COLUMNS)

"""shipbs.sweep: the plan of runs, one run against a direct simulate, executors, order,
failed runs, traces, interruption, progress and export. Runs are 1-2 s of the paper
scenario (a few ms each) so the file stays fast."""

import _thread
import concurrent.futures as cf
import csv
import math
import multiprocessing
import threading

import metrics_numpy
import numpy as np
import pytest
import shipbs
from shipbs.sweep import FIELDS, SweepResult, sweep
from shipbs.sweep.fields import ENVIRONMENT_FIELDS, GUIDANCE_FIELDS, SENSING_FIELDS, WAVE_DRIFT_FIELDS, apply_fields

SHORT = {"duration": 1.0}


def columns_except_wall(table):
    return [n for n in table.dtype.names if n != "wall_s"]


def assert_tables_equal(a, b):
    assert a.dtype == b.dtype
    for name in columns_except_wall(a):
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)


# -- the plan --------------------------------------------------------------------------------


def test_grid_is_the_cartesian_product_in_order():
    res = sweep(
        base=SHORT,
        grid={"k2": [100.0, 140.0], "controller": ["traditional", "nonsingular", "singular"]},
        progress=False,
    )
    expected = [(k2, c) for k2 in (100.0, 140.0) for c in ("traditional", "nonsingular", "singular")]
    assert list(zip(res["k2"].tolist(), res["controller"].tolist())) == expected
    np.testing.assert_array_equal(res["run"], np.arange(6))
    np.testing.assert_array_equal(res["sample"], -1)
    assert res.fields == ["k2", "controller"]


def test_random_samples_are_seeded_bounded_and_shared_by_grid_points():
    kw = dict(
        base={"duration": 0.01},
        grid={"controller": ["traditional", "nonsingular"]},
        random={
            "plant_M_scale": ("uniform", 0.8, 1.2),
            "seed": {"integers": [0, 10]},
            "eta0": ("normal", [0, 0, 0], [1, 1, 1]),
        },
        samples=50,
        seed=7,
        progress=False,
    )
    a, b = sweep(**kw), sweep(**kw)
    assert_tables_equal(a.table, b.table)
    m = a["plant_M_scale"]
    assert np.all((0.8 <= m) & (m < 1.2)) and len(np.unique(m)) == 50
    assert a["seed"].dtype.kind == "i" and set(a["seed"].tolist()) <= set(range(10))
    # common random numbers: the second controller sees the first one's draws
    np.testing.assert_array_equal(m[:50], m[50:])
    np.testing.assert_array_equal(a["sample"], np.tile(np.arange(50), 2))
    assert {"eta0_0", "eta0_1", "eta0_2"} <= set(a.columns)
    # another seed draws other values; a field added leaves the others' draws unchanged
    other = sweep(**{**kw, "seed": 8})
    assert not np.array_equal(other["plant_M_scale"], m)
    more = sweep(**{**kw, "random": {**kw["random"], "plant_D_scale": ("loguniform", 0.5, 2.0)}})
    np.testing.assert_array_equal(more["plant_M_scale"], m)
    assert np.all((0.5 <= more["plant_D_scale"]) & (more["plant_D_scale"] < 2.0))


@pytest.mark.slow
def test_uniform_draws_have_the_uniform_moments():
    res = sweep(
        base={"duration": 0.001}, random={"k2": ("uniform", 100.0, 200.0)}, samples=2000, seed=3, progress=False
    )
    x = res["k2"]
    # mean 150, std 100 / sqrt(12); standard errors 0.65 and ~0.5
    assert abs(x.mean() - 150.0) < 3.0
    assert abs(x.std() - 100.0 / math.sqrt(12.0)) < 2.0


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(grid={"k3": [1.0]}), "unknown sweep field 'k3'"),
        (dict(grid={"k1": 0.1}), "grid.k1 must be a list"),
        (dict(grid={"k1": []}), "grid.k1 must not be empty"),
        (dict(random={"k1": ("uniform", 0.1, 0.2)}), "samples must be an int >= 1"),
        (dict(random={"k1": ("unifrom", 0.1, 0.2)}, samples=2), "unknown distribution 'unifrom'"),
        (dict(random={"k1": ("uniform", 0.2, 0.1)}, samples=2), "low < high"),
        (dict(random={"k1": ("normal", 0.1)}, samples=2), "normal takes 2 argument"),
        (dict(grid={"k1": [0.1]}, random={"k1": ("uniform", 0.1, 0.2)}, samples=2), "in both grid and random"),
        (dict(keep=[5]), "keep must hold run indices"),
        (dict(executor="gpu"), "executor must be"),
    ],
)
def test_bad_sweep_descriptions_raise_naming_the_field(kwargs, message):
    with pytest.raises((ValueError, TypeError), match=message):
        sweep(base=SHORT, progress=False, **kwargs)


# -- one run against a direct computation ---------------------------------------------------


def test_a_row_equals_metrics_of_a_direct_simulate():
    fields = {
        "k2": 100.0,
        "plant_M_scale": 1.15,
        "plant_D_scale": 0.85,
        "disturbance_scale": 0.5,
        "eta0_y": 0.2,
        "noise_std": 1e-3,
        "seed": 4,
        "controller": "singular",
        "duration": 2.0,
    }
    res = sweep(runs=[fields], after=1.0, progress=False, keep=[0])
    # the same run written out by hand: plant-only model error, (50) halved, eta0 changed
    sc = shipbs.paper_scenario()
    v = shipbs.cybership2()
    r = shipbs.simulate(
        sc.replace(
            gains=sc.gains.replace(k2=100.0),
            eta0=np.array([-0.5, 0.2, math.pi / 4]),
            disturbance=shipbs.PaperDisturbance(0.5),
        ),
        "singular",
        duration=2.0,
        noise_std=1e-3,
        seed=4,
        plant=shipbs.VesselModel(v.M * 1.15, v.damping * 0.85),
    )
    expected = metrics_numpy.summarize(r, after=1.0)
    row = res.table[0]
    assert row["outcome"] == "ok" and row["steps"] == 2001
    # the sweep scores while simulating (C++, one pass): equal to round-off, the run bit-identical
    for k, value in expected.items():
        assert row[k] == pytest.approx(value, rel=1e-12, abs=0.0, nan_ok=True), k
    np.testing.assert_array_equal(res.traces[0].eta, r.eta)
    # the disturbance factor scales (50) itself: d at t = 0 by hand, times 0.5
    np.testing.assert_allclose(r.d[0], 0.5 * np.array([13.0, -9.0 - 10.0, -10 * math.sin(math.pi / 3)]))


def test_model_error_changes_only_the_plant():
    sc, kwargs = apply_fields(shipbs.paper_scenario(), {"plant_M_scale": 1.2, "plant_D_scale": 0.8})
    v = shipbs.cybership2()
    np.testing.assert_array_equal(kwargs["plant"].M, 1.2 * v.M)
    np.testing.assert_array_equal(kwargs["plant"].damping, 0.8 * v.damping)
    np.testing.assert_array_equal(sc.vessel.M, v.M)  # the controller keeps the nominal model


def test_disturbance_scale_multiplies_constants_and_refuses_objects():
    res = sweep(
        base={"duration": 0.1, "disturbance_scale": 2.0},
        runs=[{"disturbance": [1.0, 2.0, -3.0]}, {"disturbance": "zero"}, {"disturbance": "paper_tenth"}],
        keep="all",
        progress=False,
    )
    np.testing.assert_array_equal(res.traces[0].d, np.tile([2.0, 4.0, -6.0], (101, 1)))
    np.testing.assert_array_equal(res.traces[1].d, 0.0)
    # (50) / 10 times 2 at t = 0, by hand
    np.testing.assert_allclose(res.traces[2].d[0], 0.2 * np.array([13.0, -19.0, -10 * math.sin(math.pi / 3)]))
    sc = shipbs.paper_scenario().replace(disturbance=shipbs.PaperDisturbance(0.1))
    bad = sweep(sc, base={"duration": 0.1}, runs=[{"disturbance_scale": 2.0}], progress=False)
    assert bad["outcome"][0] == "error" and "disturbance_scale needs" in bad["error"][0]


def test_every_field_is_accepted_by_a_run():
    values = {
        "gamma": 0.7,
        "eta0": [0.1, 0.2, 0.3],
        "nu0": [0.0, 0.0, 0.0],
        "nu0_u": 0.1,
        "dt": 0.002,
        "substeps": 2,
        "integrator": "euler",
        "discretization": "implicit",
        "filter_discretization": "explicit",
        "decimation": 2,
        "disturbance": "paper_tenth",
        "magnitude_limit": 500.0,
        "rate_limit": 1e5,
        "bandwidth": 50.0,
        "noise_position": 1e-4,
        "noise_heading": 1e-4,
        "noise_velocity": 1e-4,
        "noise_yaw_rate": 1e-4,
        "noise_generator": "ziggurat",
        "saturation_aware": True,
        "actuators": True,
        "allocator": "pseudo_inverse",
    }
    values.update({g: getattr(shipbs.Gains(), g) for g in shipbs.Gains().as_dict() if g not in values})
    values.update({f: 0.0 for f in FIELDS if f.startswith(("eta0_", "nu0_")) and f not in values})
    missing = (
        set(FIELDS)
        - set(values)
        - {
            "controller",
            "duration",
            "noise_std",
            "seed",
            "observer_discretization",
            "compensator_discretization",
            "disturbance_scale",
            "plant_M_scale",
            "plant_D_scale",
        }
        - set(SENSING_FIELDS)  # tests/test_sensing.py
        - set(ENVIRONMENT_FIELDS)  # tests/test_environment_fields.py
        - set(WAVE_DRIFT_FIELDS)
        - set(GUIDANCE_FIELDS)  # tests/test_guidance_batches.py (they need a guided scenario)
    )
    assert not missing
    res = sweep(base={**values, "duration": 0.5}, progress=False)
    assert res["outcome"][0] == "ok", res["error"][0]


# -- failed runs, order, executors ------------------------------------------------------------


def test_failed_runs_are_recorded_and_do_not_stop_the_others():
    runs = [
        {"k1": -1.0},
        {},
        {"controller": "singular", "eta0": [0.0, 0.0, 0.0]},  # z1 = 0 at t = 0: (47) is singular
        {"dt": 0.5, "controller": "singular"},  # far too coarse a sample: the plant blows up
        {"controller": "bogus"},
        {"s2": 2.0},
    ]
    res = sweep(base={"duration": 2.0}, runs=runs, after=1.0, success_pos=1.0, success_psi=1.0, progress=False)
    assert res["outcome"].tolist() == ["error", "ok", "non_finite", "diverged", "error", "ok"]
    assert "k1" in res["error"][0] and "-1" in res["error"][0]
    assert "bogus" in res["error"][4]
    assert res["n_non_finite_output"][2] >= 1 and res["n_saturated"][0] == -1
    assert math.isnan(res["max_pos_m"][0]) and not res["success"][0]
    assert res["steps"][3] < 5  # stopped when the state became non-finite
    assert res["success"][1] and res["success"][5]


class ReversingExecutor(cf.Executor):
    """Holds every task until ``n`` are submitted, then runs them last-first."""

    def __init__(self, n):
        self.n, self.tasks, self.order = n, [], []

    def submit(self, fn, *args, **kwargs):
        f = cf.Future()
        self.tasks.append((f, fn, args, kwargs))
        if len(self.tasks) == self.n:
            threading.Thread(target=self._run).start()
        return f

    def _run(self):
        for i, (f, fn, args, kwargs) in reversed(list(enumerate(self.tasks))):
            self.order.append(i)
            f.set_result(fn(*args, **kwargs))


def test_rows_are_in_run_order_whatever_the_completion_order():
    grid = {"k2": [80.0, 100.0, 120.0, 140.0, 160.0]}
    ex = ReversingExecutor(5)
    res = sweep(base=SHORT, grid=grid, executor=ex, max_pending=5, progress=False)
    assert ex.order == [4, 3, 2, 1, 0]
    np.testing.assert_array_equal(res["run"], np.arange(5))
    np.testing.assert_array_equal(res["k2"], grid["k2"])
    assert_tables_equal(res.table, sweep(base=SHORT, grid=grid, workers=1, progress=False).table)


EXECUTOR_SWEEP = dict(
    base=SHORT,
    grid={"controller": ["traditional", "nonsingular"]},
    random={"plant_M_scale": ("uniform", 0.8, 1.2), "k1": ("loguniform", 0.02, 0.2), "seed": ("integers", 0, 100)},
    samples=3,
    seed=11,
    after=0.5,
    keep=[0, 5],
    runs=None,
)


@pytest.mark.slow
def test_same_table_on_threads_processes_and_dask():
    reference = sweep(**EXECUTOR_SWEEP, workers=1, progress=False)
    assert np.all(reference["outcome"] == "ok")
    threads = sweep(**EXECUTOR_SWEEP, workers=2, progress=False)
    with cf.ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as pool:
        processes = sweep(**EXECUTOR_SWEEP, executor=pool, progress=False)
    import distributed  # in the test extras

    with (
        distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=":0") as cluster,
        distributed.Client(cluster) as client,
    ):
        dask = sweep(**EXECUTOR_SWEEP, executor=client.get_executor(), progress=False)
    for other in (threads, processes, dask):
        assert_tables_equal(reference.table, other.table)
        assert sorted(other.traces) == [0, 5]
        np.testing.assert_array_equal(other.traces[5].tau, reference.traces[5].tau)


def test_executor_failures_become_error_rows():
    # a lambda disturbance cannot be pickled to a worker process: every run fails, none raises
    sc = shipbs.paper_scenario().replace(disturbance=lambda t: [0.0, 0.0, 0.0])
    with cf.ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn")) as pool:
        res = sweep(sc, base=SHORT, grid={"k2": [100.0, 120.0]}, executor=pool, progress=False)
    assert res["outcome"].tolist() == ["error", "error"]
    assert "pickle" in res["error"][0].lower()
    # the same scenario runs on threads (nothing is pickled)
    assert sweep(sc, base=SHORT, grid={"k2": [100.0]}, progress=False)["outcome"][0] == "ok"


def test_keep_failed_keeps_only_traces_of_failed_runs():
    res = sweep(
        base=SHORT,
        runs=[{}, {"controller": "singular", "eta0": [0.0, 0.0, 0.0]}],
        keep="failed",
        after=0.5,
        progress=False,
    )
    assert list(res.traces) == [1] and res.traces[1].summary["non_finite_output"] >= 1


class CountingExecutor(cf.ThreadPoolExecutor):
    def __init__(self):
        super().__init__(2)
        self.submitted = 0

    def submit(self, fn, *args, **kwargs):
        self.submitted += 1
        return super().submit(fn, *args, **kwargs)


def test_ctrl_c_cancels_pending_runs_and_raises():
    ex = CountingExecutor()
    timer = threading.Timer(0.3, _thread.interrupt_main)  # what Ctrl-C does to the main thread
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sweep(
                base={"duration": 30.0},
                random={"k2": ("uniform", 100, 140)},
                samples=400,
                executor=ex,
                max_pending=4,
                progress=False,
            )
    finally:
        timer.cancel()
        ex.shutdown(wait=True)
    # 400 runs of ~30 ms CPU each take seconds; it stopped at a fraction of them
    assert ex.submitted < 200


def test_progress_bar_only_when_asked_or_on_a_terminal(capsys):
    sweep(base={"duration": 0.01}, grid={"k2": [100.0, 120.0]})  # stderr is captured: not a terminal
    assert capsys.readouterr().err == ""
    sweep(base={"duration": 0.01}, grid={"k2": [100.0, 120.0]}, progress=True)
    assert "2/2" in capsys.readouterr().err


# -- export ----------------------------------------------------------------------------------


def test_csv_npz_and_pandas_hold_the_table(tmp_path):
    res = sweep(
        base=SHORT, runs=[{"k2": 100.0}, {"k1": -1.0}, {"controller": "traditional"}], after=0.5, progress=False
    )
    back = SweepResult.load(res.save(tmp_path / "t.npz"))
    assert_tables_equal(res.table, back.table)
    assert back.fields == res.fields and back.info["after"] == 0.5
    with open(res.to_csv(tmp_path / "t.csv"), newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == list(res.columns) and len(rows) == 4
    i = rows[0].index("max_pos_m")
    assert float(rows[1][i]) == res["max_pos_m"][0]  # exact round trip
    assert rows[2][rows[0].index("error")] == res["error"][1]  # a message with commas, quoted
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="pandas"):
            res.to_pandas()
        return
    df = res.to_pandas()
    assert list(df.columns) == list(res.columns) and len(df) == 3
    np.testing.assert_array_equal(df["max_pos_m"].to_numpy(), res["max_pos_m"])
    assert df["outcome"].tolist() == res["outcome"].tolist()


def test_summary_counts_outcomes_and_success_per_controller():
    res = sweep(
        base={"duration": 2.0},
        grid={"controller": ["traditional", "nonsingular"]},
        after=1.0,
        success_pos=0.5,
        progress=False,
    )
    assert res.success_rate(by="controller") == {
        c: float(s) for c, s in zip(res["controller"].tolist(), res["success"])
    }
    text = res.summary()
    assert "2 runs" in text and "ok 2" in text and "nonsingular: success" in text

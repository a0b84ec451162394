"""Memory bounds every entry point checks before it allocates (a batch's logs in total, the
grid a Python callable is evaluated on), and Python callables evaluated in one vectorized call
whichever of (N, 3) or (3, N) they return."""

import numpy as np
import pytest
import shipbs
from shipbs import simulation


def test_simulate_many_with_traces_bounds_the_batch_not_each_run(monkeypatch):
    """Each run's log fits under MAX_LOG_BYTES, three of them do not: refused up front with
    the total, before any run (no log allocated)."""
    row = simulation._bytes_per_row(simulation.VECTOR_FIELDS)
    per_run = 101 * row  # duration 0.1 s at 1 ms: 101 rows
    monkeypatch.setattr(simulation, "MAX_LOG_BYTES", 2 * per_run)
    runs = [shipbs.paper_scenario()] * 3
    assert len(shipbs.simulate_many(runs[:2], traces=True, duration=0.1)) == 2  # at the limit: runs
    with pytest.raises(ValueError, match=rf"3 runs with traces=True needs {3 * per_run} bytes of logs in total"):
        shipbs.simulate_many(runs, traces=True, duration=0.1)
    assert len(shipbs.simulate_many(runs, traces=False, duration=0.1)) == 3  # scores only: no log


def test_a_python_disturbance_on_a_huge_stage_grid_is_refused_before_any_call():
    """300 s at substeps=100: 6e7 stage times. Refused naming substeps and the bytes, before
    the function is called once (it used to run 18 s, then bad_alloc)."""
    calls = []

    def d(t):
        calls.append(np.size(t))
        return np.zeros((3, np.size(t))) if np.ndim(t) else np.zeros(3)

    sc = shipbs.paper_scenario().replace(disturbance=d)
    points = (300_000 + 1) * 2 * 100 + 1  # samples of 300 s at 1 ms, two RK4 stage times per substep, the end
    assert points == 60000201
    with pytest.raises(ValueError, match=r"disturbance on 60000201 stage times .*substeps=100.* needs \d+ bytes"):
        shipbs.simulate(sc, substeps=100, decimation=1000, fields=["tau"])
    assert calls == []
    ref = shipbs.paper_scenario().replace(reference=lambda t: (np.zeros(3), np.zeros(3), np.zeros(3)))
    with pytest.raises(ValueError, match=r"reference on 60000201 stage times"):
        shipbs.simulate(ref, substeps=100, decimation=1000, fields=["tau"])


def _paper_reference(t):
    """(13) of SPEC: eta_d = [4 sin(0.02 t), 2.5 (1 - cos(0.02 t)), 0.02 t] rad."""
    w = 0.02
    s, c = np.sin(w * t), np.cos(w * t)
    eta = np.stack([4 * s, 2.5 * (1 - c), w * np.ones_like(t) * t])
    dot = np.stack([4 * w * c, 2.5 * w * s, w * np.ones_like(t)])
    ddot = np.stack([-4 * w * w * s, 2.5 * w * w * c, 0 * t])
    return eta, dot, ddot


@pytest.mark.parametrize("layout", ["rows", "columns"])
def test_a_reference_returning_n_by_3_per_output_is_one_vectorized_call(layout):
    """docs/python.md: a callable may return (N, 3) or (3, N) per output. Both are evaluated
    in a few vectorized calls (not one Python call per time point) and give the same run as
    the scalar evaluation of the same function."""
    calls = []

    def reference(t):
        calls.append(np.ndim(t))
        out = _paper_reference(np.asarray(t, dtype=float))
        return tuple(a.T for a in out) if layout == "rows" and np.ndim(t) else out

    sc = shipbs.paper_scenario().replace(reference=reference)
    r = shipbs.simulate(sc, duration=2.0, fields=["eta_d", "tau"])
    assert sum(calls) >= 1 and len(calls) < 20  # a few probes and one call per chunk
    scalar = shipbs.paper_scenario().replace(reference=lambda t: tuple(np.asarray(a) for a in _paper_reference(t)))
    expected = shipbs.simulate(scalar, duration=2.0, fields=["eta_d", "tau"])
    assert np.array_equal(r.eta_d, expected.eta_d) and np.array_equal(r.tau, expected.tau)


@pytest.mark.parametrize("layout", ["rows", "columns"])
def test_a_disturbance_in_either_layout_on_a_short_grid_is_read_the_right_way(layout):
    """A grid whose last chunk (or the whole grid) has 3 points, where (3, 3) could be read
    either way: the layout seen on the probe decides, and the values are the function's."""

    def d(t):
        t = np.asarray(t, dtype=float)
        v = np.stack([np.sin(t), 2 * np.cos(t), 0.1 * t])
        return v.T if layout == "rows" and t.ndim else v

    for n in (3, 4, 9, 10, simulation.EVALUATION_CHUNK + 3):
        t = np.arange(n) * 1e-3
        got = simulation._evaluate(d, t, 3, "disturbance")
        assert np.allclose(got, np.stack([np.sin(t), 2 * np.cos(t), 0.1 * t], axis=1), rtol=0, atol=1e-15), n


@pytest.mark.parametrize("threads", [1, 2])
def test_ctrl_c_stops_simulate_many_within_200_ms(threads):
    """A real SIGINT to a child running simulate_many (4 runs of 1000 s at substeps=20, tens
    of seconds of work): KeyboardInterrupt in the child within 0.2 s, whatever the threads."""
    import signal
    import subprocess
    import sys
    import textwrap
    import time

    code = textwrap.dedent(f"""
        import time, shipbs
        print("ready", flush=True)
        try:
            shipbs.simulate_many([shipbs.paper_scenario()] * 4, threads={threads}, duration=1000.0, substeps=20)
            print("finished", flush=True)
        except KeyboardInterrupt:
            print(f"interrupted {{time.monotonic()!r}}", flush=True)
    """)
    with subprocess.Popen(
        [sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    ) as child:
        try:
            assert child.stdout.readline().strip() == "ready"
            time.sleep(1.0)  # inside the C++ loops
            sent = time.monotonic()
            child.send_signal(signal.SIGINT)
            line = child.stdout.readline().split()
            _, err = child.communicate(timeout=60)
        finally:
            child.kill()
    assert line and line[0] == "interrupted", (line, err)
    print(f"SIGINT -> KeyboardInterrupt {float(line[1]) - sent:.3f} s")
    assert float(line[1]) - sent < 0.2


def test_a_gains_preset_on_a_scenario_with_its_own_gains_is_refused_naming_them():
    """gains="robust" is the paper's gains made noise-proof: on the lab scenario it silently
    threw the lab gains away (99.6 % of samples saturated, 1.05 m error). Now refused, naming
    the scenario's gains that differ; on the paper scenario it still applies."""
    from shipbs.actuators import lab_scenario

    with pytest.raises(ValueError, match=r"gains='robust' would replace scenario\.gains.*s1"):
        shipbs.simulate(lab_scenario(), gains="robust", duration=0.01)
    r = shipbs.simulate(shipbs.paper_scenario(), gains="robust", duration=0.01)
    assert np.allclose(r.config["gains"]["k1"], shipbs.Gains.robust(None, 1e-3).k1)


@pytest.mark.parametrize("value", [[1.0, 2.0], [0.0, float("nan"), 0.0], "[1, 2, 3]x"])
def test_a_bad_constant_disturbance_names_the_scenario_field(value):
    sc = shipbs.paper_scenario().replace(disturbance=value)
    with pytest.raises((TypeError, ValueError), match=r"scenario\.disturbance"):
        shipbs.simulate(sc, duration=0.01)


_VM, _DIST, _Z = shipbs.cybership2(), shipbs.PaperDisturbance(), np.zeros(3)


@pytest.mark.parametrize(
    "call, words",
    [
        (lambda: shipbs.ssa("x"), "angle"),
        (lambda: shipbs.rotation("x"), "psi"),
        (lambda: shipbs.ssa(None), "angle"),
        (lambda: shipbs.make_controller("nonsingular", "cybership2"), "model must be a shipbs.VesselModel"),
        (lambda: shipbs.integrate("cybership2", _DIST, 0, _Z, _Z, _Z, 1e-3), "model must be a shipbs.VesselModel"),
        (lambda: shipbs.integrate(_VM, "paper", 0, _Z, _Z, _Z, 1e-3), "disturbance must be a shipbs.Disturbance"),
        (lambda: shipbs.integrate(_VM, _DIST, "0", _Z, _Z, _Z, 1e-3), "t must be a number"),
        (lambda: shipbs.integrate(_VM, _DIST, 0, _Z, _Z, _Z, None), "h must be a number"),
        (lambda: shipbs.integrate(_VM, _DIST, 0, _Z, _Z, _Z, 1e-3, "2"), "substeps must be an int"),
        (lambda: shipbs.integrate(_VM, _DIST, 0, _Z, _Z, _Z, 1e-3, 2, 4), "integrator must be a str"),
    ],
)
def test_a_wrong_type_is_a_type_error_naming_the_argument_not_a_signature_list(call, words):
    with pytest.raises(TypeError) as e:
        call()
    assert words in str(e.value) and "incompatible function arguments" not in str(e.value)


def test_ssa_and_rotation_still_take_numbers():
    assert shipbs.ssa(np.float32(4.0)) == pytest.approx(4.0 - 2 * np.pi)
    assert shipbs.ssa(3) == 3.0
    assert np.allclose(shipbs.rotation(np.pi / 2), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-16)


def test_ctrl_c_stops_a_sweep_on_a_thread_pool_and_the_process_exits_within_1_s():
    """A sweep's runs are one-run batches on pool threads, which cannot see Ctrl-C: the main
    thread stopped, but the exit waited until every running run finished (runs of 1000 s at
    substeps=20 here: tens of seconds). shipbs.interrupt_runs() now stops them."""
    import signal
    import subprocess
    import sys
    import textwrap
    import time

    code = textwrap.dedent("""
        import time
        from shipbs.sweep import sweep
        print("ready", flush=True)
        try:
            sweep(base={"duration": 1000.0, "substeps": 20}, grid={"k2": [100.0, 120.0]}, workers=2, progress=False)
            print("finished", flush=True)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
    """)
    with subprocess.Popen(
        [sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    ) as child:
        try:
            assert child.stdout.readline().strip() == "ready"
            time.sleep(1.5)  # both runs inside their C++ loops
            sent = time.monotonic()
            child.send_signal(signal.SIGINT)
            line = child.stdout.readline().strip()
            _, err = child.communicate(timeout=120)
            exited = time.monotonic()
        finally:
            child.kill()
    assert line == "interrupted", (line, err)
    print(f"SIGINT -> process exit {exited - sent:.3f} s")
    assert exited - sent < 1.0


def test_interrupt_runs_stops_a_run_on_another_thread_and_not_a_later_one():
    import threading
    import time

    got: list = []

    def worker():
        start = time.monotonic()
        try:
            shipbs.simulate(duration=1000.0, substeps=20)
            got.append(("finished", time.monotonic() - start))
        except KeyboardInterrupt:
            got.append(("interrupted", time.monotonic()))

    t = threading.Thread(target=worker)
    t.start()
    time.sleep(0.5)
    sent = time.monotonic()
    shipbs.interrupt_runs()
    t.join(timeout=60)
    assert got and got[0][0] == "interrupted", got
    assert got[0][1] - sent < 0.2
    later = shipbs.simulate(duration=0.5)  # started after: runs to its end
    assert later.summary["samples"] == 501

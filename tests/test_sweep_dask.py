"""A sweep on a Dask LocalCluster of 2 workers gives the thread pool's table, and both
workers take runs (the sweep scales with the workers)."""

import logging

import numpy as np
import pytest
from shipbs.sweep import sweep

distributed = pytest.importorskip("distributed")  # in the test extras

PLAN = dict(
    base={"duration": 1.0, "noise_std": 1e-4, "noise_generator": "ziggurat"},
    grid={"controller": ["traditional", "nonsingular"]},
    random={"k1": ("loguniform", 0.02, 0.2), "seed": ("integers", 0, 1000)},
    samples=4,
    seed=3,
    after=0.5,
    keep=[1],
)


def test_two_dask_workers_give_the_thread_pool_table():
    threads = sweep(**PLAN, workers=2, progress=False)
    assert (threads["outcome"] == "ok").all()
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=False, dashboard_address=":0", silence_logs=logging.ERROR
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        with distributed.get_task_stream(client) as stream:
            dask = sweep(**PLAN, executor=client.get_executor(), progress=False)
        workers = {task["worker"] for task in stream.data}
    assert len(workers) == 2  # both workers ran sweep runs
    names = [n for n in threads.table.dtype.names if n != "wall_s"]
    for name in names:
        np.testing.assert_array_equal(threads.table[name], dask.table[name], err_msg=name)
    np.testing.assert_array_equal(threads.traces[1].eta, dask.traces[1].eta)

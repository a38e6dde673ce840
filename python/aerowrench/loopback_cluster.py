"""A Dask scheduler and workers as separate processes on 127.0.0.1 (`dask scheduler`, `dask
worker`), for the tests and the bench: free ports, loopback only, no dashboard, each worker a
single process with one thread; stop() ends exactly the processes it started."""

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

PACKAGE_PARENT = str(Path(__file__).resolve().parents[1])  # python/, for workers of any python
# Settings for cases of a fraction of a second (README): each worker gets its share of the cases
# at once instead of one as each ends, and spends no CPU on sampling its own stacks.
CLUSTER_SETTINGS = {
    "DASK_DISTRIBUTED__SCHEDULER__WORKER_SATURATION": "inf",
    "DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED": "False",
    "DASK_DISTRIBUTED__ADMIN__SYSTEM_MONITOR__INTERVAL": "2s",
}


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class LoopbackCluster:
    def __init__(self, workers, env=None, log_dir=None, timeout_s=60, worker_env=None):
        """`worker_env`: {index: {VAR: value}} set for that worker only."""
        self.worker_env = worker_env or {}
        self.env = dict(os.environ if env is None else env)
        self.env["PYTHONPATH"] = PACKAGE_PARENT + os.pathsep + self.env.get("PYTHONPATH", "")
        self.env.update(CLUSTER_SETTINGS)
        self.log_dir = log_dir
        self.address = f"tcp://127.0.0.1:{free_port()}"
        self.workers = []
        self.scheduler = self._start(
            [
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                self.address.rsplit(":", 1)[1],
                "--no-dashboard",
            ],
            "scheduler",
        )
        try:
            self.workers = [self.start_worker(i) for i in range(workers)]
            self._wait_for(workers, timeout_s)
        except BaseException:
            self.stop()
            raise

    def _start(self, args, name, extra_env=None):
        log = (
            open(os.path.join(self.log_dir, f"{name}.log"), "w")
            if self.log_dir
            else subprocess.DEVNULL
        )
        return subprocess.Popen(
            [sys.executable, "-m", "dask"] + args,
            env=dict(self.env, **(extra_env or {})),
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=subprocess.STDOUT,
        )

    def start_worker(self, index):
        return self._start(
            [
                "worker",
                self.address,
                "--host",
                "127.0.0.1",
                "--no-nanny",
                "--nthreads",
                "1",
                "--no-dashboard",
                "--name",
                f"w{index}",
                "--death-timeout",
                "30",
            ],
            f"worker{index}",
            self.worker_env.get(index),
        )

    def _wait_for(self, count, timeout_s):
        from distributed import Client

        with Client(self.address, timeout=f"{timeout_s}s") as client:
            client.wait_for_workers(count, timeout=timeout_s)

    def kill_worker(self, index):
        """SIGKILL: the worker dies without telling the scheduler, as after a crash."""
        self.workers[index].send_signal(signal.SIGKILL)
        self.workers[index].wait()

    def stop(self):
        for p in self.workers + [self.scheduler]:
            if p.poll() is None:
                p.terminate()
        deadline = time.monotonic() + 15
        for p in self.workers + [self.scheduler]:
            try:
                p.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()

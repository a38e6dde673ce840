"""The default backend: a pool of threads on this machine, each running one master at a time."""

import concurrent.futures

from . import case_runner


class LocalPool:
    def __init__(self, jobs, cosim, system_path, design_path, work_dir, token):
        self.args = (cosim, system_path, design_path, str(work_dir), token)
        self.token = token
        self.pool = concurrent.futures.ThreadPoolExecutor(max_workers=jobs)
        self.pending = {}

    def submit(self, cases):
        for case, _identity in cases:
            self.pending[self.pool.submit(case_runner.run_case, case, *self.args)] = case

    def results(self):
        """(case, finished, record) as each case ends; after stop() the rest drain quickly."""
        for future in concurrent.futures.as_completed(list(self.pending)):
            case = self.pending.pop(future)
            try:
                finished, record = future.result()
            except Exception as e:
                finished, record = False, case_runner.runner_failure(case, e)
            yield case, finished, record

    def stop(self):
        case_runner.stop_masters(self.token)

    def close(self):
        self.pool.shutdown(wait=True, cancel_futures=True)

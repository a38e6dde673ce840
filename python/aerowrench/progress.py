"""Progress of a sweep: a bar with an ETA on a terminal (tqdm), failures as they happen, and a
one-line summary at the end."""

import sys

from tqdm import tqdm

from .metrics import CLASSES as WORST_FIRST

CLASSES = tuple(reversed(WORST_FIRST))


class Progress:
    def __init__(self, total, cached):
        self.total, self.cached, self.failed = total, cached, 0
        self.bar = tqdm(
            total=total - cached,
            unit="case",
            file=sys.stderr,
            dynamic_ncols=True,
            disable=not sys.stderr.isatty(),
        )

    def finished(self, record):
        self.bar.update(1)

    def failed_to_run(self, record):
        self.failed += 1
        self.bar.update(1)
        self.bar.write(
            f"sweep: case {record['case']} {record['failure']}: {record['message']}",
            file=sys.stderr,
        )

    def close(self):
        self.bar.close()

    def summary(self, records):
        """'N cases (K from earlier runs): a stable, b oscillating, c saturated, d growing,
        e lost_control, f diverged, g failed to run'."""
        counts = {c: sum(r["class"] == c for r in records) for c in CLASSES}
        return (
            f"{self.total} cases ({self.cached} from earlier runs): "
            + ", ".join(f"{counts[c]} {c}" for c in CLASSES)
            + f", {self.failed} failed to run"
        )

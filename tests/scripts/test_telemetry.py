"""aerowrench.telemetry on a log the master writes (--lcm file://...): the events against PyPI's
lcm.EventLog, the signals against the master's CSV and aerowrench-lcm2csv, the drone states
against the CSV; logs that are not logs or are cut short; the lcm-gen Python types of the
package against the build's lcm-gen output."""

import subprocess
from pathlib import Path

import lcm
import pytest
from conftest import BUILD, COSIM, REPO, SYSTEMS

import aerowrench
from aerowrench.signals_t import signals_t
from aerowrench.telemetry import read_drone_states, read_events, read_signals

LCM2CSV = BUILD / "fmu" / "master" / "aerowrench-lcm2csv"
TYPES = ["signals_t", "drone_state_t"]


@pytest.fixture(scope="module")
def logged_run(tmp_path_factory):
    """0.1 s of tf_tracking at 50 Hz telemetry with the drone state: (log, CSV columns)."""
    folder = tmp_path_factory.mktemp("telemetry")
    log, csv = folder / "run.lcmlog", folder / "run.csv"
    command = [
        COSIM,
        SYSTEMS / "tf_tracking.ssp",
        "--stop",
        "0.1",
        "-o",
        csv,
        "--no-progress",
        "--lcm",
        f"file://{log}?mode=w",
        "--lcm-rate",
        "50",
        "--lcm-drone",
        "plant,controller",
    ]
    proc = subprocess.run([str(c) for c in command], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return log, aerowrench.metrics.load_csv(csv)


def row_at(columns, t):
    """The index of the CSV row at time t."""
    times = list(columns["time"])
    return min(range(len(times)), key=lambda i: abs(times[i] - t))


def test_the_events_are_those_lcm_reads(logged_run):
    log, _ = logged_run
    ours = read_events(log)
    theirs = list(lcm.EventLog(str(log), "r"))
    assert len(ours) == len(theirs) == 3 * 6  # plant, controller, drone state at t = 0..0.1
    for a, b in zip(ours, theirs):
        assert (a.number, a.timestamp_us, a.channel, a.data) == (
            b.eventnum,
            b.timestamp,
            b.channel,
            b.data,
        )


def test_the_signals_are_the_csv_values(logged_run):
    log, columns = logged_run
    signals = read_signals(log)
    assert sorted(signals) == ["controller", "plant"]
    for component, df in signals.items():
        assert list(df.index) == pytest.approx([0.0, 0.02, 0.04, 0.06, 0.08, 0.1])
        for t, row in df.iterrows():
            i = row_at(columns, t)
            for name, value in row.items():
                assert value == columns[f"{component}.{name}"][i], (component, name, t)


def test_the_signals_are_what_lcm2csv_decodes(logged_run, tmp_path):
    log, _ = logged_run
    out = tmp_path / "back.csv"
    proc = subprocess.run([str(LCM2CSV), str(log), "-o", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    back = aerowrench.metrics.load_csv(out)
    for component, df in read_signals(log).items():
        for name in df.columns:
            assert list(df[name]) == list(back[f"{component}.{name}"])


def test_the_drone_states_are_the_csv_values(logged_run):
    log, columns = logged_run
    states = read_drone_states(log)
    assert len(states) == 6
    assert set(states["num_rotors"]) == {7}  # the Tognon design of tf_tracking
    for t, s in states.iterrows():
        i = row_at(columns, t)
        for k in (1, 2, 3):
            assert s[f"p_W[{k}]"] == columns[f"plant.true_p_W[{k}]"][i]
            assert s[f"p_ref_W[{k}]"] == columns[f"controller.ref_p_W[{k}]"][i]
        for r in range(1, 8):
            assert s[f"thrust_N[{r}]"] == columns[f"plant.thrust[{r}]"][i]
            assert s[f"thrust_cmd_N[{r}]"] == columns[f"controller.thrust_cmd[{r}]"][i]


def test_a_message_encoded_in_python_decodes_to_itself():
    message = signals_t()
    message.sim_time_s, message.component = 0.25, "plant"
    message.name, message.value = ["p_W[1]", "thrust[7]"], [1.5, -2.0]
    message.num_signals = 2
    back = signals_t.decode(message.encode())
    assert (back.sim_time_s, back.component, list(back.name), list(back.value)) == (
        0.25,
        "plant",
        ["p_W[1]", "thrust[7]"],
        [1.5, -2.0],
    )


def test_a_file_that_is_not_a_log_is_refused(tmp_path):
    csv = tmp_path / "results.csv"
    csv.write_text("time,plant.p_W[1]\n0,0\n")
    with pytest.raises(ValueError, match="results.csv is not an LCM log"):
        read_events(csv)
    empty = tmp_path / "empty.lcmlog"
    empty.write_bytes(b"")
    with pytest.raises(ValueError, match="empty.lcmlog is not an LCM log"):
        read_events(empty)


def test_a_log_cut_short_names_the_event(logged_run, tmp_path):
    log, _ = logged_run
    data = log.read_bytes()
    last = read_events(log)[-1]
    last_at = len(data) - 28 - len(last.channel) - len(last.data)
    cut = tmp_path / "cut.lcmlog"
    cut.write_bytes(data[:-5])
    with pytest.raises(ValueError, match=f"cut.lcmlog: the event at byte {last_at} is cut short"):
        read_events(cut)
    cut.write_bytes(data[: last_at + 10])
    with pytest.raises(ValueError, match=f"truncated event header at byte {last_at}"):
        read_events(cut)
    cut.write_bytes(data[:last_at] + b"\0\0\0\0" + data[last_at + 4 :])
    with pytest.raises(ValueError, match=f"no sync word at byte {last_at}"):
        read_events(cut)


@pytest.mark.parametrize("name", TYPES)
def test_the_packaged_types_are_what_the_builds_lcm_gen_writes(name):
    packaged = REPO / "python" / "aerowrench" / f"{name}.py"
    generated = BUILD / "lcm_python" / "aerowrench" / f"{name}.py"
    assert generated.is_file(), f"{generated} is not built (scripts/build)"
    assert packaged.read_bytes() == generated.read_bytes(), (
        f"{packaged} differs from the build's lcm-gen output {generated}: copy it over"
    )
    assert Path(aerowrench.telemetry.__file__).parent == packaged.parent


def test_run_writes_the_telemetry_it_is_asked_for(tmp_path):
    log = tmp_path / "run.lcmlog"
    df = aerowrench.run("tf_tracking", stop=0.1, lcm_log=log, lcm_rate_hz=100)
    plant = read_signals(log)["plant"]
    assert list(plant.index) == pytest.approx([k / 100 for k in range(11)])
    for t, row in plant.iterrows():
        at = df.index.get_indexer([t], method="nearest")[0]
        assert row["p_W[3]"] == df["plant.p_W[3]"].iloc[at]

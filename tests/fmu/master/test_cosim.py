"""End-to-end tests of aerowrench-cosim on the test-only FMU AwTestLag (two_lags.ssp).

Per step of h with the input held, the FMU computes x <- a x + (1 - a) k u, a = exp(-h/tau),
so a sampled first-order lag is reproduced exactly by the recursion below. Paths come from
the environment (set by CTest): AW_COSIM, AW_LCM2CSV, AW_TEST_SSP, AW_TEST_SSD.
"""

import math
import os
import pathlib
import pty
import re
import signal
import subprocess
import time

import numpy as np
import pytest

COSIM = os.environ["AW_COSIM"]
LCM2CSV = os.environ["AW_LCM2CSV"]
SSP = os.environ["AW_TEST_SSP"]
SSD = os.environ["AW_TEST_SSD"]
H = 0.01
TAU_A, K_A = 0.5, 2.0  # A's component-level bindings (u = 1)
TAU_B, K_B = 0.2, 1.5  # B.k = 1.5 from the system-level binding beats B's own k = 9


def run(tmp_path, *args, system=SSP, expect=0, name="out.csv", env=None):
    csv = tmp_path / name
    proc = subprocess.run(
        [COSIM, str(system), "-o", str(csv), *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
    )
    assert proc.returncode == expect, proc.stderr
    return csv, proc


def load(csv):
    with open(csv) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}, header


def lag_a(t, k=K_A, tau=TAU_A, x0=0.0):
    return k + (x0 - k) * np.exp(-t / tau)


def lag_b(u_per_step, k=K_B, tau=TAU_B):
    """B.y at t_0..t_N for the inputs u_n applied over [t_n, t_n+1]."""
    a = math.exp(-H / tau)
    y = [0.0]
    for u in u_per_step:
        y.append(a * y[-1] + (1.0 - a) * k * u)
    return np.array(y)


def test_gauss_seidel_matches_closed_form(tmp_path):
    csv, proc = run(tmp_path, "--output", "A.*,B.u,B.y")
    r, header = load(csv)
    assert header == ["time", "A.y", "A.steps", "A.above_half", "B.u", "B.y"]
    assert "100 steps of 0.01 s (gauss-seidel)" in proc.stderr
    t = r["time"]
    assert len(t) == 101 and t[-1] == 1.0
    np.testing.assert_allclose(t, np.arange(101) * H, rtol=0, atol=1e-15)
    np.testing.assert_allclose(r["A.y"], lag_a(t), rtol=1e-13, atol=1e-15)
    np.testing.assert_array_equal(r["A.steps"], np.arange(101))
    np.testing.assert_array_equal(r["A.above_half"], (r["A.y"] > 0.5).astype(float))
    # Gauss-Seidel: B steps after A and sees A.y(t_{n+1}) over [t_n, t_n+1].
    np.testing.assert_array_equal(r["B.u"][1:], r["A.y"][1:])
    np.testing.assert_allclose(r["B.y"], lag_b(lag_a(t[1:])), rtol=1e-12, atol=1e-15)


def test_jacobi_lags_gauss_seidel_by_exactly_one_step(tmp_path):
    gs, _ = load(run(tmp_path, "--output", "A.y,B.u,B.y", name="gs.csv")[0])
    ja, _ = load(run(tmp_path, "--output", "A.y,B.u,B.y", "--algorithm", "jacobi", name="j.csv")[0])
    np.testing.assert_array_equal(ja["A.y"], gs["A.y"])
    np.testing.assert_array_equal(ja["B.u"][1:], gs["A.y"][:-1])  # u over [t_n, t_n+1] = A.y(t_n)
    np.testing.assert_array_equal(gs["B.u"][1:], gs["A.y"][1:])  # u over [t_n, t_n+1] = A.y(t_n+1)
    np.testing.assert_allclose(ja["B.y"], lag_b(lag_a(ja["time"][:-1])), rtol=1e-12, atol=1e-15)
    # Reversing the Gauss-Seidel order (B before A) gives the Jacobi result.
    rev, _ = load(run(tmp_path, "--output", "A.y,B.u,B.y", "--order", "B,A", name="rev.csv")[0])
    np.testing.assert_array_equal(rev["B.y"], ja["B.y"])


@pytest.mark.parametrize("algorithm", ["jacobi", "gauss-seidel"])
def test_connection_delay_shifts_the_input_by_exactly_the_delay(tmp_path, algorithm):
    m = 5
    base, _ = load(run(tmp_path, "--algorithm", algorithm, "--output", "A.y,B.u", name="b.csv")[0])
    late, _ = load(
        run(
            tmp_path,
            "--algorithm",
            algorithm,
            "--output",
            "A.y,B.u",
            "--delay",
            f"B.u={m * H}",
            name="d.csv",
        )[0]
    )
    np.testing.assert_array_equal(late["B.u"][m + 1 :], base["B.u"][1:-m])
    np.testing.assert_array_equal(late["B.u"][1 : m + 1], np.full(m, base["A.y"][0]))
    # A delay that is not a multiple of the step is rounded to the nearest one, with a warning.
    csv, proc = run(
        tmp_path,
        "--algorithm",
        algorithm,
        "--output",
        "A.y,B.u",
        "--delay",
        "B.u=0.0521",
        name="r.csv",
    )
    assert "not a multiple of the step; using 5 steps" in proc.stderr
    np.testing.assert_array_equal(load(csv)[0]["B.u"], late["B.u"])


def test_delay_annotation_in_a_bare_ssd(tmp_path):
    """A bare .ssd, its FMU named by absolute path, with <aw:Connection delay=...>."""
    text = open(SSD).read()
    fmu = os.path.join(os.path.dirname(SSD), "resources", "AwTestLag.fmu")
    text = text.replace('source="resources/AwTestLag.fmu"', f'source="{fmu}"')
    text = text.replace(
        '<ssd:Connection startElement="A" startConnector="y" endElement="B" endConnector="u"/>',
        '<ssd:Connection startElement="A" startConnector="y" endElement="B" endConnector="u">'
        '<ssd:Annotations><ssc:Annotation type="org.aerowrench.cosim">'
        '<aw:Connection xmlns:aw="https://github.com/aerowrench/cosim" delay="0.03"/>'
        "</ssc:Annotation></ssd:Annotations></ssd:Connection>",
    )
    ssd = tmp_path / "delayed.ssd"
    ssd.write_text(text)
    # The annotation keeps the SSD valid against the SSP 1.0 schema (FMPy's copy).
    from fmpy.ssp.ssd import validate_tree
    from lxml import etree

    validate_tree(etree.fromstring(text.encode()), "SystemStructureDescription.xsd")
    annotated, _ = load(run(tmp_path, "--output", "B.u", system=ssd, name="a.csv")[0])
    cli, _ = load(run(tmp_path, "--output", "B.u", "--delay", "B.u=0.03", name="c.csv")[0])
    np.testing.assert_array_equal(annotated["B.u"], cli["B.u"])
    # The bare staged SystemStructure.ssd gives the same rows as the .ssp.
    bare = run(tmp_path, system=SSD, name="bare.csv")[0]
    packed = run(tmp_path, name="packed.csv")[0]
    assert bare.read_text() == packed.read_text()


def test_set_overrides_bindings_and_start_values(tmp_path):
    csv, _ = run(
        tmp_path,
        "--set",
        "A.k=3",
        "--set",
        "A.x0=0.25",
        "--set",
        "B.mode=integrator",
        "--output",
        "A.y,B.y",
    )
    r, _ = load(csv)
    t = r["time"]
    np.testing.assert_allclose(r["A.y"], lag_a(t, k=3.0, x0=0.25), rtol=1e-13, atol=1e-15)
    # B integrates: y <- y + k u h, with u = A.y(t_n+1) (Gauss-Seidel).
    expected = np.concatenate([[0.0], np.cumsum(K_B * r["A.y"][1:] * H)])
    np.testing.assert_allclose(r["B.y"], expected, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize(
    "arg,message",
    [
        ("A.nope=1", "component 'A' has no variable 'nope'"),
        ("A.y=1", "A.y (causality output) cannot be set before initialisation"),
        ("A.k=abc", "'abc' is not a valid Real for A.k"),
        ("Z.k=1", "no component named 'Z'"),
    ],
)
def test_bad_set_is_rejected_with_the_cause(tmp_path, arg, message):
    _, proc = run(tmp_path, "--set", arg, expect=2)
    assert message in proc.stderr


def test_fmi2_error_stops_the_run_and_keeps_the_rows(tmp_path):
    full, _ = load(run(tmp_path, name="full.csv")[0])
    csv, proc = run(tmp_path, "--set", "B.fail_time=0.5", expect=1, name="fail.csv")
    assert "B: fmi2DoStep(t=0.5 s, h=0.01 s) returned fmi2Error: fail_time reached" in proc.stderr
    assert "rows up to t = 0.5 s are in" in proc.stderr
    r, _ = load(csv)
    assert len(r["time"]) == 51 and r["time"][-1] == 0.5
    for name in r:
        np.testing.assert_array_equal(r[name], full[name][:51])


def test_start_stop_step_overrides(tmp_path):
    r, _ = load(
        run(tmp_path, "--start", "0.2", "--stop", "0.7", "--step", "0.02", "--output", "A.y")[0]
    )
    np.testing.assert_allclose(r["time"], 0.2 + 0.02 * np.arange(26), rtol=0, atol=1e-15)
    np.testing.assert_allclose(r["A.y"], lag_a(r["time"] - 0.2), rtol=1e-13, atol=1e-15)
    _, proc = run(tmp_path, "--stop", "0.333", expect=2)
    assert "is not a multiple of the step" in proc.stderr


def test_lcm_file_log_round_trips_to_the_csv(tmp_path):
    log = tmp_path / "run.lcmlog"
    csv, _ = run(tmp_path, "--lcm", f"file://{log}?mode=w", "--lcm-rate", "100")
    back = tmp_path / "back.csv"
    subprocess.run(
        [LCM2CSV, str(log), "-o", str(back)], check=True, capture_output=True, timeout=60
    )
    assert back.read_text() == csv.read_text()
    # At 20 Hz the log holds every 5th row.
    log20 = tmp_path / "run20.lcmlog"
    csv20, _ = run(tmp_path, "--lcm", f"file://{log20}?mode=w", "--lcm-rate", "20", name="o20.csv")
    back20 = tmp_path / "back20.csv"
    subprocess.run(
        [LCM2CSV, str(log20), "-o", str(back20)], check=True, capture_output=True, timeout=60
    )
    lines = csv20.read_text().splitlines()
    assert back20.read_text().splitlines() == [lines[0]] + lines[1::5]


def test_lcm2csv_keeps_the_rows_before_a_bad_event(tmp_path):
    """A log cut inside its last event (B at t = 1 s): exit status 2, the error names the
    event's byte offset, and every row before it is written (t = 1 s with A's cells only)."""
    log = tmp_path / "run20.lcmlog"
    csv, _ = run(tmp_path, "--lcm", f"file://{log}?mode=w", "--lcm-rate", "20")
    data = log.read_bytes()
    last_event = data.rfind(b"\xed\xa1\xda\x01")
    log.write_bytes(data[:-10])
    back = tmp_path / "back.csv"
    proc = subprocess.run(
        [LCM2CSV, str(log), "-o", str(back)], capture_output=True, text=True, timeout=60
    )
    assert proc.returncode == 2
    assert f"event at byte offset {last_event}: data length" in proc.stderr
    assert "beyond the end of the file (the rows before it were written)" in proc.stderr
    expected = csv.read_text().splitlines()
    expected = [expected[0]] + expected[1::5]
    received = back.read_text().splitlines()
    assert received[:-1] == expected[:-1]
    header = expected[0].split(",")
    last = expected[-1].split(",")
    assert received[-1].split(",") == [
        v if not h.startswith("B.") else "" for h, v in zip(header, last)
    ]
    # No row was read at all: the error, and no output file.
    log.write_bytes(data[:20])
    empty = tmp_path / "empty.csv"
    proc = subprocess.run(
        [LCM2CSV, str(log), "-o", str(empty)], capture_output=True, text=True, timeout=60
    )
    assert proc.returncode == 2 and "event at byte offset 0: truncated event header" in proc.stderr
    assert not empty.exists()


def test_lcm_udpm_inside_a_private_network_namespace(tmp_path):
    """udpm:// on the loopback of a network namespace made for the test (nothing leaves it);
    lcm-logger records, aerowrench-lcm2csv converts. UDP may drop messages of a run faster
    than real time, so every received row must equal the CSV row of the same time."""
    logger = "/usr/bin/lcm-logger"
    if not os.path.exists(logger) or subprocess.run(["unshare", "--net", "true"]).returncode != 0:
        pytest.skip("needs lcm-logger and permission for unshare --net")
    url = "udpm://239.255.76.67:7667?ttl=0"
    log, csv = tmp_path / "udp.lcmlog", tmp_path / "udp.csv"
    script = (
        f"ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo && "
        f"(env -u LD_PRELOAD {logger} --lcm-url='{url}' -q {log} & L=$!; sleep 0.5; "
        f"{COSIM} {SSP} -o {csv} --lcm '{url}' --lcm-rate 100; rc=$?; "
        f"sleep 0.5; kill -INT $L; wait $L; exit $rc)"
    )
    subprocess.run(
        ["unshare", "--net", "sh", "-c", script], check=True, capture_output=True, timeout=60
    )
    back = tmp_path / "back.csv"
    subprocess.run(
        [LCM2CSV, str(log), "-o", str(back)], check=True, capture_output=True, timeout=60
    )
    sent = {line.split(",")[0]: line for line in csv.read_text().splitlines()[1:]}
    received = back.read_text().splitlines()
    # A component whose every message was lost has no columns: the received header is the sent
    # one without them, in the same order, and at least one component got through.
    sent_header = csv.read_text().splitlines()[0].split(",")
    header = received[0].split(",")
    assert header[0] == "time" and len(header) > 1
    assert header == [name for name in sent_header if name in header]
    complete = [line for line in received[1:] if "" not in line.split(",")]  # no message lost
    assert len(complete) > 0
    for line in complete:
        row = dict(zip(sent_header, sent[line.split(",")[0]].split(",")))
        assert line.split(",") == [row[name] for name in header]


def test_temporary_folders_are_removed(tmp_path):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    env = dict(os.environ, TMPDIR=str(scratch))
    run(tmp_path, env=env)
    run(tmp_path, "--set", "B.fail_time=0.1", expect=1, env=env, name="f.csv")
    assert list(scratch.iterdir()) == []


def test_sigint_stops_cleanly(tmp_path):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    csv = tmp_path / "long.csv"
    p = subprocess.Popen(
        [COSIM, SSP, "-o", str(csv), "--stop", "1000", "--step", "1e-5", "--output", "A.y"],
        stderr=subprocess.PIPE,
        text=True,
        env=dict(os.environ, TMPDIR=str(scratch)),
    )
    while not csv.exists() or csv.stat().st_size < 10000:
        assert p.poll() is None
        time.sleep(0.01)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert "interrupted (SIGINT); rows up to t = " in err
    r, _ = load(csv)
    last = float(re.search(r"rows up to t = (\S+) s", err).group(1))
    assert r["time"][-1] == pytest.approx(last, abs=1e-9) and len(r["time"]) > 100
    np.testing.assert_allclose(r["A.y"], lag_a(r["time"]), rtol=1e-9)
    assert list(scratch.iterdir()) == []


def test_progress_bar_only_on_a_terminal(tmp_path):
    _, proc = run(tmp_path)
    assert "\r" not in proc.stderr and "%" not in proc.stderr
    master, slave = pty.openpty()
    p = subprocess.Popen(
        [COSIM, SSP, "-o", str(tmp_path / "tty.csv")], stdout=subprocess.DEVNULL, stderr=slave
    )
    os.close(slave)
    output = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:
            break
        if not chunk:
            break
        output += chunk
    assert p.wait(timeout=60) == 0
    os.close(master)
    assert re.search(rb"\r\[#+\] 100\.0 %", output)


def fmpy_parameter_set(ssp):
    """FMPy ignores SSD parameter bindings: collect them into a parameter_set (component
    bindings as "<component>.<name>", then system bindings, which take precedence)."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    # The generic tooling's tests stand without the drone's Python package (aerowrench.fmpy_run).
    ssd = read_ssd(ssp)
    values = {}
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    values[f"{component.name}.{binding.prefix or ''}{p.name}"] = p.value
    for binding in ssd.system.parameterBindings:
        for parameter_set in binding.parameterValues:
            for p in parameter_set.parameters:
                values[f"{binding.prefix or ''}{p.name}"] = p.value
    return ParameterSet(parameters=[Parameter(name=n, value=v) for n, v in values.items()])


def test_same_ssp_runs_in_fmpy_simulate_ssp(tmp_path):
    from fmpy.ssp.simulation import simulate_ssp

    # FMPy ignores the DefaultExperiment and the bindings; it runs Jacobi, starts inputs at
    # 0.0 and labels the outputs after the step [t_i, t_i+1] with t_i.
    fm = simulate_ssp(SSP, stop_time=1.0, step_size=H, parameter_set=fmpy_parameter_set(SSP))
    ours, _ = load(run(tmp_path, "--algorithm", "jacobi", "--output", "A.y,A.steps,B.u,B.y")[0])
    n = min(len(fm), len(ours["time"]) - 1)
    assert n == 100
    for name in ["A.y", "A.steps", "B.y"]:
        np.testing.assert_array_equal(fm[name][:n].astype(float), ours[name][1 : n + 1])
    np.testing.assert_array_equal(fm["B.u"][: n - 1], ours["B.u"][2 : n + 1])


def test_initial_inputs_zero_is_fmpy_simulate_ssp_from_the_first_step(tmp_path):
    """A starting at x0 = 0.5: with --initial-inputs zero the master's Jacobi run starts B.u at
    0 as FMPy does, so B.y equals FMPy's from the first step on; with the initial output
    propagated B.u starts at 0.5 and B.y differs."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter

    parameters = fmpy_parameter_set(SSP)
    parameters.parameters.append(Parameter(name="A.x0", value="0.5"))
    fm = simulate_ssp(SSP, stop_time=1.0, step_size=H, parameter_set=parameters)
    columns = ["--output", "A.y,A.steps,B.u,B.y", "--set", "A.x0=0.5", "--algorithm", "jacobi"]
    zero, _ = load(run(tmp_path, *columns, "--initial-inputs", "zero")[0])
    propagated, _ = load(run(tmp_path, *columns, name="propagated.csv")[0])
    for name in ["A.y", "A.steps", "B.y"]:
        np.testing.assert_array_equal(fm[name].astype(float), zero[name][1:101])
    # Row k + 1 holds the input over step k; FMPy records the input of step i + 1 at row i.
    np.testing.assert_array_equal(fm["B.u"][:99], zero["B.u"][2:101])
    assert zero["B.u"][1] == 0.0 and propagated["B.u"][1] == 0.5
    assert not np.array_equal(fm["B.y"].astype(float), propagated["B.y"][1:101])


def test_feedback_loop_follows_the_scheme_recursion(tmp_path):
    """A.y -> B.u and B.y -> A.u (A: lag with x0 = 1, k = -1; B: integrator): the coupled
    recursion of each scheme, computed here step by step."""
    fmu = os.path.join(os.path.dirname(SSD), "resources", "AwTestLag.fmu")
    ns = (
        'xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
        'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"'
    )
    ssd = tmp_path / "loop.ssd"
    ssd.write_text(f"""<?xml version="1.0"?>
<ssd:SystemStructureDescription version="1.0" name="loop" {ns}>
  <ssd:System name="loop">
    <ssd:Elements>
      <ssd:Component name="A" source="{fmu}"/>
      <ssd:Component name="B" source="{fmu}"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="A" startConnector="y" endElement="B" endConnector="u"/>
      <ssd:Connection startElement="B" startConnector="y" endElement="A" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.5"/>
</ssd:SystemStructureDescription>""")
    common = [
        "--step",
        "0.01",
        "--set",
        "A.x0=1",
        "--set",
        "A.k=-1",
        "--set",
        "A.tau=0.1",
        "--set",
        "B.mode=integrator",
        "--set",
        "B.k=4",
        "--output",
        "A.y,B.y",
    ]
    a = math.exp(-H / 0.1)
    for algorithm in ["gauss-seidel", "jacobi"]:
        r, _ = load(
            run(tmp_path, *common, "--algorithm", algorithm, system=ssd, name=f"{algorithm}.csv")[0]
        )
        ya, yb = [1.0], [0.0]
        for _ in range(50):
            ya_next = a * ya[-1] + (1 - a) * (-1.0) * yb[-1]
            u_b = ya_next if algorithm == "gauss-seidel" else ya[-1]
            yb.append(yb[-1] + 4.0 * u_b * H)
            ya.append(ya_next)
        np.testing.assert_allclose(r["A.y"], ya, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(r["B.y"], yb, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize(
    "elements,connections,message",
    [
        (
            '<ssd:Component name="A" source="{fmu}"><ssd:Connectors><ssd:Connector name="y" kind="input"/>'
            "</ssd:Connectors></ssd:Component>",
            "",
            "SSD connector A.y has kind 'input' but the FMU variable has causality 'output'",
        ),
        (
            '<ssd:Component name="A" source="{fmu}"/><ssd:Component name="B" source="{fmu}"/>',
            '<ssd:Connection startElement="A" startConnector="y" endElement="B" endConnector="k"/>',
            "connection A.y -> B.k: the end is not an input",
        ),
        (
            '<ssd:Component name="A" source="{fmu}"/><ssd:Component name="B" source="{fmu}"/>',
            '<ssd:Connection startElement="A" startConnector="y" endElement="B" endConnector="u"/>'
            '<ssd:Connection startElement="B" startConnector="y" endElement="B" endConnector="u"/>',
            "input B.u has more than one connection",
        ),
        (
            '<ssd:Component name="A" source="{fmu}"/>',
            '<ssd:Connection startElement="A" startConnector="y" endElement="C" endConnector="u"/>',
            "connection A.y -> C.u: no component named 'C'",
        ),
        (
            '<ssd:Component name="A" source="{fmu}"/>',
            '<ssd:Connection startElement="A" startConnector="steps" endElement="A" endConnector="u"/>',
            "connection A.steps -> A.u: types differ (Integer output, Real input)",
        ),
        (
            '<ssd:Component name="A" source="/nonexistent/X.fmu"/>',
            "",
            "FMU /nonexistent/X.fmu does not exist",
        ),
    ],
)
def test_bad_system_is_rejected_with_the_cause(tmp_path, elements, connections, message):
    fmu = os.path.join(os.path.dirname(SSD), "resources", "AwTestLag.fmu")
    ssd = tmp_path / "bad.ssd"
    ssd.write_text(f"""<?xml version="1.0"?>
<ssd:SystemStructureDescription version="1.0" name="bad"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
  <ssd:System name="bad"><ssd:Elements>{elements.format(fmu=fmu)}</ssd:Elements>
    {"<ssd:Connections>" + connections + "</ssd:Connections>" if connections else ""}</ssd:System>
</ssd:SystemStructureDescription>""")
    _, proc = run(tmp_path, "--stop", "0.1", "--step", "0.01", system=ssd, expect=2)
    assert message in proc.stderr


# --- Output and the disk -------------------------------------------------------------------


def one_lag_ssd(tmp_path, name="A", stop=1.0):
    """A system of one AwTestLag component (no connections) named `name`."""
    fmu = os.path.join(os.path.dirname(SSD), "resources", "AwTestLag.fmu")
    ssd = tmp_path / "one.ssd"
    ssd.write_text(f"""<?xml version="1.0"?>
<ssd:SystemStructureDescription version="1.0" name="one"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription">
  <ssd:System name="one"><ssd:Elements><ssd:Component name="{name}" source="{fmu}"/></ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop}"/>
</ssd:SystemStructureDescription>""")
    return ssd


def in_small_tmpfs(tmp_path, command, size="256k"):
    """Runs `command` (a shell string using $FS, a fresh tmpfs of `size`) in a private mount
    namespace; copies $FS to tmp_path/fs before unmounting. Returns the CompletedProcess."""
    if subprocess.run(["unshare", "-m", "true"]).returncode != 0:
        pytest.skip("needs permission for unshare -m (mount namespaces)")
    saved = tmp_path / "fs"
    mount = tmp_path / "mnt"
    mount.mkdir()
    script = (
        f"mount --make-rprivate / && mount -t tmpfs -o size={size} tmpfs {mount} || exit 99; "
        f"FS={mount}; {command}; rc=$?; cp -a {mount} {saved}; umount {mount}; exit $rc"
    )
    proc = subprocess.run(
        ["unshare", "-m", "sh", "-c", script], capture_output=True, text=True, timeout=120
    )
    assert proc.returncode != 99, proc.stderr
    return proc


def assert_whole_rows(csv):
    text = csv.read_text()
    assert text.endswith("\n"), "torn last row"
    lines = text.splitlines()
    width = len(lines[0].split(","))
    assert len(lines) > 10 and all(len(line.split(",")) == width for line in lines)
    r, _ = load(csv)
    return r


def test_full_disk_keeps_the_whole_rows_and_removes_the_temporary_folders(tmp_path):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    proc = in_small_tmpfs(
        tmp_path,
        f"TMPDIR={scratch} {COSIM} {SSP} -o $FS/full.csv --stop 100 --step 1e-4 "
        f"--output A.y --no-progress",
    )
    assert proc.returncode == 1, proc.stderr
    assert (
        "cannot write CSV file " in proc.stderr
        and "full.csv: No space left on device" in proc.stderr
    )
    r = assert_whole_rows(tmp_path / "fs" / "full.csv")
    last = float(re.search(r"it holds the rows up to t = (\S+) s", proc.stderr).group(1))
    assert r["time"][-1] == last
    np.testing.assert_allclose(r["time"], 1e-4 * np.arange(len(r["time"])), rtol=1e-12)
    np.testing.assert_allclose(r["A.y"], lag_a(r["time"]), rtol=1e-9)
    assert list(scratch.iterdir()) == []


def test_full_disk_under_the_lcm_log_is_an_error_and_keeps_whole_events(tmp_path):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    csv = tmp_path / "rows.csv"
    proc = in_small_tmpfs(
        tmp_path,
        f"TMPDIR={scratch} {COSIM} {SSP} -o {csv} --stop 100 --step 1e-3 "
        f'--lcm "file://$FS/run.lcmlog?mode=w" --lcm-rate 1000 --no-progress',
    )
    assert proc.returncode == 1, proc.stderr
    assert "cannot write LCM log " in proc.stderr and "run.lcmlog" in proc.stderr
    back = tmp_path / "back.csv"
    convert = subprocess.run(
        [LCM2CSV, str(tmp_path / "fs" / "run.lcmlog"), "-o", str(back)],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert convert.returncode == 0, convert.stderr  # no torn event
    received = back.read_text().splitlines()
    sent = csv.read_text().splitlines()
    assert len(received) > 100 and received == sent[: len(received)]
    assert list(scratch.iterdir()) == []


def test_outputs_that_are_an_input_a_device_or_a_fifo_are_refused(tmp_path):
    ssp = tmp_path / "copy.ssp"
    ssp.write_bytes(open(SSP, "rb").read())
    before = ssp.read_bytes()
    _, proc = run(tmp_path, system=ssp, name="copy.ssp", expect=2)
    assert f"CSV file {ssp} is the input {ssp}" in proc.stderr
    assert ssp.read_bytes() == before
    link = tmp_path / "full-link.csv"
    link.symlink_to("/dev/full")
    fifo = tmp_path / "fifo.csv"
    os.mkfifo(fifo)
    for path, kind in [
        ("/dev/full", "a device"),
        (link, "a device"),
        (fifo, "a FIFO"),
        (tmp_path, "a directory"),
    ]:
        proc = subprocess.run(
            [COSIM, SSP, "-o", str(path)], capture_output=True, text=True, timeout=20
        )
        assert proc.returncode == 2 and f"CSV file {path} is {kind}" in proc.stderr, proc.stderr
        proc = subprocess.run(
            [COSIM, SSP, "-o", str(tmp_path / "x.csv"), "--lcm", f"file://{path}?mode=w"],
            capture_output=True,
            text=True,
            timeout=20,
        )
        assert proc.returncode == 2 and f"LCM log {path} is {kind}" in proc.stderr, proc.stderr
    _, proc = run(
        tmp_path, "--lcm", f"file://{tmp_path / 'same.csv'}?mode=w", name="same.csv", expect=2
    )
    assert "is the input" in proc.stderr or "is also the LCM log" in proc.stderr


def test_header_names_with_commas_are_quoted_in_the_csv_and_in_lcm2csv(tmp_path):
    import csv as csv_module

    ssd = one_lag_ssd(tmp_path, name="A,1")
    log = tmp_path / "q.lcmlog"
    out, _ = run(
        tmp_path,
        "--step",
        "0.01",
        "--set",
        "A,1.u=1",
        "--lcm",
        f"file://{log}?mode=w",
        "--lcm-rate",
        "100",
        system=ssd,
        name="q.csv",
    )
    with open(out, newline="") as f:
        rows = list(csv_module.reader(f))
    assert rows[0] == ["time", "A,1.y", "A,1.steps", "A,1.above_half"]
    assert all(len(row) == 4 for row in rows) and len(rows) == 102
    np.testing.assert_allclose(
        [float(row[1]) for row in rows[1:]], lag_a(np.arange(101) * H, k=1.0, tau=1.0), rtol=1e-13
    )
    back = tmp_path / "back.csv"
    subprocess.run(
        [LCM2CSV, str(log), "-o", str(back)], check=True, capture_output=True, timeout=60
    )
    assert back.read_text() == out.read_text()


# --- Signals and blocking ------------------------------------------------------------------


@pytest.mark.parametrize("signal_number", [signal.SIGTERM, signal.SIGHUP, signal.SIGPIPE])
def test_hangup_pipe_and_term_stop_like_sigint(tmp_path, signal_number):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    csv = tmp_path / "long.csv"
    p = subprocess.Popen(
        [COSIM, SSP, "-o", str(csv), "--stop", "1000", "--step", "1e-5", "--output", "A.y"],
        stderr=subprocess.PIPE,
        text=True,
        env=dict(os.environ, TMPDIR=str(scratch)),
    )
    while not csv.exists() or csv.stat().st_size < 10000:
        assert p.poll() is None
        time.sleep(0.01)
    p.send_signal(signal_number)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert f"interrupted ({signal.Signals(signal_number).name}); rows up to t = " in err
    assert_whole_rows(csv)
    assert list(scratch.iterdir()) == []


def library_replaced_ssd(tmp_path, name, library):
    """A one-component system of a copy of AwTestLag.fmu whose shared library is library(its
    bytes)."""
    import zipfile

    fmu = os.path.join(os.path.dirname(SSD), "resources", "AwTestLag.fmu")
    copy = tmp_path / f"{name}.fmu"
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(copy, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            dst.writestr(item, library(data) if item.filename.endswith(".so") else data)
    ssd = tmp_path / f"{name}.ssd"
    ssd.write_text(one_lag_ssd(tmp_path).read_text().replace(fmu, str(copy)))
    return ssd


def truncated_fmu_ssd(tmp_path, keep_fraction):
    """A copy of AwTestLag.fmu whose shared library is cut to keep_fraction of its size."""
    return library_replaced_ssd(
        tmp_path, "Cut", lambda data: data[: int(len(data) * keep_fraction)]
    )


@pytest.mark.parametrize("keep_fraction", [0.02, 0.5, 0.97])
def test_truncated_shared_library_is_an_error_not_sigbus(tmp_path, keep_fraction):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    ssd = truncated_fmu_ssd(tmp_path, keep_fraction)
    _, proc = run(
        tmp_path, "--step", "0.01", system=ssd, expect=2, env=dict(os.environ, TMPDIR=str(scratch))
    )
    assert "cannot load " in proc.stderr and "AwTestLag.so" in proc.stderr
    assert "beyond the end of the file" in proc.stderr or "program header" in proc.stderr
    assert list(scratch.iterdir()) == []


@pytest.mark.parametrize(
    "library,message",
    [
        ("AW_LOADER_CRASH", "AwTestLag.so: the FMU's shared library crashed the loader (SIGBUS)"),
        (
            "AW_LOADER_EXIT",
            "AwTestLag.so: the trial load of the FMU's shared library exited with code 7",
        ),
    ],
)
def test_a_library_that_ends_the_loader_is_an_error_and_leaves_no_folders(
    tmp_path, library, message
):
    """AwTestLag.fmu with a shared library that passes the ELF checks but ends the process inside
    dlopen from its constructor: by SIGBUS (the trial load in a child sees the signal) or by
    _exit(7) (neither "loaded" nor "not loaded": refused rather than dying)."""
    replacement = pathlib.Path(os.environ[library]).read_bytes()
    ssd = library_replaced_ssd(tmp_path, "Replaced", lambda _: replacement)
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    _, proc = run(
        tmp_path, "--step", "0.01", system=ssd, expect=2, env=dict(os.environ, TMPDIR=str(scratch))
    )
    assert message in proc.stderr
    assert list(scratch.iterdir()) == []


# --- Time arithmetic -----------------------------------------------------------------------


@pytest.mark.parametrize(
    "args,message",
    [
        (["--stop", "inf"], "the start and stop times must be finite"),
        (["--stop", "1e308"], "more than the 2^53 the master counts exactly"),
        (["--start", "-inf"], "the start and stop times must be finite"),
        (["--lcm", "memq://", "--lcm-rate", "inf"], "--lcm-rate must be positive and finite"),
    ],
)
def test_unbounded_times_are_refused(tmp_path, args, message):
    _, proc = run(tmp_path, *args, "--step", "0.01", system=one_lag_ssd(tmp_path), expect=2)
    assert message in proc.stderr


def test_lcm_rate_below_one_message_per_run_is_clamped_and_said(tmp_path):
    log = tmp_path / "slow.lcmlog"
    csv, proc = run(tmp_path, "--lcm", f"file://{log}?mode=w", "--lcm-rate", "1e-30")
    assert (
        "--lcm-rate 1e-30 Hz is less than one message per run; only t = start is published"
        in proc.stderr
    )
    back = tmp_path / "back.csv"
    subprocess.run(
        [LCM2CSV, str(log), "-o", str(back)], check=True, capture_output=True, timeout=60
    )
    assert back.read_text().splitlines() == csv.read_text().splitlines()[:2]


def test_large_start_time_keeps_every_step(tmp_path):
    start = 1.7e9
    r, _ = load(
        run(
            tmp_path,
            "--start",
            str(start),
            "--stop",
            str(start + 1),
            "--step",
            "1e-3",
            "--output",
            "A.steps,A.y",
        )[0]
    )
    assert len(r["time"]) == 1001
    np.testing.assert_array_equal(r["A.steps"], np.arange(1001))
    np.testing.assert_allclose(r["time"] - start, np.arange(1001) * 1e-3, rtol=0, atol=3e-7)


# --- --list, --version ---------------------------------------------------------------------


def fmu_variables():
    """The ScalarVariables of AwTestLag.fmu's modelDescription.xml: name -> element."""
    import xml.etree.ElementTree as ET
    import zipfile

    fmu = os.path.join(os.path.dirname(SSD), "resources", "AwTestLag.fmu")
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    return {v.get("name"): v for v in root.iter("ScalarVariable")}


def test_list_prints_every_variable_of_every_component(tmp_path):
    proc = subprocess.run([COSIM, SSP, "--list"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].split() == ["variable", "causality", "type", "unit", "start", "description"]
    variables = fmu_variables()
    for component in ["A", "B"]:
        rows = [line for line in lines[1:] if line.startswith(f"{component}.")]
        assert len(rows) == len(variables) == 15
        assert [row.split()[0] for row in rows] == [f"{component}.{n}" for n in variables]
    # Aligned: every column starts at the same place on every line.
    starts = [m.start() for m in re.finditer(r"(?<=  )\S", lines[0])]
    for line in lines:
        assert all(line[s - 1] == " " and line[s] != " " for s in starts[:4]), line
    row = {line.split()[0]: line.split(maxsplit=5) for line in lines[1:]}
    assert row["A.tau"] == ["A.tau", "parameter", "Real", "s", "1", "time constant [s]"]
    assert row["B.gain[2]"][1:5] == ["parameter", "Real", "1", "1"]  # unit of its declaredType
    assert row["A.y"][1:5] == ["output", "Real", "-", "-"]
    assert row["A.mode"][1:5] == ["parameter", "String", "-", "lag"]
    assert row["A.steps"][5] == variables["steps"].get("description")
    assert not list(tmp_path.iterdir())  # no CSV written


def test_list_of_a_missing_fmu_is_an_error(tmp_path):
    text = open(SSD).read().replace("resources/AwTestLag.fmu", "/nonexistent/X.fmu")
    ssd = tmp_path / "missing.ssd"
    ssd.write_text(text)
    proc = subprocess.run([COSIM, str(ssd), "--list"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "FMU /nonexistent/X.fmu does not exist" in proc.stderr


def test_version_is_the_project_version():
    cmake = pathlib.Path(__file__).resolve().parents[3] / "CMakeLists.txt"
    version = re.search(r"project\(\w+ VERSION (\S+)", cmake.read_text()).group(1)
    for tool, name in [(COSIM, "aerowrench-cosim"), (LCM2CSV, "aerowrench-lcm2csv")]:
        proc = subprocess.run([tool, "--version"], capture_output=True, text=True, timeout=20)
        assert proc.returncode == 0 and proc.stdout == f"{name} {version}\n", proc.stderr
    assert "--version" in subprocess.run([LCM2CSV, "--help"], capture_output=True, text=True).stdout


# --- Array ranges --------------------------------------------------------------------------


def test_set_a_range_gives_each_element_the_value(tmp_path):
    # A's lag input is u + sum gain[i] w[i] = 1 + 3 * (0.5 * 1) = 2.5.
    csv, _ = run(
        tmp_path, "--set", "A.w[1..3]=1", "--set", "A.gain[1..3]=0.5", "--output", "A.y,A.w[1..3]"
    )
    r, header = load(csv)
    assert header == ["time", "A.y", "A.w[1]", "A.w[2]", "A.w[3]"]
    np.testing.assert_allclose(r["A.y"], lag_a(r["time"], k=K_A * 2.5), rtol=1e-13, atol=1e-15)
    for i in (1, 2, 3):
        np.testing.assert_array_equal(r[f"A.w[{i}]"], 1.0)
    # One element only: the others keep their start values (w = 0).
    r, _ = load(run(tmp_path, "--set", "A.w[2..2]=4", "--output", "A.y", name="one.csv")[0])
    np.testing.assert_allclose(r["A.y"], lag_a(r["time"], k=K_A * 5.0), rtol=1e-13, atol=1e-15)


def test_output_a_range_gives_one_column_per_element(tmp_path):
    _, header = load(run(tmp_path, "--output", "B.gain[2..3],A.y", "--output", "A.w[1..2]")[0])
    assert header == ["time", "B.gain[2]", "B.gain[3]", "A.y", "A.w[1]", "A.w[2]"]


def array_ssd(tmp_path):
    """two_lags.ssd with A.y also connected to B.w[1], B.w[2] and B.w[3]."""
    fmu = os.path.join(os.path.dirname(SSD), "resources", "AwTestLag.fmu")
    text = open(SSD).read().replace('source="resources/AwTestLag.fmu"', f'source="{fmu}"')
    extra = "".join(
        f'<ssd:Connection startElement="A" startConnector="y" endElement="B" '
        f'endConnector="w[{i}]"/>'
        for i in (1, 2, 3)
    )
    text = text.replace("</ssd:Connections>", extra + "</ssd:Connections>")
    ssd = tmp_path / "arrays.ssd"
    ssd.write_text(text)
    return ssd


def test_delay_a_range_delays_each_connection(tmp_path):
    ssd = array_ssd(tmp_path)
    columns = ["--output", "A.y,B.w[1..3]"]
    base, _ = load(run(tmp_path, *columns, system=ssd, name="base.csv")[0])
    ranged, _ = load(
        run(tmp_path, *columns, "--delay", "B.w[1..3]=0.05", system=ssd, name="range.csv")[0]
    )
    one_by_one = [arg for i in (1, 2, 3) for arg in ("--delay", f"B.w[{i}]=0.05")]
    each, _ = load(run(tmp_path, *columns, *one_by_one, system=ssd, name="each.csv")[0])
    for i in (1, 2, 3):
        name = f"B.w[{i}]"
        np.testing.assert_array_equal(ranged[name], each[name])
        np.testing.assert_array_equal(ranged[name][6:], base[name][1:-5])  # 5 steps later
    # Part of the range: w[1] is not delayed.
    part, _ = load(
        run(tmp_path, *columns, "--delay", "B.w[2..3]=0.05", system=ssd, name="part.csv")[0]
    )
    np.testing.assert_array_equal(part["B.w[1]"], base["B.w[1]"])
    np.testing.assert_array_equal(part["B.w[3]"], ranged["B.w[3]"])


@pytest.mark.parametrize("option", ["--set", "--delay", "--output"])
@pytest.mark.parametrize(
    "range_text,message",
    [
        ("w[3..1]", "reversed range (3 > 1)"),
        ("w[1..x]", "the range [1..x] is not two unsigned integers"),
        ("w[2..4]", "component 'B' has no variable 'w[4]'"),
    ],
)
def test_bad_ranges_are_refused_naming_the_cause(tmp_path, option, range_text, message):
    value = f"B.{range_text}" if option == "--output" else f"B.{range_text}=0.01"
    _, proc = run(tmp_path, option, value, system=array_ssd(tmp_path), expect=2)
    assert message in proc.stderr
    assert re.search(rf"aerowrench-cosim: (error: )?{re.escape(option)}", proc.stderr)


# --- --realtime ----------------------------------------------------------------------------


def timed_run(tmp_path, *args):
    begin = time.monotonic()
    _, proc = run(tmp_path, "--stop", "0.3", "--output", "A.y", *args)
    return time.monotonic() - begin, proc


def test_realtime_paces_the_run_and_is_fast_without(tmp_path):
    wall, _ = timed_run(tmp_path, "--realtime")
    assert wall >= 0.3
    wall, _ = timed_run(tmp_path, "--realtime", "1")
    assert wall >= 0.3
    wall, _ = timed_run(tmp_path, "--realtime", "3")
    assert wall >= 0.1
    # Without it: 3 s of sim time in well under 3 s of wall time.
    begin = time.monotonic()
    run(tmp_path, "--stop", "3", "--output", "A.y")
    assert time.monotonic() - begin < 1.5
    # The paced rows equal the unpaced ones.
    paced, _ = run(tmp_path, "--stop", "0.3", "--realtime", "5", name="paced.csv")
    fast, _ = run(tmp_path, "--stop", "0.3", name="fast.csv")
    assert paced.read_text() == fast.read_text()


@pytest.mark.parametrize("factor", ["0", "-1", "inf", "nan"])
def test_realtime_factor_must_be_positive_and_finite(tmp_path, factor):
    _, proc = run(tmp_path, "--realtime", factor, expect=2)
    assert "--realtime: FACTOR must be positive and finite" in proc.stderr


# --- Command line: did-you-mean, errors ---------------------------------------------------


def test_a_mistyped_option_is_refused_with_the_nearest_one_and_the_usage(tmp_path):
    _, proc = run(tmp_path, "--sett", "A.k=1", expect=2)
    assert proc.stderr.startswith(
        "aerowrench-cosim: unknown option --sett (did you mean --set?)\nusage: aerowrench-cosim "
    ), proc.stderr
    assert not (tmp_path / "out.csv").exists()


def test_a_bare_realtime_before_the_system_and_option_equals_value(tmp_path):
    csv = tmp_path / "paced.csv"
    proc = subprocess.run(
        [COSIM, "--realtime", SSP, f"--output-file={csv}", "--stop=0.05", "--output=A.y"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    r, header = load(csv)
    assert header == ["time", "A.y"] and r["time"][-1] == pytest.approx(0.05)


def test_help_lists_every_option():
    proc = subprocess.run([COSIM, "--help"], capture_output=True, text=True, timeout=20)
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr
    for option in ["--output-file", "--start", "--stop", "--step", "--algorithm", "--order"]:
        assert f"  {option} " in proc.stdout or f", {option} " in proc.stdout, option
    for option in ["--set", "--delay", "--output", "--input-file", "--realtime", "--lcm"]:
        assert f"  {option} " in proc.stdout, option
    for option in ["--lcm-rate", "--lcm-prefix", "--initial-inputs", "--no-progress", "--list"]:
        assert f"  {option} " in proc.stdout, option
    for option in ["--verbose", "--version", "--help"]:
        assert f", {option} " in proc.stdout or f"  {option} " in proc.stdout, option


def test_lcm2csv_command_line_errors(tmp_path):
    def lcm2csv(*args):
        return subprocess.run([LCM2CSV, *args], capture_output=True, text=True, timeout=20)

    for args, message in [
        ([], "no log file given"),
        (["a.lcmlog", "b.lcmlog"], "unexpected argument b.lcmlog"),
        (["a.lcmlog", "-o"], "-o needs a value"),
        (["a.lcmlog", "--prefx", "P_"], "unknown option --prefx (did you mean --prefix?)"),
        (["a.lcmlog", "--bogus"], "unknown option --bogus"),
    ]:
        proc = lcm2csv(*args)
        assert proc.returncode == 2 and proc.stderr == f"aerowrench-lcm2csv: {message}\n", args


def test_lcm2csv_takes_option_equals_value(tmp_path):
    log = tmp_path / "run.lcmlog"
    run(tmp_path, "--lcm", f"file://{log}?mode=w", "--lcm-prefix", "P_")
    back = tmp_path / "back.csv"
    proc = subprocess.run(
        [LCM2CSV, f"-o{back}", "--prefix=P_", str(log)], capture_output=True, text=True, timeout=60
    )
    assert proc.returncode == 0 and back.exists(), proc.stderr
    assert "skipped" not in proc.stderr


# --- aerowrench-lcm2csv: not a log, skipped events ----------------------------------------


def tiny_png():
    """A valid 2 x 2 grey PNG."""
    import struct
    import zlib

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    pixels = zlib.compress(b"\x00\x10\x20\x00\x30\x40")
    header = struct.pack(">IIBBBBB", 2, 2, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", pixels) + chunk(b"IEND", b"")
    )


def test_lcm2csv_refuses_a_file_that_is_not_an_lcm_log(tmp_path):
    csv, _ = run(tmp_path)
    png = tmp_path / "plot.png"
    png.write_bytes(tiny_png())
    empty = tmp_path / "empty.lcmlog"
    empty.write_bytes(b"")
    for path, why in [
        (csv, "no LCM sync word 0xEDA1DA01 in its"),
        (png, "LCM sync word 0xEDA1DA01"),
        (empty, "the file is empty"),
    ]:
        out = tmp_path / "back.csv"
        proc = subprocess.run(
            [LCM2CSV, str(path), "-o", str(out)], capture_output=True, text=True, timeout=60
        )
        assert proc.returncode == 2
        assert f"aerowrench-lcm2csv: {path} is not an LCM log (" in proc.stderr
        assert why in proc.stderr
        assert not out.exists()


def test_lcm2csv_reports_the_skipped_events_per_channel(tmp_path):
    """A log of the master with the prefix P_: read with the prefix P_A, P_B's events are
    outside it; read with P_, none are skipped."""
    log = tmp_path / "run.lcmlog"
    run(tmp_path, "--lcm", f"file://{log}?mode=w", "--lcm-rate", "20", "--lcm-prefix", "P_")
    proc = subprocess.run(
        [LCM2CSV, str(log), "-o", str(tmp_path / "a.csv"), "--prefix", "P_A"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    assert "skipped 21 events on P_B (not under the prefix P_A)" in proc.stderr
    assert "P_A (" not in proc.stderr
    proc = subprocess.run(
        [LCM2CSV, str(log), "-o", str(tmp_path / "all.csv"), "--prefix", "P_"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 0 and "skipped" not in proc.stderr, proc.stderr

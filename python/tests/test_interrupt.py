"""Ctrl-C during a long call raises KeyboardInterrupt promptly."""

import signal
import subprocess
import sys
import time

import pytest

LONG_CALLS = {
    "run": "cn.run(s)",
    "python-law": "cn.run(s, laws=[lambda p, c, v, t: (1.0, 0.0)])",
    "basin": "cn.basin('figure8', 'gvf-sum', grid=64, headings=16)",
}


@pytest.mark.parametrize("call", sorted(LONG_CALLS))
def test_ctrl_c_raises_keyboard_interrupt(call):
    code = f"""
import sys, time, circumnav as cn
s = cn.Scenario.preset("seed-pulse")
s["duration_s"] = 3e6
print("ready", flush=True)
t = time.perf_counter()
try:
    {LONG_CALLS[call]}
except KeyboardInterrupt:
    print(f"interrupted {{time.perf_counter() - t:.3f}}", flush=True)
    sys.exit(0)
print("finished", flush=True)
"""
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.5)
    sent = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=30)
    waited = time.perf_counter() - sent
    assert p.returncode == 0, out
    assert out.startswith("interrupted"), out
    assert waited < 2.0, f"{call}: {waited:.2f} s from Ctrl-C to the exception"

"""Long calls release the GIL and stop on Ctrl-C, keeping what finished."""
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import gdch
from conftest import scenario_path

ENV = dict(os.environ)


def test_other_python_threads_run_during_a_sweep():
    ticks = []
    done = threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    t = threading.Thread(target=ticker)
    t.start()
    start = time.monotonic()
    gdch.sweep(scenario_path("mbi"), models=["l1", "robust"], threads=1)
    elapsed = time.monotonic() - start
    done.set()
    t.join()
    during = [x for x in ticks if start < x < start + elapsed]
    assert elapsed > 0.2
    assert len(during) > elapsed / 0.05  # the ticker ran all along (at least one tick in 50 ms)


def test_ctrl_c_stops_a_sweep_and_keeps_the_finished_rows(tmp_path):
    script = textwrap.dedent(f"""
        import sys, gdch
        print("started", flush=True)
        try:
            gdch.sweep([{scenario_path('mbi')!r}, {scenario_path('ic')!r}], models=["l1", "robust", "qlk"], threads=1,
                       out={str(tmp_path / 'out')!r})
        except KeyboardInterrupt as e:
            print("interrupted:", e, flush=True)
            sys.exit(3)
        sys.exit(0)
    """)
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=ENV)
    assert p.stdout.readline().strip() == "started"
    time.sleep(1.5)
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == 3, out
    assert "interrupted: gdch.sweep interrupted" in out
    rows = (tmp_path / "out" / "runs.csv").read_text().splitlines()
    assert len(rows) > 1  # the header and the rows finished before Ctrl-C
    # fewer than the whole sweep: (9 mbi states + 1 ic state) x 25 or 125 type combinations x 3 models
    assert len(rows) - 1 < (9 * 25 + 125) * 3


def test_ctrl_c_abandons_a_tree_build():
    # LT at four levels with 5 + 5 trajectories a node: a build of seconds (87 M joint actions)
    script = textwrap.dedent(f"""
        import sys, time, gdch
        s = gdch.load({scenario_path('lt')!r})
        s.game.dt_h_s, s.game.wait_trajectories, s.game.proceed_trajectories = 8.0, 5, 5
        print("started", flush=True)
        try:
            gdch.tree(s)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(3)
        print("built", flush=True)
    """)
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=ENV)
    assert p.stdout.readline().strip() == "started"
    time.sleep(0.8)
    signalled = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == 3 and out.strip() == "interrupted", out
    assert time.monotonic() - signalled < 2.0  # abandoned, not finished (the whole build takes seconds)

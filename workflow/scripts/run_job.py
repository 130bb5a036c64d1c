"""Runs one command of the workflow and records its outcome as JSON, whatever it is.

A job that fails or runs out of time must not stop the workflow (issue 13): the record holds
the exit status, the wall and CPU time, the tail of stderr and, when the command printed a JSON report
on stdout, that report. The job itself always exits 0 once the record is written.

A job that depends on an earlier one (`--after RECORD.json`) is recorded as `skipped` when that
one did not succeed; with `--probe 'CMD'`, as `unavailable` when the probe fails (the `check:
auto` setting, for a hexable without `check`); with `--unless-nonzero RECORD.json:KEY.PATH`, as
`not_attempted` when that record succeeded and its report has a nonzero value at the dotted path
(the seamless map of a field its check finds not locally meshable at edges).

A job's time limit is CPU time (`--cpu-limit`, the kernel's RLIMIT_CPU on the command): the same
job then times out or not whatever else shares the machine, and a verdict does not depend on
the load. `--timeout` is a wall-time limit, a safety net for a job that waits without computing.

Usage: run_job.py --out RECORD.json [--cpu-limit SECONDS] [--timeout SECONDS] --mem-mb MB [--meta KEY=VALUE ...]
                  [--after RECORD.json ...] [--probe 'CMD'] [--unless-nonzero RECORD.json:KEY.PATH ...] -- CMD...
"""
import argparse
import json
import math
import os
import resource
import shlex
import signal
import subprocess
import sys
import time

TAIL_CHARS = 2000


# The hard CPU limit's margin over the soft one: SIGXCPU at the soft limit ends the command (its
# default action), SIGKILL at the hard one ends a command that handles SIGXCPU.
CPU_HARD_MARGIN = 30


def limit_child(mem_mb, cpu_limit):
    """Address-space limit (the local stand-in for the cluster's memory limit) and CPU-time limit
    for the child."""
    def apply():
        if mem_mb > 0:
            limit = mem_mb * 1024 * 1024
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        if cpu_limit > 0:
            soft = max(1, int(math.ceil(cpu_limit)))
            resource.setrlimit(resource.RLIMIT_CPU, (soft, soft + CPU_HARD_MARGIN))
    return apply


def out_of_cpu(returncode, cpu_used, cpu_limit):
    """Whether a command that ended with `returncode` was stopped by its CPU limit."""
    if cpu_limit <= 0 or returncode is None or returncode >= 0:
        return False
    return -returncode == signal.SIGXCPU or (-returncode == signal.SIGKILL and cpu_used >= cpu_limit)


def cpu_seconds():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cmd, timeout, mem_mb, cpu_limit=0):
    """The outcome of `cmd`: status ('ok', 'failed', 'timeout'), exit status, seconds, stdout, stderr.
    `timeout` is wall seconds, `cpu_limit` CPU seconds (0: none)."""
    t0 = time.monotonic()
    cpu0 = cpu_seconds()
    # One thread per job: jobs run side by side, and results are the same for any thread count.
    env = dict(os.environ, OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout if timeout > 0 else None,
                           preexec_fn=limit_child(mem_mb, cpu_limit), env=env)
        seconds = time.monotonic() - t0
        if out_of_cpu(p.returncode, cpu_seconds() - cpu0, cpu_limit):
            why = "run_job: stopped at its CPU-time limit of %g s" % cpu_limit
            return ("timeout", None, seconds, "", (p.stderr + "\n" + why).lstrip("\n"))
        return ("ok" if p.returncode == 0 else "failed", p.returncode, seconds, p.stdout, p.stderr)
    except subprocess.TimeoutExpired as e:
        seconds = time.monotonic() - t0
        err = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        return ("timeout", None, seconds, "", err)
    except OSError as e:
        return ("failed", None, time.monotonic() - t0, "", str(e))


def record(cmd, status, exit_status, seconds, out, err, meta):
    rec = dict(meta)
    rec.update({"command": cmd, "status": status, "exit_status": exit_status, "seconds": round(seconds, 3),
                "stderr_tail": err[-TAIL_CHARS:]})
    try:
        rec["report"] = json.loads(out) if out.strip() else None
    except json.JSONDecodeError:
        rec["report"] = None
        if status == "ok":
            rec["status"] = "failed"
            rec["stderr_tail"] = (err + "\nrun_job: stdout is not JSON")[-TAIL_CHARS:]
    return rec


def nonzero_in(gate):
    """The reason not to attempt the job of a gate RECORD.json:KEY.PATH, or None: the record
    succeeded and its report holds a nonzero number there (an unreadable record, a failed job or a
    missing key do not stop the job; `--after` is the rule for those)."""
    path, _, keys = gate.rpartition(":")
    try:
        with open(path) as f:
            rec = json.load(f)
    except (OSError, json.JSONDecodeError):
        return None
    value = rec.get("report") if rec.get("status") == "ok" else None
    for key in keys.split("."):
        value = value.get(key) if isinstance(value, dict) else None
    if isinstance(value, (int, float)) and not isinstance(value, bool) and value != 0:
        return "run_job: %s reports %s = %s" % (path, keys, value)
    return None


def precondition(after, probe, unless_nonzero=()):
    """None when the job may run, else (status, reason)."""
    for path in after:
        try:
            with open(path) as f:
                status = json.load(f).get("status")
        except (OSError, json.JSONDecodeError) as e:
            return ("skipped", "run_job: cannot read %s: %s" % (path, e))
        if status != "ok":
            return ("skipped", "run_job: %s has status %s" % (path, status))
    if probe:
        try:
            ok = subprocess.run(shlex.split(probe), capture_output=True).returncode == 0
        except OSError:
            ok = False
        if not ok:
            return ("unavailable", "run_job: probe failed: " + probe)
    for gate in unless_nonzero:
        why = nonzero_in(gate)
        if why:
            return ("not_attempted", why)
    return None


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--timeout", type=float, default=0)
    ap.add_argument("--cpu-limit", type=float, default=0)
    ap.add_argument("--mem-mb", type=int, default=0)
    ap.add_argument("--meta", action="append", default=[])
    ap.add_argument("--after", action="append", default=[])
    ap.add_argument("--probe", default="")
    ap.add_argument("--unless-nonzero", action="append", default=[])
    ap.add_argument("cmd", nargs=argparse.REMAINDER)
    a = ap.parse_args(argv)
    cmd = a.cmd[1:] if a.cmd and a.cmd[0] == "--" else a.cmd
    if not cmd:
        ap.error("no command given")
    meta = dict(m.split("=", 1) for m in a.meta)
    blocked = precondition(a.after, a.probe, a.unless_nonzero)
    if blocked:
        rec = record(cmd, blocked[0], None, 0.0, "", blocked[1], meta)
    else:
        cpu0 = cpu_seconds()
        rec = record(cmd, *run(cmd, a.timeout, a.mem_mb, a.cpu_limit), meta)
        # CPU time as well as wall time: on a shared machine the wall time measures the load.
        rec["cpu_seconds"] = round(cpu_seconds() - cpu0, 3)
    tmp = a.out + ".part"
    with open(tmp, "w") as f:
        json.dump(rec, f, indent=1)
    os.replace(tmp, a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

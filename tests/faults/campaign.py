#!/usr/bin/env python3
"""Fault campaigns against a study run: kill -9 at random moments, and a full disk.

usage: campaign.py kill RUNNER SCENARIO WORK_DIR [--kills N] [--seed S] [--threads J]
                        [--isolation process|none]
       campaign.py disk RUNNER SCENARIO WORK_DIR [--size-kib K] [--threads J]

Both first run the scenario once without interruption (the reference) and keep its summary.csv.

kill: N times, starts `RUNNER run SCENARIO` into a fresh folder, kills it with SIGKILL after a
  random part of the reference's wall time, and then
  - checks every file left under its final name is whole: each .mcap is read through by the
    PyPI mcap reader (every message, the summary section, the CRCs), each .json and the CSV
    tables parse, each .log is text; files under temporary names (`*.tmp-<owner>`) are counted;
  - reruns the same command to its end: it must exit 0, leave no temporary and no owner lock,
    write a summary.csv byte for byte the reference's, and whole files again.

disk: the output on a tmpfs of K KiB (mounted here; in a user namespace of its own when not
  run as root), too small for the study:
  - the run must stop with exit code 4 and say the storage is full, and leave only whole files
    (no temporary, no partial file);
  - the tmpfs is grown and the same command run again: the reference's exit and summary.csv;
  - the tmpfs remounted read-only: a run into a new folder there exits 4 naming the read-only
    file system and creates nothing; an output path that is a file exits 4 and leaves it as it
    was.

Prints one JSON line of counts; exits non-zero on the first torn file or differing summary.
"""
import argparse
import csv
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

from mcap.reader import make_reader


def check_mcap(path):
    """Reads every message and the summary of an MCAP file, CRCs checked; returns the count."""
    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        n = sum(1 for _ in reader.iter_messages())
        if reader.get_summary() is None:
            raise ValueError("no summary section")
    return n


def check_folder(out, seen=None):
    """(files checked, temporaries) of a study folder; raises on a torn file.

    With `seen` (a dict), a file whose inode, size and modification time are those recorded there
    by an earlier call is not read again (it was whole then and has not changed); every file read
    is recorded."""
    checked = temps = 0
    for root, _, names in os.walk(out):
        for name in names:
            path = os.path.join(root, name)
            if ".tmp-" in name:
                temps += 1
                continue
            if seen is not None:
                st = os.stat(path)
                key = (st.st_ino, st.st_size, st.st_mtime_ns)
                if seen.get(path) == key:
                    continue
                seen[path] = key
            try:
                if name.endswith(".mcap"):
                    check_mcap(path)
                elif name.endswith(".json"):
                    with open(path, "rb") as f:
                        json.load(f)
                elif name.endswith(".csv"):
                    with open(path, newline="") as f:
                        rows = list(csv.reader(f))
                    if not rows:
                        raise ValueError("empty table")
                    width = len(rows[0])
                    if any(len(r) != width for r in rows):
                        raise ValueError("a row of another width")
                elif name.endswith(".log"):
                    with open(path, "rb") as f:
                        f.read().decode("utf-8")
                elif name.startswith((".owner-", ".claim-")) and name.endswith(".lock"):
                    continue  # a killed run's locks: its owner lock, the claim of a case it ran
                else:
                    raise ValueError("a file the runner does not write")
            except Exception as e:  # noqa: BLE001 - any failure to read is a torn file
                raise SystemExit(f"torn file {path}: {e}")
            checked += 1
    return checked, temps


def leftovers(out):
    return sorted(
        os.path.relpath(os.path.join(r, n), out)
        for r, _, names in os.walk(out)
        for n in names
        if ".tmp-" in n or n.startswith((".owner-", ".claim-"))
    )


def reference_run(a, command):
    """(summary.csv bytes, wall s, cases) of an uninterrupted run into WORK/reference."""
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    ref = os.path.join(a.work, "reference")
    t0 = time.monotonic()
    # 1: some case failed, as some cases of a study may by design (the reruns must agree).
    code = subprocess.run(command(ref), stderr=subprocess.DEVNULL).returncode
    wall = time.monotonic() - t0
    if code not in (0, 1):
        raise SystemExit(f"the reference run exited {code}")
    with open(os.path.join(ref, "summary.csv"), "rb") as f:
        reference = f.read()
    return reference, wall, len(reference.decode().splitlines()) - 1, code


def kill_campaign(a, command):
    print(f"kill campaign: seed {a.seed} (rerun with --seed {a.seed} to repeat its moments)", file=sys.stderr)
    rng = random.Random(a.seed)
    reference, wall, cases, ref_code = reference_run(a, command)
    counts = {"kills": 0, "files_checked": 0, "torn": 0, "temporaries_after_kill": 0,
              "cases_complete_at_kill": 0, "reruns_completed": 0, "summaries_identical": 0}
    counts["runs_ended_before_their_kill"] = 0
    for i in range(a.kills):
        out = os.path.join(a.work, f"kill-{i:03d}")
        while True:
            # A run faster than the reference may end before its kill: it is not counted, and
            # the trial starts again in a fresh folder at another moment.
            delay = rng.uniform(0.02, 0.98) * wall
            shutil.rmtree(out, ignore_errors=True)
            p = subprocess.Popen(command(out), stderr=subprocess.DEVNULL)
            time.sleep(delay)
            if p.poll() is None:
                break
            counts["runs_ended_before_their_kill"] += 1
        p.send_signal(signal.SIGKILL)
        p.wait()
        counts["kills"] += 1
        seen = {}
        checked, temps = check_folder(out, seen)
        counts["files_checked"] += checked
        counts["temporaries_after_kill"] += temps
        records = os.path.join(out, "cases")
        counts["cases_complete_at_kill"] += len([n for n in os.listdir(records) if n.endswith(".json")]) if os.path.isdir(records) else 0
        r = subprocess.run(command(out), stderr=subprocess.PIPE)
        if r.returncode != ref_code:
            raise SystemExit(f"kill {i}: the rerun exited {r.returncode}, the reference {ref_code}: {r.stderr.decode()[-2000:]}")
        counts["reruns_completed"] += 1
        left = leftovers(out)
        if left:
            raise SystemExit(f"kill {i}: the rerun left {left}")
        # What the kill left whole and the rerun did not touch was read above: only the rerun's
        # new and rewritten files are read again.
        checked, _ = check_folder(out, seen)
        counts["files_checked"] += checked
        with open(os.path.join(out, "summary.csv"), "rb") as f:
            if f.read() != reference:
                raise SystemExit(f"kill {i} at {delay:.3f} s: summary.csv differs from the uninterrupted run's")
        counts["summaries_identical"] += 1
        shutil.rmtree(out)
    counts.update(cases=cases, reference_wall_s=round(wall, 3), seed=a.seed, isolation=a.isolation)
    return counts


def run(cmd):
    r = subprocess.run(cmd, stderr=subprocess.PIPE)
    return r.returncode, r.stderr.decode()


def expect(cond, what, stderr=""):
    if not cond:
        raise SystemExit(f"{what}\n{stderr[-3000:]}")


def disk_campaign(a, command):
    reference, wall, cases, ref_code = reference_run(a, command)
    small = os.path.join(a.work, "small")
    os.makedirs(small)
    subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={a.size_kib}k", "tmpfs", small], check=True)
    try:
        out = os.path.join(small, "study")
        code, err_full = run(command(out))
        expect(code == 4, f"a full disk: exit {code}, not 4", err_full)
        expect("No space left on device" in err_full and "the batch stopped" in err_full, "a full disk: no clear error", err_full)
        checked, temps = check_folder(out)
        expect(temps == 0 and not leftovers(out), f"a full disk left {leftovers(out)}")
        kept = len(os.listdir(os.path.join(out, "cases"))) if os.path.isdir(os.path.join(out, "cases")) else 0
        expect(kept < cases, "the small disk held the whole study: make it smaller")
        subprocess.run(["mount", "-o", f"remount,size={64 * 1024}k", small], check=True)
        code, err = run(command(out))
        expect(code == ref_code, f"the rerun with space: exit {code}, the reference {ref_code}", err)
        with open(os.path.join(out, "summary.csv"), "rb") as f:
            expect(f.read() == reference, "the rerun with space: summary.csv differs from the reference")
        checked2, _ = check_folder(out)
        expect(not leftovers(out), f"the rerun left {leftovers(out)}")
        subprocess.run(["mount", "-o", "remount,ro", small], check=True)
        ro_out = os.path.join(small, "elsewhere")
        code, err_ro = run(command(ro_out))
        expect(code == 4 and "Read-only file system" in err_ro, f"a read-only folder: exit {code}", err_ro)
        expect(not os.path.exists(ro_out), "a read-only file system got a folder")
    finally:
        subprocess.run(["umount", small], check=False)
    afile = os.path.join(a.work, "a-file")
    with open(afile, "w") as f:
        f.write("keep me\n")
    code, err_file = run(command(afile))
    expect(code == 4, f"an output path that is a file: exit {code}", err_file)
    with open(afile) as f:
        expect(f.read() == "keep me\n", "the file given as the output folder was changed")
    return {"cases": cases, "disk_kib": a.size_kib, "case_records_on_full_disk": kept, "files_checked": checked + checked2,
            "full_disk_error": err_full.strip().splitlines()[-1][:400],
            "read_only_error": err_ro.strip().splitlines()[-1][:300],
            "file_as_folder_error": err_file.strip().splitlines()[-1][:300]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("campaign", choices=["kill", "disk"])
    ap.add_argument("runner")
    ap.add_argument("scenario")
    ap.add_argument("work")
    ap.add_argument("--kills", type=int, default=50)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--isolation", default="process")
    ap.add_argument("--size-kib", type=int, default=1024)
    a = ap.parse_args()
    a.runner, a.scenario, a.work = (os.path.abspath(p) for p in (a.runner, a.scenario, a.work))
    if a.campaign == "disk" and os.geteuid() != 0:
        # mount needs root: become it in a user and mount namespace of our own.
        os.execvp("unshare", ["unshare", "--user", "--map-root-user", "--mount", sys.executable, *sys.argv])

    def command(out):
        return [a.runner, "run", a.scenario, "-o", out, "-j", str(a.threads), "--isolation", a.isolation]

    counts = kill_campaign(a, command) if a.campaign == "kill" else disk_campaign(a, command)
    print(json.dumps(counts))


if __name__ == "__main__":
    main()
